// AttitudeCommand: the paper's Euler command converts into the quaternion form exactly (the same
// rotation), checked against independent constructions; the quaternion form keeps what it is given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>

#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/core/types.hpp"

namespace qc = quadfault::core;

namespace {

/// R_WB = Rz(psi) Ry(theta) Rx(phi) as Eigen's product of three angle-axis rotations.
Eigen::Matrix3d angle_axis_product(const qc::Vec3& e) {
  return (Eigen::AngleAxisd(e.z(), qc::Vec3::UnitZ()) * Eigen::AngleAxisd(e.y(), qc::Vec3::UnitY()) *
          Eigen::AngleAxisd(e.x(), qc::Vec3::UnitX()))
      .toRotationMatrix();
}

TEST(AttitudeCommand, EulerCommandBecomesTheSameRotationAsAQuaternion) {
  // 10000 random commands over the whole range the laws produce (|phi|, |theta| < 1.5 rad, any
  // heading): the quaternion of from_euler against Eigen's angle-axis product and against the
  // closed-form R_WB of eq 4 (attitude_kinematics.hpp), and its unit norm. A double rotation of
  // norm ~1 carries ~1e-16 per element; tolerance 1e-14 (measured max 1.55e-15).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> tilt(-1.5, 1.5), heading(-3.14159, 3.14159), thrust(0.0, 20.0);
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const qc::Vec3 e(tilt(rng), tilt(rng), heading(rng));
    const double u1 = thrust(rng);
    const qc::AttitudeCommand cmd = qc::AttitudeCommand::from_euler(e, u1);
    const Eigen::Matrix3d R = cmd.attitude().toRotationMatrix();
    worst = std::max({worst, (R - angle_axis_product(e)).cwiseAbs().maxCoeff(),
                      (R - qc::rotation_from_euler(e)).cwiseAbs().maxCoeff(), std::abs(cmd.attitude().norm() - 1.0)});
    // The Euler form is kept bit for bit (the paper's attitude law reads it), so is the thrust.
    ASSERT_EQ(cmd.euler_rad(), e);
    ASSERT_EQ(cmd.thrust_N, u1);
    ASSERT_EQ(cmd.body_rate_ff_Bd_radps, qc::Vec3::Zero());
  }
  std::printf("from_euler: max element error of R_WB against the angle-axis product and eq 4: %.2e\n", worst);
  EXPECT_LT(worst, 1e-14);
}

TEST(AttitudeCommand, HalfAngleQuaternionOfAPureRotationIsExact) {
  // A rotation by a about one axis is (cos a/2, sin a/2 * axis): independent of any product
  // (from_euler's sines are fast_trig.hpp's, within 2 ulp: tolerance 4e-16).
  const double a = 0.7;
  const Eigen::Quaterniond roll = qc::AttitudeCommand::from_euler(qc::Vec3(a, 0, 0), 1.0).attitude();
  const Eigen::Quaterniond pitch = qc::AttitudeCommand::from_euler(qc::Vec3(0, a, 0), 1.0).attitude();
  const Eigen::Quaterniond yaw = qc::AttitudeCommand::from_euler(qc::Vec3(0, 0, a), 1.0).attitude();
  EXPECT_NEAR((roll.coeffs() - Eigen::Vector4d(std::sin(a / 2), 0, 0, std::cos(a / 2))).norm(), 0.0, 4e-16);
  EXPECT_NEAR((pitch.coeffs() - Eigen::Vector4d(0, std::sin(a / 2), 0, std::cos(a / 2))).norm(), 0.0, 4e-16);
  EXPECT_NEAR((yaw.coeffs() - Eigen::Vector4d(0, 0, std::sin(a / 2), std::cos(a / 2))).norm(), 0.0, 4e-16);
}

TEST(AttitudeCommand, QuaternionCommandKeepsItsAttitudeAndFeedForward) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, qc::Vec3(1, 2, 3).normalized()));
  const qc::Vec3 rate(0.1, -0.2, 0.3), accel(1.0, 2.0, -3.0);
  const qc::AttitudeCommand cmd = qc::AttitudeCommand::from_attitude(q, 5.0, rate, accel);
  EXPECT_EQ(cmd.attitude().coeffs(), q.coeffs());
  EXPECT_EQ(cmd.body_rate_ff_Bd_radps, rate);
  EXPECT_EQ(cmd.angular_accel_ff_Bd_radps2, accel);
  EXPECT_EQ(cmd.thrust_N, 5.0);
  // Its Euler form is the same rotation (ZYX angles of q, within rounding).
  EXPECT_LT((qc::rotation_from_euler(cmd.euler_rad()) - q.toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_TRUE(cmd.all_finite());
  EXPECT_FALSE(qc::AttitudeCommand::from_attitude(q, std::nan(""), rate, accel).all_finite());
  EXPECT_FALSE(qc::AttitudeCommand::from_attitude(q, 5.0, qc::Vec3(0, std::nan(""), 0)).all_finite());
  EXPECT_FALSE(qc::AttitudeCommand::from_attitude(Eigen::Quaterniond(0, 0, 0, 0), 5.0).all_finite());
  // The default command is level with heading 0 in both forms.
  const qc::AttitudeCommand level;
  EXPECT_EQ(level.euler_rad(), qc::Vec3::Zero());
  EXPECT_EQ(level.attitude().coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

}  // namespace
