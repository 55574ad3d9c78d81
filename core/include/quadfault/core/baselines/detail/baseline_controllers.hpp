#pragma once
// The baseline laws behind the suite's controller interface (controller.hpp), split as the vehicle
// flies them: the position part at the ground station over the radio link, the attitude part on
// board. The adapters pass the attitude set-point as a quaternion (AttitudeCommand::from_attitude)
// and read the measurement's quaternion and gyro; the torque laws allocate through
// core/torque_allocation.hpp.
// Internal (detail/): the baselines' registrations.
#include <memory>

#include "quadfault/core/baselines/indi_attitude.hpp"
#include "quadfault/core/baselines/px4_attitude_control.hpp"
#include "quadfault/core/baselines/px4_position_control.hpp"
#include "quadfault/core/baselines/se3_geometric.hpp"
#include "quadfault/core/torque_allocation.hpp"
#include "quadfault/core/controller.hpp"

namespace quadfault::core::baselines {

/// On-board period the attitude parts' filters are designed for (section 5.3.1: 500 Hz).
inline constexpr double kOnBoardPeriod_s = 0.002;

class PidPositionController final : public PositionController {
 public:
  PidPositionController(const Px4PositionGains& gains, const VehicleParams& nominal, const RotorCurve& rotor);
  [[nodiscard]] std::string_view name() const noexcept override { return "pid"; }
  void reset(const PositionMeasurement&) noexcept override { law_.reset(); }
  [[nodiscard]] bool step(const PositionMeasurement& meas, const Reference& ref, double dt_s,
                          AttitudeCommand& cmd) noexcept override;
  [[nodiscard]] Vec3 disturbance_estimate_W_mps2() const noexcept override { return Vec3::Zero(); }

 private:
  Px4PositionControl law_;
};

class PidAttitudeController final : public AttitudeController {
 public:
  PidAttitudeController(const Px4AttitudeGains& gains, const VehicleParams& nominal, const RotorCurve& rotor);
  [[nodiscard]] std::string_view name() const noexcept override { return "pid-attitude"; }
  void reset() noexcept override;
  [[nodiscard]] bool step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                          RotorSpeedCommand& out) noexcept override;

 private:
  Px4AttitudeControl law_;
  TorqueAllocation allocation_;
  AllocationResult last_;
};

/// Lee's position part; also the outer loop of indi (named by `name`).
class Se3PositionController final : public PositionController {
 public:
  Se3PositionController(std::string_view name, const Se3Gains& gains, const VehicleParams& nominal);
  [[nodiscard]] std::string_view name() const noexcept override { return name_; }
  void reset(const PositionMeasurement&) noexcept override {}
  [[nodiscard]] bool step(const PositionMeasurement& meas, const Reference& ref, double dt_s,
                          AttitudeCommand& cmd) noexcept override;
  [[nodiscard]] Vec3 disturbance_estimate_W_mps2() const noexcept override { return Vec3::Zero(); }

 private:
  std::string_view name_;
  Se3Position law_;
};

class Se3AttitudeController final : public AttitudeController {
 public:
  Se3AttitudeController(const Se3Gains& gains, const VehicleParams& nominal, const RotorCurve& rotor);
  [[nodiscard]] std::string_view name() const noexcept override { return "se3-attitude"; }
  void reset() noexcept override {}
  [[nodiscard]] bool step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                          RotorSpeedCommand& out) noexcept override;

 private:
  Se3Attitude law_;
  TorqueAllocation allocation_;
};

/// INDI on board, on what the vehicle measures (Smeur et al. 2016 section III.B; Tal and Karaman
/// 2021): the gyro and the rotor speeds of the ESC telemetry (AttitudeMeasurement), both through
/// the same Butterworth; the command's body-rate and angular-acceleration feed-forward (Lee's
/// Omega_d, Omega_d' from the se3 outer loop) enter nu of eq 19 in the current body frame.
class IndiAttitudeController final : public AttitudeController {
 public:
  IndiAttitudeController(const IndiGains& gains, const VehicleParams& nominal, const RotorCurve& rotor);
  [[nodiscard]] std::string_view name() const noexcept override { return "indi-attitude"; }
  void reset() noexcept override { law_.reset(); }
  [[nodiscard]] bool step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                          RotorSpeedCommand& out) noexcept override;

 private:
  IndiAttitude law_;
};

}  // namespace quadfault::core::baselines
