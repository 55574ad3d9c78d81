#include "quadfault/core/nominal_model.hpp"

#include <algorithm>

#include "quadfault/core/validation.hpp"

namespace quadfault::core {

void InputLimits::validate() const {
  constexpr std::string_view kOwner = "InputLimits";
  require_in_range(kOwner, "max_tilt_rad", max_tilt_rad, 1e-3, 1.5);
  require_non_negative(kOwner, "min_thrust_N", min_thrust_N);
  require_positive(kOwner, "max_thrust_N", max_thrust_N);
  if (!(max_thrust_N > min_thrust_N))
    fail_parameter(kOwner, "max_thrust_N", max_thrust_N, "must be > min_thrust_N");
}

NominalInverse invert_nominal(const VehicleParams& v, const InputLimits& limits,
                              const Vec3& thrust_acc_mps2, double sin_psi, double cos_psi,
                              double cos_tilt, double yaw_cmd_rad) noexcept {
  NominalInverse out;
  const double m = v.mass_kg;
  // Eq 9, z row: U1 cos(phi) cos(theta) = m a_z.
  const double thrust_raw_N = m * thrust_acc_mps2.z() / cos_tilt;
  const double thrust_N = std::clamp(thrust_raw_N, limits.min_thrust_N, limits.max_thrust_N);
  // Eq 9, x and y rows solved for (theta, phi); with no thrust the angles are free: keep level.
  const double inv_thrust = thrust_N > 0.0 ? m / thrust_N : 0.0;
  const double pitch_raw = inv_thrust * (thrust_acc_mps2.x() * cos_psi + thrust_acc_mps2.y() * sin_psi);
  const double roll_raw = inv_thrust * (thrust_acc_mps2.x() * sin_psi - thrust_acc_mps2.y() * cos_psi);
  const double pitch = std::clamp(pitch_raw, -limits.max_tilt_rad, limits.max_tilt_rad);
  const double roll = std::clamp(roll_raw, -limits.max_tilt_rad, limits.max_tilt_rad);
  out.command = AttitudeCommand{roll, pitch, yaw_cmd_rad, thrust_N};
  out.saturated = thrust_N != thrust_raw_N || pitch != pitch_raw || roll != roll_raw;
  // Eq 9 evaluated with the clamped input: the acceleration the nominal model predicts.
  const double thrust_acc = thrust_N / m;
  out.applied_acc_mps2 = Vec3(thrust_acc * (pitch * cos_psi + roll * sin_psi),
                              thrust_acc * (pitch * sin_psi - roll * cos_psi),
                              thrust_acc * cos_tilt);
  return out;
}

}  // namespace quadfault::core
