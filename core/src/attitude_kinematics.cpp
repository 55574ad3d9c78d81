#include "quadfault/core/attitude_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "quadfault/core/detail/fast_trig.hpp"

namespace quadfault::core {

Mat3 rotation_from_euler(const Vec3& euler_rad) noexcept {
  const double sf = std::sin(euler_rad.x()), cf = std::cos(euler_rad.x());
  const double st = std::sin(euler_rad.y()), ct = std::cos(euler_rad.y());
  const double sp = std::sin(euler_rad.z()), cp = std::cos(euler_rad.z());
  Mat3 R;
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
       sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
       -st, ct * sf, ct * cf;
  return R;
}

Vec3 euler_from_rotation(const Mat3& R_WB) noexcept {
  const double phi = std::atan2(R_WB(2, 1), R_WB(2, 2));
  const double theta = std::asin(std::clamp(-R_WB(2, 0), -1.0, 1.0));
  const double psi = std::atan2(R_WB(1, 0), R_WB(0, 0));
  return {phi, theta, psi};
}

Eigen::Quaterniond quaternion_from_euler(const Vec3& e) noexcept {
  const SinCos f = sin_cos(0.5 * e.x()), t = sin_cos(0.5 * e.y()), p = sin_cos(0.5 * e.z());
  return Eigen::Quaterniond(f.cos * t.cos * p.cos + f.sin * t.sin * p.sin,   // w
                            f.sin * t.cos * p.cos - f.cos * t.sin * p.sin,   // x
                            f.cos * t.sin * p.cos + f.sin * t.cos * p.sin,   // y
                            f.cos * t.cos * p.sin - f.sin * t.sin * p.cos);  // z
}

Vec3 euler_from_quaternion(const Eigen::Quaterniond& q_WB) noexcept {
  return euler_from_rotation(q_WB.normalized().toRotationMatrix());
}

Vec3 euler_rates_from_body_rates(const Vec3& euler_rad, const Vec3& omega_B_radps) noexcept {
  const double sf = std::sin(euler_rad.x()), cf = std::cos(euler_rad.x());
  const double ct = std::cos(euler_rad.y()), tt = std::tan(euler_rad.y());
  const double p = omega_B_radps.x(), q = omega_B_radps.y(), r = omega_B_radps.z();
  return {p + sf * tt * q + cf * tt * r, cf * q - sf * r, (sf * q + cf * r) / ct};
}

Vec3 body_rates_from_euler_rates(const Vec3& e, const Vec3& rate) noexcept {
  const double sp = std::sin(e.x()), cp = std::cos(e.x()), st = std::sin(e.y()), ct = std::cos(e.y());
  return Vec3(rate.x() - rate.z() * st, rate.y() * cp + rate.z() * sp * ct, -rate.y() * sp + rate.z() * cp * ct);
}

BodyRateFeedForward feedforward_in_body(const Eigen::Quaterniond& q_WB, const Eigen::Quaterniond& q_d_WB,
                                        const Vec3& omega_d_Bd_radps, const Vec3& omega_dot_d_Bd_radps2,
                                        const Vec3& gyro_B_radps) noexcept {
  const Mat3 rt_rd = q_WB.normalized().toRotationMatrix().transpose() * q_d_WB.normalized().toRotationMatrix();
  BodyRateFeedForward ff;
  ff.omega_B_radps = rt_rd * omega_d_Bd_radps;
  ff.omega_dot_B_radps2 = rt_rd * omega_dot_d_Bd_radps2 - gyro_B_radps.cross(ff.omega_B_radps);
  return ff;
}

double wrap_angle_far_rad(double a) noexcept {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double r = std::remainder(a, kTwoPi);  // in [-pi, pi]; NaN stays NaN
  return r >= std::numbers::pi ? r - kTwoPi : r;
}

}  // namespace quadfault::core
