// Cross-check: Bullet (semi-implicit Euler, exact rotor lag) against the independent RK4 reference
// (exact rotor lag, its own rotor curves, mass properties and floor), open loop, in free air and on
// the floor. The reference's own error is negligible at these steps (4th order), so in the air the
// difference is Bullet's first-order integration error: it must be small and shrink in proportion
// to dt.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "plant_test_helpers.hpp"
#include "quadfault/plant/bullet_plant.hpp"
#include "quadfault/plant/reference_plant.hpp"

namespace quadfault::plant {
namespace {

using testing::hover_rpm;
using testing::spinning_at;

struct Difference {
  double pos_W_m = 0.0, att_rad = 0.0, omega_radps = 0.0, rotor_rpm = 0.0;
  /// Raises each largest difference to that of the two plants' states after a step.
  void widen(const PlantState& sb, const PlantState& sr) {
    pos_W_m = std::max(pos_W_m, (sb.pos_W_m - sr.pos_W_m).norm());
    const Eigen::AngleAxisd rel(Mat3(sb.R_WB.transpose() * sr.R_WB));
    att_rad = std::max(att_rad, std::abs(rel.angle()));
    omega_radps = std::max(omega_radps, (sb.omega_B_radps - sr.omega_B_radps).norm());
    rotor_rpm = std::max(rotor_rpm, (sb.rotor_speed_rpm - sr.rotor_speed_rpm).cwiseAbs().maxCoeff());
  }
};

/// Flies both plants open loop for duration_s at physics_hz with a rotor command that excites every
/// axis (roll, pitch and yaw differentials and a collective offset) and returns the largest differences.
Difference fly_both(const VehicleCondition& condition, double duration_s, double physics_hz) {
  PlantConfig config;
  config.ground_enabled = false;
  config.dt_s = 1.0 / physics_hz;
  const double trim = hover_rpm(config);
  BulletPlant bullet(config, spinning_at(core::Vec4::Constant(trim)));
  ReferencePlant reference(config, spinning_at(core::Vec4::Constant(trim)));
  Difference d;
  const long n = std::lround(duration_s * physics_hz);
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * config.dt_s;
    const double a = 60.0 * std::sin(7.0 * t), b = 45.0 * std::sin(5.0 * t + 1.0), y = 80.0 * std::cos(3.0 * t);
    const core::Vec4 cmd(trim + 30.0 - b + y, trim + 30.0 - a - y, trim + 30.0 + b + y, trim + 30.0 + a - y);
    bullet.step(cmd, condition);
    reference.step(cmd, condition);
    d.widen(bullet.state(), reference.state());
  }
  std::printf("%6.0f Hz, %.2f s: max |d pos| %.3e m, |d att| %.3e rad, |d omega| %.3e rad/s, |d rotor| %.3e RPM\n",
              physics_hz, duration_s, d.pos_W_m, d.att_rad, d.omega_radps, d.rotor_rpm);
  return d;
}

/// The command drives rates of ~0.7 rad/s and tilts of ~0.1 rad. Semi-implicit Euler advances
/// the attitude with the end-of-step rate, ~omega dt / 2 = 0.35 mrad ahead per half cycle; the
/// tilt error then turns the thrust (g * 1e-3 rad * t^2 / 2 ~ 5 mm over 1 s at worst).
/// Tolerances at 1 kHz over 1 s: 5e-3 m (measured 2.2e-3), 2e-3 rad (measured 0.89e-3),
/// 1e-3 rad/s (measured 1.3e-4), rotor 1e-9 RPM (both solve eq 2 exactly: rounding, measured 4.5e-13).
TEST(PlantAgreement, NominalVehicleOpenLoopOneSecond) {
  const Difference d = fly_both(VehicleCondition{}, 1.0, 1000.0);
  EXPECT_LT(d.pos_W_m, 5e-3);
  EXPECT_LT(d.att_rad, 2e-3);
  EXPECT_LT(d.omega_radps, 1e-3);
  EXPECT_LT(d.rotor_rpm, 1e-9);
}

TEST(PlantAgreement, DifferenceShrinksLinearlyWithTheStep) {
  // First-order convergence of Bullet onto the reference: 4x smaller step, ~4x smaller difference
  // (required: at least 3x). A difference that did not shrink would be a modelling mismatch.
  const Difference coarse = fly_both(VehicleCondition{}, 1.0, 1000.0);
  const Difference fine = fly_both(VehicleCondition{}, 1.0, 4000.0);
  EXPECT_LT(fine.pos_W_m, coarse.pos_W_m / 3.0);
  EXPECT_LT(fine.att_rad, coarse.att_rad / 3.0);
}

TEST(PlantAgreement, OffAxisPayloadWindAndDamageOpenLoop) {
  // An off-axis payload (products of inertia: Bullet flies it on rotated principal axes, the
  // reference with the full tensor), wind, a weak rotor and a board. The payload's CoM offset
  // (1.2, 0.8, -0.6) cm tips the vehicle at ~17 rad/s^2, so 0.3 s (tilts of ~0.5 rad) is a short
  // horizon; rates reach ~5 rad/s, so the attitude lead is ~omega dt / 2 = 2.5 mrad and more as it
  // accumulates. Tolerances: 5e-3 m (measured 6.2e-4), 6e-3 rad (measured 3.9e-3), and first-order
  // convergence (measured 4.0x).
  VehicleCondition c;
  c.attach(AttachedMass{0.1, core::Vec3(0.08, 0.05, -0.04)});
  c.wind_W_mps = core::Vec3(-2.0, 1.0, 0.0);
  c.rotor_efficiency = {0.9, 1.0, 1.0, 1.0};
  c.drag_multiplier = 1.8;
  const Difference coarse = fly_both(c, 0.3, 1000.0);
  const Difference fine = fly_both(c, 0.3, 4000.0);
  EXPECT_LT(coarse.pos_W_m, 5e-3);
  EXPECT_LT(coarse.att_rad, 6e-3);
  EXPECT_LT(fine.att_rad, coarse.att_rad / 3.0);
}

TEST(PlantAgreement, RotorImbalanceOpenLoop) {
  // 0.5 N imbalance on rotor 1 turning at ~47 Hz: Bullet samples the turning force once per step,
  // the reference at each RK4 stage; the sampling difference averages out over each turn. Tolerances 5e-3 m
  // (measured 5.9e-4), 5e-3 rad (measured 9.2e-4).
  VehicleCondition c;
  c.rotor_imbalance_N = {0.5, 0.0, 0.0, 0.0};
  const Difference d = fly_both(c, 0.5, 1000.0);
  EXPECT_LT(d.pos_W_m, 5e-3);
  EXPECT_LT(d.att_rad, 5e-3);
}

TEST(PlantAgreement, RotorImbalanceOnEveryRotorOpenLoop) {
  // The same 0.5 N imbalance on each rotor in turn: every rotor's phase has its own slot in the
  // reference's state vector (issue 11: the last rotor's phase once lay past its end, so rotor 4
  // turned a force read from outside the state). Same tolerances as rotor 1 above.
  for (std::size_t rotor = 0; rotor < 4; ++rotor) {
    SCOPED_TRACE(rotor + 1);
    VehicleCondition c;
    c.rotor_imbalance_N[rotor] = 0.5;
    const Difference d = fly_both(c, 0.5, 1000.0);
    EXPECT_LT(d.pos_W_m, 5e-3);
    EXPECT_LT(d.att_rad, 5e-3);
  }
}

/// Both plants from rest on the floor (body origin kBodyHalfHeight_m up), rotors at speed_rpm held,
/// no drag, starting at vel_W_mps, for n steps; the largest differences.
Difference on_the_floor_both(const core::Vec4& speed_rpm, const core::Vec3& vel_W_mps, int n) {
  PlantConfig config;
  PlantInitialState start = spinning_at(speed_rpm, core::Vec3(0.0, 0.0, kBodyHalfHeight_m));
  start.vel_W_mps = vel_W_mps;
  BulletPlant bullet(config, start);
  ReferencePlant reference(config, start);
  VehicleCondition still_air;
  still_air.drag_multiplier = 0.0;
  Difference d;
  for (int k = 0; k < n; ++k) {
    bullet.step(speed_rpm, still_air);
    reference.step(speed_rpm, still_air);
    d.widen(bullet.state(), reference.state());
  }
  const PlantState& sr = reference.state();
  std::printf("on the floor, %d steps: max |d pos| %.3e m, |d att| %.3e rad, |d omega| %.3e rad/s; reference at "
              "(%.3e, %.3e, %.3e) m, |omega| %.3e rad/s\n",
              n, d.pos_W_m, d.att_rad, d.omega_radps, sr.pos_W_m.x(), sr.pos_W_m.y(), sr.pos_W_m.z(),
              sr.omega_B_radps.norm());
  return d;
}

TEST(PlantAgreement, TipsOverAnEdgeOfTheFloorOpenLoop) {
  // Thrust 99.9 % of the weight with a roll differential of +-200 RPM on rotors 2 and 4 (U2 about
  // 0.1 N m, far above the tipping moment (m g - U) L = 1.1e-3 N m): the box tips over its -Y edge,
  // which the floor holds by friction, and leaves the floor as it turns (after 0.4 s 33 mm up and
  // 20 mm along -Y). Bullet's box-box contact against the reference's corners (floor_contact.hpp):
  // tolerances 1 mm (measured 1.5e-4 m), 2e-3 rad (measured 6.0e-4).
  const PlantConfig config;
  const double trim = config.rotor.speed_for_thrust_rpm(0.999 * config.vehicle.mass_kg * config.vehicle.gravity_mps2 / 4.0);
  const Difference d = on_the_floor_both(core::Vec4(trim, trim - 200.0, trim, trim + 200.0), core::Vec3::Zero(), 400);
  EXPECT_LT(d.pos_W_m, 1e-3);
  EXPECT_LT(d.att_rad, 2e-3);
}

TEST(PlantAgreement, SlidesToAStopOnTheFloorOpenLoop) {
  // Rotors idle, sliding at 0.1 m/s along X: Coulomb friction mu = 0.25 (Bullet's 0.5 x 0.5) stops
  // it after v0^2 / (2 mu g) = 2.04 mm in both plants (Bullet: friction along each contact point's
  // slip, first-order steps): tolerances 0.1 mm (measured 5.1e-5 m), 1e-5 rad (measured 1.1e-6).
  const PlantConfig config;
  const Difference d =
      on_the_floor_both(core::Vec4::Constant(config.rotor.min_speed_rpm), core::Vec3(0.1, 0.0, 0.0), 100);
  EXPECT_LT(d.pos_W_m, 1e-4);
  EXPECT_LT(d.att_rad, 1e-5);
}

}  // namespace
}  // namespace quadfault::plant
