// The reference plant's floor (plant/include/quadfault/plant/detail/floor_contact.hpp: the collision
// box's corners as unilateral contacts with Coulomb friction) against the rigid-body mechanics of
// a box on a plane, derived by hand: resting, the tipping limit and the start of a tip, sliding
// to a stop, an inelastic landing.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_helpers.hpp"
#include "quadfault/plant/reference_plant.hpp"

namespace quadfault::plant {
namespace {

using testing::spinning_at;

constexpr double kFriction = 0.25;  // Bullet's contact: 0.5 x 0.5 (floor_contact.hpp)

/// Rotor speeds for thrusts F (eq 34 inverted), rotor order of eq 1.
core::Vec4 speeds_for(const PlantConfig& c, const core::Vec4& thrust_N) {
  core::Vec4 speed_rpm;
  for (int i = 0; i < 4; ++i) speed_rpm[i] = c.rotor.speed_for_thrust_rpm(thrust_N[i]);
  return speed_rpm;
}

/// Resting on the floor (body origin kBodyHalfHeight_m above it), rotors at speed_rpm already, no drag.
struct OnTheFloor {
  PlantConfig config;
  core::Vec4 speed_rpm;
  ReferencePlant plant;
  VehicleCondition still_air;
  OnTheFloor(const core::Vec4& thrust_N, const core::Vec3& vel_W_mps = core::Vec3::Zero())
      : speed_rpm(speeds_for(config, thrust_N)), plant(config, start(speed_rpm, vel_W_mps)) {
    still_air.drag_multiplier = 0.0;
  }
  static PlantInitialState start(const core::Vec4& speed_rpm, const core::Vec3& vel_W_mps) {
    PlantInitialState s = spinning_at(speed_rpm, core::Vec3(0.0, 0.0, kBodyHalfHeight_m));
    s.vel_W_mps = vel_W_mps;
    return s;
  }
  void step() { plant.step(speed_rpm, still_air); }
  [[nodiscard]] double weight_N() const { return config.vehicle.mass_kg * config.vehicle.gravity_mps2; }
};

TEST(FloorContact, RestsWithTheThrustBelowTheWeight) {
  // 80 % of the weight, level: the floor carries the rest; the free step's drop g' h^2 / 2 is undone
  // by the impulse held over the step, so nothing moves but what the sequential impulses leave of
  // their residual (they stop at 1e-8 N s; measured after 2 s: 1.7e-10 m, 2.0e-10 in R, velocities
  // below 1e-18). Tolerances 1e-9.
  PlantConfig config;
  const double quarter_N = 0.8 * config.vehicle.mass_kg * config.vehicle.gravity_mps2 / 4.0;
  OnTheFloor floor(core::Vec4::Constant(quarter_N));
  for (int k = 0; k < 2000; ++k) floor.step();
  const PlantState& s = floor.plant.state();
  EXPECT_TRUE(s.ground_contact);
  EXPECT_LT((s.pos_W_m - core::Vec3(0.0, 0.0, kBodyHalfHeight_m)).norm(), 1e-9);
  EXPECT_LT(s.vel_W_mps.norm(), 1e-9);
  EXPECT_LT(s.omega_B_radps.norm(), 1e-9);
  EXPECT_LT((s.R_WB - Mat3::Identity()).norm(), 1e-9);
  // At rest the accelerometer reads +g along body Z.
  EXPECT_NEAR(s.specific_force_B_mps2.z(), config.vehicle.gravity_mps2, 1e-9);
}

/// Thrust U split so that U2 = (F4 - F2) L = roll_torque_Nm (eq 1), F1 = F3 = U / 4.
core::Vec4 thrust_with_roll(const PlantConfig& c, double collective_N, double roll_torque_Nm) {
  const double half_difference_N = 0.5 * roll_torque_Nm / c.vehicle.arm_m;
  const double quarter_N = collective_N / 4.0;
  return {quarter_N, quarter_N - half_difference_N, quarter_N, quarter_N + half_difference_N};
}

TEST(FloorContact, HoldsARollTorqueBelowTheTippingMomentAndTipsAboveIt) {
  // A box of half width L on the floor, net load N = m g - U down through the centre of mass: it
  // stays level while the roll torque is below N L (the normal forces move to the edge y = -L) and
  // tips about that edge above it. Started from rest the tip accelerates at
  //   alpha = (tau - N L) / (Jx + m (L^2 + h^2))
  // (the edge's moment of inertia, h = kBodyHalfHeight_m below the centre of mass), so the roll after
  // t is alpha t^2 / 2 while small; the edge neither lifts nor slides (friction holds it: the
  // horizontal load it carries is ~m alpha h, far inside mu N).
  PlantConfig config;
  const double m = config.vehicle.mass_kg, L = config.vehicle.arm_m, h = kBodyHalfHeight_m;
  const double U = 0.9 * m * config.vehicle.gravity_mps2;
  const double limit_Nm = (m * config.vehicle.gravity_mps2 - U) * L;  // 0.107 N m

  OnTheFloor held(thrust_with_roll(config, U, 0.9 * limit_Nm));
  for (int k = 0; k < 500; ++k) held.step();
  // Rates: what the sequential impulses leave of their residual (measured 2.3e-11 rad/s); the
  // attitude stays level (measured 1.1e-10).
  EXPECT_LT(held.plant.state().omega_B_radps.norm(), 1e-9);
  EXPECT_LT((held.plant.state().R_WB - Mat3::Identity()).norm(), 1e-9);

  OnTheFloor tipping(thrust_with_roll(config, U, 1.5 * limit_Nm));
  const int steps = 50;
  for (int k = 0; k < steps; ++k) tipping.step();
  const PlantState& s = tipping.plant.state();
  const double t_s = steps * config.dt_s;
  const double alpha = 0.5 * limit_Nm / (config.vehicle.inertia_kgm2.x() + m * (L * L + h * h));
  const double roll_rad = std::atan2(s.R_WB(2, 1), s.R_WB(2, 2));
  // 0.05 s: alpha = 2.0 rad/s^2, roll 2.53 mrad; the lever arms turn by the roll (relative ~h roll /
  // L = 6e-4) and the step is first order in the contact: measured 0.22 % off, tolerance 1 %.
  EXPECT_NEAR(roll_rad, 0.5 * alpha * t_s * t_s, 0.01 * 0.5 * alpha * t_s * t_s);
  // The pivot edge (y = -L, z = -h in the body) stays on the floor where it was (measured: height
  // 4e-12 m, slip 9e-9 m).
  const core::Vec3 edge_W = s.pos_W_m + s.R_WB * core::Vec3(0.0, -L, -h);
  EXPECT_NEAR(edge_W.z(), 0.0, 1e-9);
  EXPECT_NEAR(edge_W.y(), -L, 1e-7);
}

TEST(FloorContact, SlidesToAStopUnderCoulombFriction) {
  // Rotors at their minimum (thrust ~0), sliding at v0 = 0.1 m/s along X: friction mu (m g - U)
  // decelerates it at mu g' until it stops, after v0 / (mu g') = 40.8 ms and v0^2 / (2 mu g') =
  // 2.04 mm. The friction acts at the bottom face, h below the centre of mass: its pitching moment
  // mu N h is far below the restoring N L (mu h / L = 0.06), so the box slides flat. Tolerance 1 %
  // (the step is first order in the contact, h / t_stop = 2.5 %; measured 0.01 %).
  PlantConfig config;
  const core::Vec4 idle_N = core::Vec4::Constant(config.rotor.thrust_N(config.rotor.min_speed_rpm));
  const double v0_mps = 0.1;
  OnTheFloor sliding(idle_N, core::Vec3(v0_mps, 0.0, 0.0));
  const double g_net = config.vehicle.gravity_mps2 - idle_N.sum() / config.vehicle.mass_kg;
  for (int k = 0; k < 100; ++k) sliding.step();
  const PlantState& s = sliding.plant.state();
  const double distance_m = v0_mps * v0_mps / (2.0 * kFriction * g_net);
  EXPECT_NEAR(s.pos_W_m.x(), distance_m, 0.01 * distance_m);
  EXPECT_LT(s.vel_W_mps.norm(), 1e-12);  // stopped, and stays (static friction)
  EXPECT_NEAR(s.pos_W_m.z(), kBodyHalfHeight_m, 1e-9);
  EXPECT_LT(s.omega_B_radps.norm(), 1e-9);
}

TEST(FloorContact, LandsInelasticallyWithoutBouncing) {
  // Dropped from 1 cm above its resting height with the rotors cut: it touches after
  // sqrt(2 d / g) = 45.2 ms at sqrt(2 g d) = 0.443 m/s and stops (restitution 0, as Bullet's 0 x 0):
  // never higher than at the touch, which leaves it at most |u| h / 2 = 0.22 mm above the floor
  // (the impulse is held over the whole step, the touch came within it), at rest two steps later
  // (to 1e-9 m; measured 5e-14 m, at 1e-18 m/s).
  PlantConfig config;
  VehicleCondition cut;
  cut.rotor_efficiency = {0.0, 0.0, 0.0, 0.0};
  cut.drag_multiplier = 0.0;
  const double drop_m = 0.01;
  ReferencePlant plant(config, spinning_at(core::Vec4::Constant(1.0), core::Vec3(0.0, 0.0, kBodyHalfHeight_m + drop_m)));
  int touched_at = -1;
  double touch_height_m = 0.0;
  for (int k = 1; k <= 200; ++k) {
    plant.step(core::Vec4::Constant(1.0), cut);
    const double z_m = plant.state().pos_W_m.z();
    if (touched_at < 0 && plant.state().ground_contact) {
      touched_at = k;
      touch_height_m = z_m;
      EXPECT_LT(z_m - kBodyHalfHeight_m, 0.5 * std::sqrt(2.0 * 9.81 * drop_m) * config.dt_s);
      EXPECT_GE(z_m - kBodyHalfHeight_m, -1e-9);
    }
    if (touched_at > 0) {
      EXPECT_TRUE(plant.state().ground_contact) << "left the floor, step " << k;
      EXPECT_LE(z_m, touch_height_m + 1e-9) << "rose after the touch, step " << k;
      if (k >= touched_at + 2) {
        EXPECT_NEAR(z_m, kBodyHalfHeight_m, 1e-9) << "step " << k;
      }
    }
  }
  const double touch_s = std::sqrt(2.0 * drop_m / config.vehicle.gravity_mps2);
  EXPECT_NEAR(touched_at * config.dt_s, touch_s, 1.5 * config.dt_s);
  EXPECT_LT(plant.state().vel_W_mps.norm(), 1e-12);
}

}  // namespace
}  // namespace quadfault::plant
