#include "quadfault/core/torque_allocation.hpp"

#include <cmath>

namespace quadfault::core {

TorqueAllocation::TorqueAllocation(const VehicleParams& nominal, const RotorCurve& rotor)
    : rotor_((rotor.validate(), rotor)), arm_m_((nominal.validate(), nominal.arm_m)) {
  const double hover_rpm = rotor_.hover_speed_rpm(nominal.mass_kg, nominal.gravity_mps2);
  // dM/dF at hover: (eM M / Omega) / (eF F / Omega).
  kappa_m_ = (rotor_.torque_exponent * rotor_.torque_Nm(hover_rpm)) / (rotor_.thrust_exponent * rotor_.thrust_N(hover_rpm));
}

AllocationResult TorqueAllocation::allocate(double thrust_N, const Vec3& tau) const noexcept {
  const double t = 0.25 * thrust_N, x = tau.x() / (2.0 * arm_m_), y = tau.y() / (2.0 * arm_m_),
               z = tau.z() / (4.0 * kappa_m_);
  const Vec4 force_N(t - y + z, t - x - z, t + y + z, t + x - z);
  AllocationResult out;
  Eigen::Vector4<bool> at_max, at_min;
  Vec4 raw_rpm;  // never NaN: a thrust that is not > 0 asks for 0
  for (int i = 0; i < 4; ++i) {
    raw_rpm[i] = force_N[i] > 0.0 ? rotor_.speed_for_thrust_rpm(force_N[i]) : 0.0;
    at_max[i] = raw_rpm[i] >= rotor_.max_speed_rpm;
    at_min[i] = raw_rpm[i] <= rotor_.min_speed_rpm;
  }
  out.speed_rpm = rotor_.clamp_rpm(raw_rpm);
  // +tau_x raises rotor 4 and lowers 2; +tau_y raises 3, lowers 1; +tau_z raises 1, 3, lowers 2, 4.
  out.saturated_positive = {at_max[3] || at_min[1], at_max[2] || at_min[0], at_max[0] || at_max[2] || at_min[1] || at_min[3]};
  out.saturated_negative = {at_max[1] || at_min[3], at_max[0] || at_min[2], at_max[1] || at_max[3] || at_min[0] || at_min[2]};
  return out;
}

}  // namespace quadfault::core
