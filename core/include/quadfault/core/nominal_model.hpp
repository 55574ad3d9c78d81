#pragma once
// The controller's nominal model near hover (eq 9-12) and its inverse.
#include <algorithm>

#include "quadfault/core/fields.hpp"
#include "quadfault/core/types.hpp"
#include "quadfault/core/vehicle_params.hpp"

namespace quadfault::core {

/// Eq 10: F0(x) = -(1/m) (kx x'|x'|, ky y'|y'|, kz z'|z'| + m g), m/s^2, with 1/m given
/// (inverse_mass_per_kg = 1 / v.mass_kg: a product instead of a division in the hot step).
[[nodiscard]] inline Vec3 nominal_drift_W_mps2(const VehicleParams& v, double inverse_mass_per_kg,
                                             const Vec3& vel_W_mps) noexcept {
  Vec3 a = -inverse_mass_per_kg * (v.drag_coeff_kgpm.array() * vel_W_mps.array() * vel_W_mps.array().abs()).matrix();
  a.z() -= v.gravity_mps2;
  return a;
}

/// Eq 10: F0(x) = -(1/m) (kx x'|x'|, ky y'|y'|, kz z'|z'| + m g), m/s^2.
[[nodiscard]] inline Vec3 nominal_drift_W_mps2(const VehicleParams& v, const Vec3& vel_W_mps) noexcept {
  return nominal_drift_W_mps2(v, 1.0 / v.mass_kg, vel_W_mps);
}

/// Limits the inversion respects; the applied input is what these limits let through.
struct InputLimits {
  double max_tilt_rad = 0.5;     ///< |phi_d|, |theta_d| bound (rad); the paper gives none, 0.5 rad ~ 29 deg
  double min_thrust_N = 0.0;     ///< U1 lower bound (N)
  double max_thrust_N = 22.0;    ///< U1 upper bound (N); 4 F(8000 RPM) of eq 34 is 22.8 N
  void validate() const;         ///< the fields' ranges and max_thrust_N > min_thrust_N
  template <class V>
  void visit(V& v) {
    v.number("max_tilt_rad", max_tilt_rad, Need::optional, {"rad", Range::closed(1e-3, 1.5), "bound on the commanded roll and pitch |phi_d|, |theta_d|"});
    v.number("min_thrust_N", min_thrust_N, Need::optional, {"N", Range::non_negative(), "lower bound on the commanded total thrust U1"});
    v.number("max_thrust_N", max_thrust_N, Need::optional, {"N", Range::positive(), "upper bound on the commanded total thrust U1"});
  }
};

/// Result of inverting G0 (eq 11-12) for a desired thrust acceleration.
struct NominalInverse {
  AttitudeCommand command;        ///< u = (phi_d, theta_d, U1) after the limits, psi_d from the reference
  Vec3 applied_acc_W_mps2;        ///< G0(x) u for the clamped u: what the nominal model says the input gives
  bool saturated = false;         ///< true when a tilt or thrust limit was active
};

/// Inverts eq 9 for the thrust acceleration a = G0 u (m/s^2, world frame, gravity excluded):
///   U1 = m a_z / (cos phi cos theta), theta_d = m (a_x cos psi + a_y sin psi) / U1,
///   phi_d = m (a_x sin psi - a_y cos psi) / U1,
/// with cos phi cos theta from the measured attitude (cos_tilt) and psi the measured heading.
/// Limits are applied to U1 first, then to the angles; applied_acc_W_mps2 is eq 9 evaluated with the
/// clamped values, so it equals a (to rounding) when no limit is active.
[[nodiscard]] inline NominalInverse invert_nominal(const VehicleParams& v, const InputLimits& limits,
                                                   const Vec3& thrust_acc_W_mps2, double sin_psi,
                                                   double cos_psi, double cos_tilt,
                                                   double yaw_cmd_rad) noexcept {
  NominalInverse out;
  const double m = v.mass_kg;
  // Eq 9, z row: U1 cos(phi) cos(theta) = m a_z. One packed division gives a_z / cos_tilt (U1 / m)
  // and cos_tilt / a_z (m / U1) together, so that no division waits for another.
  const Eigen::Array2d quotients =
      Eigen::Array2d(thrust_acc_W_mps2.z(), cos_tilt) / Eigen::Array2d(cos_tilt, thrust_acc_W_mps2.z());
  const double thrust_raw_N = m * quotients[0];
  const double thrust_N = std::clamp(thrust_raw_N, limits.min_thrust_N, limits.max_thrust_N);
  // Eq 9, x and y rows solved for (theta, phi); with no thrust the angles are free: keep level.
  // Off the limits, U1 / m and m / U1 are the quotients; on them the clamped U1 is divided.
  const bool thrust_free = thrust_N == thrust_raw_N && thrust_N > 0.0;
  const double thrust_acc = thrust_free ? quotients[0] : thrust_N / m;
  const double inv_thrust = thrust_free ? quotients[1] : (thrust_N > 0.0 ? m / thrust_N : 0.0);
  const double pitch_raw = inv_thrust * (thrust_acc_W_mps2.x() * cos_psi + thrust_acc_W_mps2.y() * sin_psi);
  const double roll_raw = inv_thrust * (thrust_acc_W_mps2.x() * sin_psi - thrust_acc_W_mps2.y() * cos_psi);
  const double pitch = std::clamp(pitch_raw, -limits.max_tilt_rad, limits.max_tilt_rad);
  const double roll = std::clamp(roll_raw, -limits.max_tilt_rad, limits.max_tilt_rad);
  out.command = AttitudeCommand::from_euler(Vec3(roll, pitch, yaw_cmd_rad), thrust_N);
  out.saturated = thrust_N != thrust_raw_N || pitch != pitch_raw || roll != roll_raw;
  // Eq 9 evaluated with the clamped input: the acceleration the nominal model predicts.
  out.applied_acc_W_mps2 = Vec3(thrust_acc * (pitch * cos_psi + roll * sin_psi),
                              thrust_acc * (pitch * sin_psi - roll * cos_psi),
                              thrust_acc * cos_tilt);
  return out;
}

}  // namespace quadfault::core
