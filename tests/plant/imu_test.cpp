// The on-board sensors both plants provide: gyro (omega_B) and accelerometer (specific force),
// against the analytic values in hover and in a pure roll manoeuvre, and against each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "plant_test_helpers.hpp"
#include "quadfault/plant/bullet_plant.hpp"
#include "quadfault/plant/reference_plant.hpp"

namespace quadfault::plant {
namespace {

using testing::free_air;
using testing::hover_rpm;
using testing::spinning_at;

TEST(Imu, HoverReadsGravityAlongBodyZAndNoRotation) {
  // Rotors at trim, at rest in free air: every step's velocity change is zero to rounding, so the
  // accelerometer reads (0, 0, g) and the gyro 0 in both plants (tolerance 1e-9).
  const PlantConfig config = free_air();
  const core::Vec4 trim = core::Vec4::Constant(hover_rpm(config));
  BulletPlant bullet(config, spinning_at(trim));
  ReferencePlant reference(config, spinning_at(trim));
  const core::Vec3 g_B(0.0, 0.0, config.vehicle.gravity_mps2);
  EXPECT_EQ(bullet.state().specific_force_B_mps2, g_B);  // before the first step: at rest
  EXPECT_EQ(reference.state().specific_force_B_mps2, g_B);
  for (int k = 0; k < 500; ++k) {
    bullet.step(trim);
    reference.step(trim);
    ASSERT_LT((bullet.state().specific_force_B_mps2 - g_B).norm(), 1e-9) << k;
    ASSERT_LT((reference.state().specific_force_B_mps2 - g_B).norm(), 1e-9) << k;
    ASSERT_LT(bullet.state().omega_B_radps.norm(), 1e-12) << k;
    ASSERT_LT(reference.state().omega_B_radps.norm(), 1e-12) << k;
  }
}

TEST(Imu, PureRollFromRestMatchesTheRigidBodyInBothPlants) {
  // Rotor 4 at trim + d and rotor 2 at trim - d give tau_x = L (F4 - F2); rotors 1 and 3 at the
  // speed w13 with 2 M(w13) = M(trim - d) + M(trim + d) cancel the yaw torque, and tau_y = 0. With
  // no drag, omega = (p, 0, 0) so omega x J omega = 0 (diagonal J): p(t) = tau_x / Ixx t exactly,
  // and the only non-gravitational force is the thrust U1 along body Z: the accelerometer reads
  // (0, 0, U1 / m) at every instant. The rotors start at their commands (no lag transient).
  PlantConfig config = free_air();
  const core::RotorCurve& c = config.rotor;
  const double trim = hover_rpm(config), d = 62.0;
  const double w13 = std::pow((c.torque_Nm(trim - d) + c.torque_Nm(trim + d)) / (2.0 * c.torque_coeff),
                              1.0 / c.torque_exponent);
  const core::Vec4 cmd(w13, trim - d, w13, trim + d);
  const double tau_x = config.vehicle.arm_m * (c.thrust_N(trim + d) - c.thrust_N(trim - d));
  const double U1 = 2.0 * c.thrust_N(w13) + c.thrust_N(trim - d) + c.thrust_N(trim + d);
  const double roll_accel = tau_x / config.vehicle.inertia_kgm2.x();  // about 5.0 rad/s^2
  VehicleCondition still_air;
  still_air.drag_multiplier = 0.0;
  BulletPlant bullet(config, spinning_at(cmd));
  ReferencePlant reference(config, spinning_at(cmd));
  double gyro_err[2] = {0.0, 0.0}, accel_err[2] = {0.0, 0.0}, between_gyro = 0.0, between_accel = 0.0;
  for (int k = 1; k <= 300; ++k) {
    bullet.step(cmd, still_air);
    reference.step(cmd, still_air);
    const double t = k * config.dt_s;
    const core::Vec3 gyro(roll_accel * t, 0.0, 0.0), accel(0.0, 0.0, U1 / config.vehicle.mass_kg);
    const PlantState* s[2] = {&bullet.state(), &reference.state()};
    for (int i = 0; i < 2; ++i) {
      gyro_err[i] = std::max(gyro_err[i], (s[i]->omega_B_radps - gyro).norm());
      accel_err[i] = std::max(accel_err[i], (s[i]->specific_force_B_mps2 - accel).norm());
    }
    between_gyro = std::max(between_gyro, (s[0]->omega_B_radps - s[1]->omega_B_radps).norm());
    between_accel = std::max(between_accel, (s[0]->specific_force_B_mps2 - s[1]->specific_force_B_mps2).norm());
  }
  std::printf("roll 0.3 s to p = %.3f rad/s: gyro err Bullet %.2e, reference %.2e rad/s; accel err Bullet %.2e, "
              "reference %.2e m/s^2; between %.2e rad/s, %.2e m/s^2\n",
              roll_accel * 0.3, gyro_err[0], gyro_err[1], accel_err[0], accel_err[1], between_gyro, between_accel);
  EXPECT_NEAR(roll_accel, 5.0, 0.2);
  // Both integrate p' = tau_x / Ixx, constant, exactly: rounding only.
  EXPECT_LT(gyro_err[0], 1e-9);
  EXPECT_LT(gyro_err[1], 1e-9);
  // The reference (RK4, mid-step frame) is exact to second order: (p dt)^2 U1/m ~ 2e-5 m/s^2 at
  // p = 1.5 rad/s. Bullet's semi-implicit Euler applies the thrust in the step's start frame,
  // half a step (p dt / 2 = 0.75 mrad) behind the mid-step frame: 0.75e-3 * 10.4 = 7.8e-3 m/s^2.
  // Measured: Bullet 7.3e-3, reference 5.4e-6 m/s^2; gyro 3e-14 rad/s in both.
  EXPECT_LT(accel_err[1], 1e-4);
  EXPECT_LT(accel_err[0], 1e-2);
  EXPECT_LT(between_accel, 1e-2);
  EXPECT_LT(between_gyro, 1e-9);
}

TEST(Imu, FreeFallReadsNoSpecificForce) {
  // Rotors at the minimum speed (1 RPM: thrust kF 1^eF ~ 2.6e-5 N) and no drag: the accelerometer
  // reads U1 / m ~ 2e-4 m/s^2 along body Z, nothing else (measured below 2e-4).
  const PlantConfig config = free_air();
  VehicleCondition still_air;
  still_air.drag_multiplier = 0.0;
  const core::Vec4 idle = core::Vec4::Constant(config.rotor.min_speed_rpm);
  BulletPlant bullet(config, spinning_at(idle, core::Vec3(0.0, 0.0, 5.0)));
  ReferencePlant reference(config, spinning_at(idle, core::Vec3(0.0, 0.0, 5.0)));
  for (int k = 0; k < 200; ++k) {
    bullet.step(idle, still_air);
    reference.step(idle, still_air);
  }
  EXPECT_LT(bullet.state().specific_force_B_mps2.norm(), 1e-3);
  EXPECT_LT(reference.state().specific_force_B_mps2.norm(), 1e-3);
  EXPECT_LT(bullet.state().vel_W_mps.z(), -1.9);  // it does fall: -g * 0.2 s
}

}  // namespace
}  // namespace quadfault::plant
