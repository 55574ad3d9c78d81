// The trajectory law (eq 13-21) against one step computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "quadfault/core/backstepping_position.hpp"

namespace qc = quadfault::core;

namespace {
qc::BacksteppingParams plain() {
  qc::BacksteppingParams p;
  p.use_observer = false;
  return p;
}
}  // namespace

TEST(BacksteppingLaw, FirstStepMatchesEq13To21) {
  // Paper gains (eq 39): c1p = 2, c1i = 0.05, c2 = 5. Vehicle at x1 = (0, 0, 1), x2 = (0.2, 0, -0.1),
  // level, psi = 0; reference y_r = (0.5, 0, 1.5), y_r' = y_r'' = 0; int(z1) = 0 at the first step.
  // z1 = (-0.5, 0, -0.5); alpha1 = -2 z1 = (1, 0, 1); z2 = x2 - alpha1 = (-0.8, 0, -1.1);
  // alpha1' = -2 x2 - 0.05 z1 = (-0.4 + 0.025, 0, 0.2 + 0.025) = (-0.375, 0, 0.225);
  // F0 = -(0.017*0.04, 0, -0.017*0.01)/0.547 - g e_z = (-0.00124314, 0, 0.00031079 - 9.81);
  // a = -5 z2 + alpha1' - F0 = (4 - 0.375 + 0.00124314, 0, 5.5 + 0.225 - 0.00031079 + 9.81)
  //   = (3.62624314, 0, 15.53468921).
  // U1 = m a_z = 8.49747500 N; theta_d = m a_x / U1 = a_x / a_z = 0.23342988; phi_d = 0.
  const qc::VehicleParams v;
  qc::BacksteppingPositionController ctl("bs", v, plain());
  qc::PositionMeasurement m;
  m.pos_W_m = qc::Vec3(0, 0, 1);
  m.vel_W_mps = qc::Vec3(0.2, 0, -0.1);
  ctl.reset(m);
  qc::Reference r;
  r.pos_W_m = qc::Vec3(0.5, 0, 1.5);
  qc::AttitudeCommand cmd;
  ASSERT_TRUE(ctl.step(m, r, 0.02, cmd));
  const double ax = 4.0 - 0.375 + 0.017 * 0.04 / 0.547;
  const double az = 5.5 + 0.225 - 0.017 * 0.01 / 0.547 + 9.81;
  EXPECT_NEAR(cmd.thrust_N, 0.547 * az, 1e-9);
  EXPECT_NEAR(cmd.euler_rad().y(), ax / az, 1e-9);
  EXPECT_NEAR(cmd.euler_rad().x(), 0.0, 1e-12);
  EXPECT_NEAR((ctl.last_velocity_error_W_mps() - qc::Vec3(-0.8, 0, -1.1)).norm(), 0.0, 1e-12);
}

TEST(BacksteppingLaw, IntegralEntersAtTheSecondStep) {
  // Hold the same state for a second step of dt = 0.02 s: int(z1) = 0.02 z1 = (-0.01, 0, -0.01);
  // alpha1 gains -c1i int(z1) = +0.0005 per axis, so z2 drops by 0.0005 and a gains 5 * 0.0005.
  const qc::VehicleParams v;
  qc::BacksteppingPositionController ctl("bs", v, plain());
  qc::PositionMeasurement m;
  m.pos_W_m = qc::Vec3(0, 0, 1);
  ctl.reset(m);
  qc::Reference r;
  r.pos_W_m = qc::Vec3(0, 0, 1.5);
  qc::AttitudeCommand first, second;
  ASSERT_TRUE(ctl.step(m, r, 0.02, first));
  ASSERT_TRUE(ctl.step(m, r, 0.02, second));
  EXPECT_NEAR(second.thrust_N - first.thrust_N, 0.547 * 5.0 * 0.0005, 1e-12);
}

TEST(BacksteppingLaw, RejectsNonFiniteInputWithoutTouchingState) {
  const qc::VehicleParams v;
  qc::BacksteppingPositionController ctl("dob", v, qc::BacksteppingParams{});
  qc::PositionMeasurement m;
  ctl.reset(m);
  qc::Reference r;
  qc::AttitudeCommand cmd = qc::AttitudeCommand::from_euler(qc::Vec3(0.1, 0.2, 0.3), 4.0);
  qc::PositionMeasurement bad = m;
  bad.vel_W_mps.y() = std::nan("");
  EXPECT_FALSE(ctl.step(bad, r, 0.02, cmd));
  EXPECT_DOUBLE_EQ(cmd.thrust_N, 4.0);
  qc::Reference bad_ref;
  bad_ref.pos_W_m.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(ctl.step(m, bad_ref, 0.02, cmd));
  EXPECT_FALSE(ctl.step(m, r, 0.0, cmd));
  EXPECT_DOUBLE_EQ(cmd.euler_rad().x(), 0.1);
  EXPECT_EQ(ctl.disturbance_estimate_W_mps2(), qc::Vec3::Zero());
}
