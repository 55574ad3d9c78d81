#include "quadfault/core/baselines/vehicle_frames.hpp"

#include <algorithm>
#include <cmath>

namespace quadfault::core::baselines {

Eigen::Quaterniond quaternion_from_euler(const Vec3& e) noexcept {
  return Eigen::Quaterniond(Eigen::AngleAxisd(e.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(e.y(), Vec3::UnitY()) *
                            Eigen::AngleAxisd(e.x(), Vec3::UnitX()));
}

Vec3 euler_from_quaternion(const Eigen::Quaterniond& q) noexcept {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  return Vec3(std::atan2(r(2, 1), r(2, 2)), -std::asin(std::clamp(r(2, 0), -1.0, 1.0)), std::atan2(r(1, 0), r(0, 0)));
}

Vec3 body_rates_from_euler_rates(const Vec3& e, const Vec3& rate) noexcept {
  const double sp = std::sin(e.x()), cp = std::cos(e.x()), st = std::sin(e.y()), ct = std::cos(e.y());
  return Vec3(rate.x() - rate.z() * st, rate.y() * cp + rate.z() * sp * ct, -rate.y() * sp + rate.z() * cp * ct);
}

}  // namespace quadfault::core::baselines
