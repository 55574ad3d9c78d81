// BulletPlant against values derived by hand from eq 1-3, 34-35 and eq 2.
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "plant_test_helpers.hpp"
#include "quadfault/plant/bullet_plant.hpp"

namespace quadfault::plant {
namespace {

using namespace testing;  // plant_test_helpers.hpp

TEST(BulletPlant, HoverTrimHoldsPositionForTenSeconds) {
  const PlantConfig config = free_air();
  // (0.547 * 9.81 / 4 / 2.56e-5)^(1/1.37) = 52403^(1/1.37) = e^7.93191 = 2784.75 RPM
  // (model.md: "about 2790").
  EXPECT_NEAR(hover_rpm(config), 2784.75, 0.01);
  const PlantState s = hold_trim<BulletPlant>(config, 10000);
  const double drift_m = (s.pos_W_m - core::Vec3(0.0, 0.0, 1.0)).norm();
  const double tilt_rad = std::acos(std::min(1.0, s.R_WB(2, 2)));
  // Tolerance 1e-9 m: four equal thrusts sum to m g up to rounding (measured ~1e-13 m).
  EXPECT_LT(drift_m, 1e-9) << "drift " << drift_m;
  EXPECT_LT(tilt_rad, 1e-9);
  EXPECT_NEAR(s.t_s, 10.0, 1e-12);
}

TEST(BulletPlant, FreeFallWithoutRotorsOrDrag) {
  // Rotors cut (efficiency 0) and drag off: z(t) = z0 - g t^2 / 2. Bullet integrates
  // semi-implicitly (v first, then x), which falls g dt t / 2 further: 4.9 mm at t = 1 s.
  const PlantConfig config = free_air();
  const PlantState s = drop<BulletPlant>(config, 100.0, 0.0, 1000);
  const double g = config.vehicle.gravity_mps2, t = 1.0, dt = config.dt_s;
  EXPECT_NEAR(s.vel_W_mps.z(), -g * t, 1e-9);
  EXPECT_NEAR(s.pos_W_m.z(), 100.0 - 0.5 * g * t * t - 0.5 * g * dt * t, 1e-9);  // measured ~1e-12
  EXPECT_NEAR(s.pos_W_m.x(), 0.0, 1e-12);
}

TEST(BulletPlant, FallWithDragApproachesTerminalSpeed) {
  // Rotors cut, drag on: m v' = -m g + k v^2 gives v(t) = -v_t tanh(g t / v_t), v_t = sqrt(m g / k)
  // = sqrt(0.547 * 9.81 / 0.017) = 17.77 m/s. Tolerance 1e-3 relative (first-order integrator at
  // 1 kHz; measured ~3e-4).
  const PlantConfig config = free_air();
  const double g = config.vehicle.gravity_mps2;
  const double v_t = std::sqrt(config.vehicle.mass_kg * g / config.vehicle.drag_coeff_kgpm.z());
  for (int second : {1, 3, 5}) {
    const double v = drop<BulletPlant>(config, 500.0, 1.0, 1000 * second).vel_W_mps.z();
    const double expected = -v_t * std::tanh(g * second / v_t);
    EXPECT_NEAR(v, expected, 1e-3 * std::abs(expected)) << "t = " << second;
  }
}

TEST(BulletPlant, WindDragPushesAlongTheAir) {
  // Hover trim in a 4 m/s wind along -X (Fig 7c): at rest v_rel = v - wind = (4, 0, 0) m/s, so
  // F_x = -k v_rel |v_rel| = -0.017 * 16 = -0.272 N: the air pushes the vehicle downwind (-X) at
  // 0.272 / 0.547 = 0.497 m/s^2 over the first step (tolerance 1e-9, rounding only).
  const PlantConfig config = free_air();
  const core::Vec4 trim = core::Vec4::Constant(hover_rpm(config));
  VehicleCondition windy;
  windy.wind_W_mps = core::Vec3(-4.0, 0.0, 0.0);
  BulletPlant plant(config, spinning_at(trim));
  plant.step(trim, windy);
  const double ax = plant.state().vel_W_mps.x() / config.dt_s;
  EXPECT_NEAR(ax, -0.017 * 16.0 / 0.547, 1e-9);
  windy.drag_multiplier = 2.0;  // the fan study's board nearly doubles the drag
  BulletPlant boarded(config, spinning_at(trim));
  boarded.step(trim, windy);
  EXPECT_NEAR(boarded.state().vel_W_mps.x() / config.dt_s, 2.0 * ax, 1e-9);
}

TEST(BulletPlant, ThrustAndTorqueFromKnownRotorSpeeds) {
  // Rotors held at these speeds (no lag: already there). Over the first step from rest,
  // a_z = sum F_i / m - g and I omega' = (L (F4 - F2), L (F3 - F1), M1 - M2 + M3 - M4) (eq 1, 3),
  // F_i = 2.56e-5 Omega^1.37, M_i = 1.20e-6 Omega^1.25 (eq 34-35), evaluated here with std::pow.
  const PlantConfig config = free_air();
  const core::Vec4 speed(3000.0, 2800.0, 2600.0, 2900.0);
  BulletPlant plant(config, spinning_at(speed));
  plant.step(speed);
  const core::RotorCurve& c = config.rotor;
  const double F[4] = {c.thrust_N(speed[0]), c.thrust_N(speed[1]), c.thrust_N(speed[2]), c.thrust_N(speed[3])};
  const double M[4] = {c.torque_Nm(speed[0]), c.torque_Nm(speed[1]), c.torque_Nm(speed[2]), c.torque_Nm(speed[3])};
  const double L = config.vehicle.arm_m, m = config.vehicle.mass_kg;
  const core::Vec3 I = config.vehicle.inertia_kgm2;
  const core::Vec3 expected_alpha((F[3] - F[1]) * L / I.x(), (F[2] - F[0]) * L / I.y(),
                                  (M[0] - M[1] + M[2] - M[3]) / I.z());
  const double expected_az = (F[0] + F[1] + F[2] + F[3]) / m - config.vehicle.gravity_mps2;
  const core::Vec3 alpha = plant.state().omega_B_radps / config.dt_s;
  // Tolerance 1e-6 relative: Bullet's implicit gyroscopic term acts on the omega it just produced
  // (omega x I omega ~ 1e-8 of the torque here); measured ~1e-9.
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(alpha[i], expected_alpha[i], 1e-6 * expected_alpha.norm()) << "axis " << i;
  EXPECT_NEAR(plant.state().vel_W_mps.z() / config.dt_s, expected_az, 1e-9);
  // Signs of eq 1: rotor 4 (+Y) faster than 2 rolls +X; rotor 1 (+X) faster than 3 pitches -Y.
  EXPECT_GT(alpha.x(), 0.0);
  EXPECT_LT(alpha.y(), 0.0);
}

TEST(BulletPlant, RotorLagStepResponse) {
  // Eq 2, 2400 -> 3200 RPM (Fig 6a): Omega(t) = 3200 - 800 e^(-t/tau), tau = 0.017 s;
  // the plant's update is exact for a held command (tolerance 1e-9 RPM, measured ~1e-12).
  const PlantConfig config = free_air();
  BulletPlant plant(config, spinning_at(core::Vec4::Constant(2400.0)));
  const core::Vec4 cmd = core::Vec4::Constant(3200.0);
  for (int k = 1; k <= 100; ++k) {
    plant.step(cmd);
    if (k % 17 == 0 || k == 51) {
      const double t = k * config.dt_s;
      const double expected = 3200.0 - 800.0 * std::exp(-t / config.rotor_time_constant_s);
      EXPECT_NEAR(plant.state().rotor_speed_rpm[0], expected, 1e-9) << "t = " << t;
    }
  }
  // 3 tau = 51 ms: 95 % of the step, the paper's "about 0.05 s" of Fig 6a.
}

TEST(BulletPlant, RotorCommandClampedToSpeedLimits) {
  const PlantConfig config = free_air();
  BulletPlant plant(config, spinning_at(core::Vec4::Constant(2000.0)));
  run_for(plant, core::Vec4(9000.0, -50.0, 0.0, 8000.0), VehicleCondition{}, 1000);
  EXPECT_NEAR(plant.state().rotor_speed_rpm[0], 8000.0, 1e-6);
  EXPECT_NEAR(plant.state().rotor_speed_rpm[1], 1.0, 1e-6);
  EXPECT_NEAR(plant.state().rotor_speed_rpm[2], 1.0, 1e-6);
}

TEST(BulletPlant, BodyNeverSleepsOnTheGround) {
  // Resting on the ground for 5 s (Bullet's deactivation time is 2 s), then spin up: it must take off.
  PlantConfig config;
  const core::Vec4 idle = core::Vec4::Constant(1.0);
  BulletPlant plant(config, spinning_at(idle, core::Vec3(0.0, 0.0, kBodyHalfHeight_m)));
  EXPECT_EQ(plant.activation_state(), DISABLE_DEACTIVATION);
  run_for(plant, idle, VehicleCondition{}, 5000);
  EXPECT_EQ(plant.activation_state(), DISABLE_DEACTIVATION);
  EXPECT_TRUE(plant.body_active());
  EXPECT_NEAR(plant.state().pos_W_m.z(), kBodyHalfHeight_m, 2e-3) << "resting on the ground box";
  run_for(plant, core::Vec4::Constant(1.2 * hover_rpm(config)), VehicleCondition{}, 1000);
  EXPECT_GT(plant.state().pos_W_m.z(), 0.3);
}

TEST(BulletPlant, PayloadAtTheOriginSlowsTheClimb) {
  // 200 g at the body origin (Fig 7a) with hover-trim rotors: a_z = m g / (m + 0.2) - g = -2.627 m/s^2.
  const PlantConfig config = free_air();
  const core::Vec4 trim = core::Vec4::Constant(hover_rpm(config));
  VehicleCondition loaded;
  loaded.attach(AttachedMass{0.2, core::Vec3::Zero()});
  BulletPlant plant(config, spinning_at(trim));
  plant.step(trim, loaded);
  const double g = config.vehicle.gravity_mps2, m = config.vehicle.mass_kg;
  EXPECT_NEAR(plant.state().vel_W_mps.z() / config.dt_s, m * g / (m + 0.2) - g, 1e-9);
  EXPECT_NEAR(plant.mass_properties().mass_kg, m + 0.2, 1e-15);
}

TEST(BulletPlant, OffsetPayloadPitchesAboutTheNewCentreOfMass) {
  // 200 g at (0.1, 0, 0) m: c = 0.02 / 0.747 = 0.02677 m along X_B; equal thrusts U1 = m g act at
  // the hubs, so about c the torque is -c x (0, 0, U1) = (0, c U1, 0), and
  // J_yy = 0.0033 + 0.2 * 0.01 - 0.747 c^2 = 0.004765 kg m^2: omega_y' = c U1 / J_yy = 30.1 rad/s^2.
  const PlantConfig config = free_air();
  const core::Vec4 trim = core::Vec4::Constant(hover_rpm(config));
  VehicleCondition loaded;
  loaded.attach(AttachedMass{0.2, core::Vec3(0.1, 0.0, 0.0)});
  BulletPlant plant(config, spinning_at(trim));
  plant.step(trim, loaded);
  const double M = config.vehicle.mass_kg + 0.2, c = 0.2 * 0.1 / M;
  const double U1 = config.vehicle.mass_kg * config.vehicle.gravity_mps2;
  const double J_yy = 0.0033 + 0.2 * 0.01 - M * c * c;
  EXPECT_NEAR(plant.mass_properties().com_B_m.x(), c, 1e-15);
  EXPECT_NEAR(plant.state().omega_B_radps.y() / config.dt_s, c * U1 / J_yy, 1e-6 * c * U1 / J_yy);
  // The tracked point (body origin) did not jump when the payload attached.
  EXPECT_NEAR((plant.state().pos_W_m - core::Vec3(0.0, 0.0, 1.0)).norm(), 0.0, 1e-5);
}

}  // namespace
}  // namespace quadfault::plant
