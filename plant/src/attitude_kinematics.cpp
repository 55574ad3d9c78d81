#include "quadfault/plant/attitude_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace quadfault::plant {

Mat3 rotation_from_euler(const core::Vec3& euler_rad) noexcept {
  const double sf = std::sin(euler_rad.x()), cf = std::cos(euler_rad.x());
  const double st = std::sin(euler_rad.y()), ct = std::cos(euler_rad.y());
  const double sp = std::sin(euler_rad.z()), cp = std::cos(euler_rad.z());
  Mat3 R;
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
       sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
       -st, ct * sf, ct * cf;
  return R;
}

core::Vec3 euler_from_rotation(const Mat3& R_WB) noexcept {
  const double phi = std::atan2(R_WB(2, 1), R_WB(2, 2));
  const double theta = std::asin(std::clamp(-R_WB(2, 0), -1.0, 1.0));
  const double psi = std::atan2(R_WB(1, 0), R_WB(0, 0));
  return {phi, theta, psi};
}

core::Vec3 euler_rates_from_body_rates(const core::Vec3& euler_rad,
                                       const core::Vec3& omega_B_radps) noexcept {
  const double sf = std::sin(euler_rad.x()), cf = std::cos(euler_rad.x());
  const double ct = std::cos(euler_rad.y()), tt = std::tan(euler_rad.y());
  const double p = omega_B_radps.x(), q = omega_B_radps.y(), r = omega_B_radps.z();
  return {p + sf * tt * q + cf * tt * r, cf * q - sf * r, (sf * q + cf * r) / ct};
}

}  // namespace quadfault::plant
