#pragma once
// Physical-units allocation, the suite's one place for laws that output torques (pid, se3, a
// plugin's own law), beside the paper's scaled mixer (eq 25, 37): collective thrust (N) and body
// torques (N m, body frame) to rotor speeds (RPM, eq 1 rotor order) through eq 1's geometry and
// the inverse of eq 34:
//   T = F1 + F2 + F3 + F4, tau_x = L (F4 - F2), tau_y = L (F3 - F1), tau_z = M1 - M2 + M3 - M4,
// with the yaw torque increments linear in the thrust increments, kappa = dM/dF at the hover speed
// (eq 35 against eq 34: (eM M) / (eF F); the yaw column is the only one eq 34-35 do not make
// linear in F, so yaw torque is exact to first order about hover). Solved:
//   F1 = T/4 - tau_y/(2L) + tau_z/(4 kappa),  F2 = T/4 - tau_x/(2L) - tau_z/(4 kappa),
//   F3 = T/4 + tau_y/(2L) + tau_z/(4 kappa),  F4 = T/4 + tau_x/(2L) - tau_z/(4 kappa),
// then Omega_i = (F_i / kF)^(1/eF) clamped to the speed limits. Reports, per axis and sign, whether
// a rotor that axis's torque moves hit a limit (PX4's allocator saturation flags, for anti-windup).
#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/core/types.hpp"
#include "quadfault/core/vehicle_params.hpp"

namespace quadfault::core {

struct AllocationResult {
  Vec4 speed_rpm = Vec4::Zero();
  Eigen::Vector3<bool> saturated_positive = Eigen::Vector3<bool>::Constant(false);
  Eigen::Vector3<bool> saturated_negative = Eigen::Vector3<bool>::Constant(false);
};

class TorqueAllocation {
 public:
  /// Throws InvalidParameter for an invalid vehicle or rotor curve.
  TorqueAllocation(const VehicleParams& nominal, const RotorCurve& rotor);
  [[nodiscard]] AllocationResult allocate(double thrust_N, const Vec3& torque_B_Nm) const noexcept;
  [[nodiscard]] double yaw_torque_per_thrust_m() const noexcept { return kappa_m_; }

 private:
  RotorCurve rotor_;
  double arm_m_;
  double kappa_m_;
};

}  // namespace quadfault::core
