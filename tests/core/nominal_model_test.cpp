// The nominal model near hover (eq 9-12) and its inverse, against values derived by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "quadfault/core/nominal_model.hpp"

namespace qc = quadfault::core;

TEST(NominalModel, DriftIsDragAndGravity) {
  // Eq 10 with v = (1, -2, 0.5) m/s, k = 0.017, m = 0.547:
  // F0 = -(0.017*1*1, 0.017*(-2)*2, 0.017*0.5*0.5)/0.547 - (0, 0, 9.81)
  //    = (-0.0310786, 0.1243144, -0.0077697 - 9.81).
  const qc::VehicleParams v;
  const qc::Vec3 f0 = qc::nominal_drift_W_mps2(v, qc::Vec3(1.0, -2.0, 0.5));
  EXPECT_NEAR(f0.x(), -0.017 / 0.547, 1e-12);
  EXPECT_NEAR(f0.y(), 0.068 / 0.547, 1e-12);
  EXPECT_NEAR(f0.z(), -0.00425 / 0.547 - 9.81, 1e-12);
}

TEST(NominalModel, InverseAtHoverIsWeight) {
  // a = (0, 0, g), level: U1 = m g = 5.36607 N, phi_d = theta_d = 0.
  const qc::VehicleParams v;
  const auto inv = qc::invert_nominal(v, qc::InputLimits{}, qc::Vec3(0, 0, 9.81), 0.0, 1.0, 1.0, 0.3);
  EXPECT_NEAR(inv.command.thrust_N, 0.547 * 9.81, 1e-12);
  EXPECT_DOUBLE_EQ(inv.command.euler_rad().x(), 0.0);
  EXPECT_DOUBLE_EQ(inv.command.euler_rad().y(), 0.0);
  EXPECT_DOUBLE_EQ(inv.command.euler_rad().z(), 0.3);
  EXPECT_FALSE(inv.saturated);
}

TEST(NominalModel, InverseSolvesEq9WithHeading) {
  // psi = 90 deg (sin 1, cos 0), cos_tilt = 0.9, a = (1, 0.5, 10):
  // U1 = 0.547*10/0.9 = 6.07778 N; theta = m (ax*0 + ay*1)/U1 = 0.547*0.5/6.07778 = 0.045;
  // phi = m (ax*1 - ay*0)/U1 = 0.547/6.07778 = 0.09. Eq 9 then gives back a exactly.
  const qc::VehicleParams v;
  const qc::Vec3 a(1.0, 0.5, 10.0);
  const auto inv = qc::invert_nominal(v, qc::InputLimits{}, a, 1.0, 0.0, 0.9, 0.0);
  EXPECT_NEAR(inv.command.thrust_N, 0.547 * 10.0 / 0.9, 1e-12);
  EXPECT_NEAR(inv.command.euler_rad().y(), 0.045, 1e-12);
  EXPECT_NEAR(inv.command.euler_rad().x(), 0.09, 1e-12);
  EXPECT_NEAR((inv.applied_acc_W_mps2 - a).norm(), 0.0, 1e-12);
}

TEST(NominalModel, LimitsClampAndApplyToThePrediction) {
  // a = (20, 0, 9.81), psi = 0: U1 = m g; theta_raw = 20/9.81 = 2.04 rad > 0.5 -> clamped to 0.5;
  // the applied acceleration is then (g * 0.5, 0, g).
  const qc::VehicleParams v;
  const auto inv = qc::invert_nominal(v, qc::InputLimits{}, qc::Vec3(20, 0, 9.81), 0.0, 1.0, 1.0, 0.0);
  EXPECT_TRUE(inv.saturated);
  EXPECT_DOUBLE_EQ(inv.command.euler_rad().y(), 0.5);
  EXPECT_NEAR(inv.applied_acc_W_mps2.x(), 9.81 * 0.5, 1e-12);
  // Thrust limit: a_z = 100 -> U1 = 54.7 N clamps to 22 N; a_z applied = 22/0.547.
  const auto hi = qc::invert_nominal(v, qc::InputLimits{}, qc::Vec3(0, 0, 100), 0.0, 1.0, 1.0, 0.0);
  EXPECT_TRUE(hi.saturated);
  EXPECT_DOUBLE_EQ(hi.command.thrust_N, 22.0);
  EXPECT_NEAR(hi.applied_acc_W_mps2.z(), 22.0 / 0.547, 1e-12);
}
