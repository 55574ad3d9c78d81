#pragma once
// Conversions between the suite's Euler-angle interfaces (ZYX, R_WB = Rz(psi) Ry(theta) Rx(phi),
// world Z up) and the quaternion / body-rate form the baseline laws work in.
#include <Eigen/Geometry>

#include "quadfault/core/types.hpp"

namespace quadfault::core::baselines {

/// R_WB of ZYX Euler angles (phi, theta, psi) as a unit quaternion.
[[nodiscard]] Eigen::Quaterniond quaternion_from_euler(const Vec3& euler_rad) noexcept;
/// ZYX Euler angles of a rotation: phi = atan2(R21, R22), theta = -asin(R20), psi = atan2(R10, R00).
[[nodiscard]] Vec3 euler_from_quaternion(const Eigen::Quaterniond& q_WB) noexcept;
/// Body rates from ZYX Euler rates: omega_B = (phi' - psi' s_theta, theta' c_phi + psi' s_phi c_theta,
/// -theta' s_phi + psi' c_phi c_theta).
[[nodiscard]] Vec3 body_rates_from_euler_rates(const Vec3& euler_rad, const Vec3& euler_rate_radps) noexcept;

}  // namespace quadfault::core::baselines
