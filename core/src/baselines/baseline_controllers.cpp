#include "quadfault/core/baselines/baseline_controllers.hpp"

#include <cmath>

#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/core/validation.hpp"

namespace quadfault::core::baselines {

namespace {
/// What the torque laws read of the measurement: the attitude and the gyro.
bool finite(const AttitudeMeasurement& m) noexcept {
  return m.q_WB.coeffs().allFinite() && m.q_WB.squaredNorm() > 0.0 && m.gyro_B_radps.allFinite();
}

/// The command over the link: the attitude set-point as given, the collective thrust.
bool to_command(const Eigen::Quaterniond& q, double thrust_N, AttitudeCommand& cmd) noexcept {
  const AttitudeCommand c = AttitudeCommand::from_attitude(q, thrust_N);
  if (!c.all_finite()) return false;
  cmd = c;
  return true;
}

/// Speed control (Fig 8): an axis whose position loop is open tracks the reference velocity only,
/// so its position error is taken as zero.
Vec3 position_set_point(const PositionMeasurement& meas, const Reference& ref) noexcept {
  Vec3 sp = ref.pos_m;
  for (int i = 0; i < 3; ++i)
    if (ref.position_loop[i] == 0.0) sp[i] = meas.pos_m[i];
  return sp;
}
}  // namespace

PidPositionController::PidPositionController(const Px4PositionGains& gains, const VehicleParams& nominal,
                                             const RotorCurve& rotor)
    : law_(gains, nominal.mass_kg, 4.0 * rotor.thrust_N(rotor.max_speed_rpm), nominal.gravity_mps2) {}

bool PidPositionController::step(const PositionMeasurement& meas, const Reference& ref, double dt_s,
                                 AttitudeCommand& cmd) noexcept {
  Px4PositionInput in;
  in.pos_m = meas.pos_m;
  in.vel_mps = meas.vel_mps;
  in.pos_sp_m = position_set_point(meas, ref);
  in.vel_ff_mps = ref.vel_mps;
  in.acc_ff_mps2 = ref.acc_mps2;
  in.yaw_sp_rad = ref.yaw_rad;
  if (!ref.position_loop.allFinite()) return false;
  Px4PositionControl next = law_;
  Px4PositionOutput out;
  AttitudeCommand c;
  if (!next.update(in, dt_s, out) || !to_command(out.q_sp_WB, out.thrust_N, c)) return false;
  law_ = next;
  cmd = c;
  return true;
}

PidAttitudeController::PidAttitudeController(const Px4AttitudeGains& gains, const VehicleParams& nominal,
                                             const RotorCurve& rotor)
    : law_(gains, px4_torque_scale_Nm(nominal, rotor), kOnBoardPeriod_s), allocation_(nominal, rotor) {}

void PidAttitudeController::reset() noexcept {
  law_.reset();
  last_ = AllocationResult{};
}

bool PidAttitudeController::step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                                 RotorSpeedCommand& out) noexcept {
  if (!finite(meas) || !cmd.all_finite()) return false;
  Px4AttitudeInput in;
  in.q_WB = meas.q_WB;
  in.gyro_B_radps = meas.gyro_B_radps;
  in.q_sp_WB = cmd.attitude();
  in.saturated_positive = last_.saturated_positive;
  in.saturated_negative = last_.saturated_negative;
  Px4AttitudeOutput torque;
  if (!law_.update(in, dt_s, torque)) return false;
  last_ = allocation_.allocate(cmd.thrust_N, torque.torque_B_Nm);
  out.speed_rpm = last_.speed_rpm;
  return true;
}

Se3PositionController::Se3PositionController(std::string_view name, const Se3Gains& gains,
                                             const VehicleParams& nominal)
    : name_(name), law_(gains, nominal.mass_kg, nominal.gravity_mps2) {}

bool Se3PositionController::step(const PositionMeasurement& meas, const Reference& ref, double dt_s,
                                 AttitudeCommand& cmd) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s) || !ref.position_loop.allFinite()) return false;
  Se3PositionInput in;
  in.pos_m = meas.pos_m;
  in.vel_mps = meas.vel_mps;
  in.pos_d_m = position_set_point(meas, ref);
  in.vel_d_mps = ref.vel_mps;
  in.acc_d_mps2 = ref.acc_mps2;
  in.yaw_d_rad = ref.yaw_rad;
  Se3PositionOutput out;
  AttitudeCommand c;
  if (!law_.update(in, out) || !to_command(out.q_d_WB, out.thrust_N, c)) return false;
  cmd = c;
  return true;
}

Se3AttitudeController::Se3AttitudeController(const Se3Gains& gains, const VehicleParams& nominal, const RotorCurve& rotor)
    : law_(gains, nominal.inertia_kgm2), allocation_(nominal, rotor) {}

bool Se3AttitudeController::step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                                 RotorSpeedCommand& out) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s) || !finite(meas) || !cmd.all_finite()) return false;
  Se3AttitudeInput in;
  in.q_WB = meas.q_WB;
  in.gyro_B_radps = meas.gyro_B_radps;
  in.q_d_WB = cmd.attitude();
  in.thrust_N = cmd.thrust_N;
  Se3AttitudeOutput u;
  if (!law_.update(in, u)) return false;
  out.speed_rpm = allocation_.allocate(u.thrust_N, u.torque_B_Nm).speed_rpm;
  return true;
}

IndiAttitudeController::IndiAttitudeController(const IndiGains& gains, double actuator_time_constant_s,
                                               const VehicleParams& nominal, const RotorCurve& rotor)
    : law_(gains, nominal, rotor, kOnBoardPeriod_s),
      actuator_time_constant_s_(actuator_time_constant_s),
      hover_rpm_(rotor.speed_for_thrust_rpm(0.25 * nominal.mass_kg * nominal.gravity_mps2)) {
  require_positive("indi", "actuator_time_constant_s", actuator_time_constant_s);
  reset();
}

void IndiAttitudeController::reset() noexcept {
  law_.reset();
  actuator_rpm_.setConstant(hover_rpm_);
  command_rpm_.setConstant(hover_rpm_);
}

bool IndiAttitudeController::step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                                  RotorSpeedCommand& out) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s) || !finite(meas) || !cmd.all_finite()) return false;
  // Eq 2 over the last step with the held command: exact for a first-order lag.
  const Vec4 actuator = actuator_rpm_ + (1.0 - std::exp(-dt_s / actuator_time_constant_s_)) * (command_rpm_ - actuator_rpm_);
  IndiInput in;
  in.q_WB = meas.q_WB;
  in.gyro_B_radps = meas.gyro_B_radps;
  in.rotor_speed_rpm = actuator;
  in.q_d_WB = cmd.attitude();
  in.thrust_N = cmd.thrust_N;
  IndiOutput u;
  if (!law_.update(in, dt_s, u)) return false;
  actuator_rpm_ = actuator;
  command_rpm_ = u.rotor_speed_rpm;
  out.speed_rpm = u.rotor_speed_rpm;
  return true;
}

}  // namespace quadfault::core::baselines
