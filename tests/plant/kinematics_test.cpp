// ZYX Euler kinematics against Eigen's rotations (an independent construction).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "quadfault/plant/attitude_kinematics.hpp"

namespace quadfault::plant {
namespace {

TEST(AttitudeKinematics, RotationMatchesEigenAngleAxisProduct) {
  const core::Vec3 euler(0.3, -0.2, 2.5);
  const Mat3 expected = (Eigen::AngleAxisd(euler.z(), core::Vec3::UnitZ()) *
                         Eigen::AngleAxisd(euler.y(), core::Vec3::UnitY()) *
                         Eigen::AngleAxisd(euler.x(), core::Vec3::UnitX())).toRotationMatrix();
  EXPECT_LT((rotation_from_euler(euler) - expected).norm(), 1e-15);
  EXPECT_LT((euler_from_rotation(expected) - euler).norm(), 1e-14);
}

TEST(AttitudeKinematics, EulerRatesMatchFiniteDifferenceOfTheRotation) {
  // R(t + h) = R(t) exp(h [omega_B]x); the Euler angles of R(t + h) minus those of R(t), over h,
  // approach W omega_B (central difference, h = 1e-6: error ~h^2, tolerance 1e-6).
  const core::Vec3 euler(0.4, 0.3, -1.0), omega_B(0.7, -1.1, 0.5);
  const Mat3 R = rotation_from_euler(euler);
  const double h = 1e-6;
  const Mat3 step_fwd = Eigen::AngleAxisd(h * omega_B.norm(), omega_B.normalized()).toRotationMatrix();
  const Mat3 step_back = Eigen::AngleAxisd(-h * omega_B.norm(), omega_B.normalized()).toRotationMatrix();
  const core::Vec3 numeric =
      (euler_from_rotation(R * step_fwd) - euler_from_rotation(R * step_back)) / (2.0 * h);
  EXPECT_LT((euler_rates_from_body_rates(euler, omega_B) - numeric).norm(), 1e-6);
}

}  // namespace
}  // namespace quadfault::plant
