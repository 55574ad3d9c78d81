#pragma once
// ZYX Euler angles q = (phi, theta, psi) of eq 4 and the kinematics between body rates and q'.
#include <Eigen/Core>

#include "quadfault/core/types.hpp"

namespace quadfault::plant {

using Mat3 = Eigen::Matrix3d;

/// R_WB = Rz(psi) Ry(theta) Rx(phi): body to world (Z up), the rotation behind eq 4.
[[nodiscard]] Mat3 rotation_from_euler(const core::Vec3& euler_rad) noexcept;

/// The inverse of rotation_from_euler for |theta| < pi/2: (phi, theta, psi) with psi in (-pi, pi].
[[nodiscard]] core::Vec3 euler_from_rotation(const Mat3& R_WB) noexcept;

/// q' = W(phi, theta) omega_B, the ZYX kinematic matrix:
///   W = [1, sin(phi) tan(theta), cos(phi) tan(theta);
///        0, cos(phi),           -sin(phi);
///        0, sin(phi)/cos(theta), cos(phi)/cos(theta)].
[[nodiscard]] core::Vec3 euler_rates_from_body_rates(const core::Vec3& euler_rad,
                                                     const core::Vec3& omega_B_radps) noexcept;

}  // namespace quadfault::plant
