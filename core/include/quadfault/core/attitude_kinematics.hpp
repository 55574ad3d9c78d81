#pragma once
// Attitude kinematics, the one place for the whole suite (plants, flight loop, controllers):
// ZYX Euler angles q = (phi, theta, psi) of eq 4, R_WB = Rz(psi) Ry(theta) Rx(phi) (body to world,
// world Z up), unit quaternions of the same rotation, and the maps between body rates and q'.
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "quadfault/core/types.hpp"

namespace quadfault::core {

using Mat3 = Eigen::Matrix3d;

/// R_WB = Rz(psi) Ry(theta) Rx(phi), written out in sines and cosines.
[[nodiscard]] Mat3 rotation_from_euler(const Vec3& euler_rad) noexcept;

/// The inverse of rotation_from_euler for |theta| < pi/2: phi = atan2(R21, R22),
/// theta = asin(-R20), psi = atan2(R10, R00) in (-pi, pi].
[[nodiscard]] Vec3 euler_from_rotation(const Mat3& R_WB) noexcept;

/// R_WB of ZYX Euler angles as a unit quaternion: the product qz(psi) qy(theta) qx(phi) of the
/// elementary half-angle quaternions, multiplied out,
///   w = cf ct cp + sf st sp, x = sf ct cp - cf st sp, y = cf st cp + sf ct sp, z = cf ct sp - sf st cp
/// (cf = cos(phi/2), ...; fast_trig.hpp's sin_cos, within 2 ulp).
[[nodiscard]] Eigen::Quaterniond quaternion_from_euler(const Vec3& euler_rad) noexcept;

/// ZYX Euler angles of a quaternion (normalised first), through euler_from_rotation.
[[nodiscard]] Vec3 euler_from_quaternion(const Eigen::Quaterniond& q_WB) noexcept;

/// q' = W(phi, theta) omega_B, the ZYX kinematic matrix:
///   W = [1, sin(phi) tan(theta), cos(phi) tan(theta);
///        0, cos(phi),           -sin(phi);
///        0, sin(phi)/cos(theta), cos(phi)/cos(theta)].
[[nodiscard]] Vec3 euler_rates_from_body_rates(const Vec3& euler_rad, const Vec3& omega_B_radps) noexcept;

/// The inverse map, omega_B = W^-1 q' = (phi' - psi' s_theta, theta' c_phi + psi' s_phi c_theta,
/// -theta' s_phi + psi' c_phi c_theta).
[[nodiscard]] Vec3 body_rates_from_euler_rates(const Vec3& euler_rad, const Vec3& euler_rate_radps) noexcept;

/// An angle (difference) wrapped into [-pi, pi), so that a heading loop turns the short way, for
/// any finite a: one shift of 2 pi when that is enough (|a| < 3 pi: the difference of two angles in
/// [-pi, pi], the usual case, inline for the attitude steps), std::remainder beyond (a reference
/// heading of 10 rad, say).
[[nodiscard]] double wrap_angle_far_rad(double a) noexcept;
[[nodiscard]] inline double wrap_angle_rad(double a) noexcept {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (a >= std::numbers::pi) a -= kTwoPi;
  else if (a < -std::numbers::pi) a += kTwoPi;
  else return a;
  if (a >= -std::numbers::pi && a < std::numbers::pi) return a;
  return wrap_angle_far_rad(a);
}

/// Lee et al. 2010 eq 16's feed-forward terms: the desired body rate Omega_d and its rate Omega_d',
/// both in the desired body frame Bd, seen in the current body frame B (R = R_WB, R_d = R_WBd).
struct BodyRateFeedForward {
  Vec3 omega_B_radps = Vec3::Zero();       ///< R^T R_d Omega_d
  Vec3 omega_dot_B_radps2 = Vec3::Zero();  ///< its rate in B, R^T R_d Omega_d' - Omega x (R^T R_d Omega_d)
};

/// BodyRateFeedForward from the attitude q_WB, the desired attitude q_d_WB (both normalised first),
/// Omega_d, Omega_d' and the body rate Omega (gyro_B_radps).
[[nodiscard]] BodyRateFeedForward feedforward_in_body(const Eigen::Quaterniond& q_WB, const Eigen::Quaterniond& q_d_WB,
                                                      const Vec3& omega_d_Bd_radps, const Vec3& omega_dot_d_Bd_radps2,
                                                      const Vec3& gyro_B_radps) noexcept;

/// Whether q names a rotation: finite coefficients, not all zero (so that q.normalized() is one).
[[nodiscard]] inline bool finite_nonzero(const Eigen::Quaterniond& q) noexcept {
  return q.coeffs().allFinite() && q.squaredNorm() > 0.0;
}

/// The representative with w >= 0 of a unit quaternion (PX4's matrix::Quaternion::canonical): q and
/// -q are the same rotation, and an error quaternion with w >= 0 turns the short way round.
[[nodiscard]] inline Eigen::Quaterniond short_way(const Eigen::Quaterniond& q) noexcept {
  return q.w() < 0.0 ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
}

}  // namespace quadfault::core
