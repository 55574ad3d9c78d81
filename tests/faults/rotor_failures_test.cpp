// Rotor off, stuck, slow and the thrust ceiling in both plants, open loop: each fault's condition
// (made by the fault from the plant's own state, as the flight loop does) drives BulletPlant and
// the independent ReferencePlant, and the rotor speeds show the fault's physical signature.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/rotor_off.hpp"
#include "quadfault/faults/rotor_slow.hpp"
#include "quadfault/faults/rotor_stuck.hpp"
#include "quadfault/faults/thrust_ceiling.hpp"
#include "quadfault/plant/bullet_plant.hpp"
#include "quadfault/plant/reference_plant.hpp"

namespace quadfault::faults {
namespace {

constexpr double kDt_s = 1e-3;
constexpr double kTau_s = 0.017;  // eq 2's rotor time constant (PlantConfig default)

/// A plant in free space (no ground) at 10 m with the rotors at speed_rpm.
template <class Plant>
Plant plant_at(double speed_rpm) {
  plant::PlantConfig config;
  config.ground_enabled = false;
  plant::PlantInitialState initial;
  initial.pos_W_m = core::Vec3(0.0, 0.0, 10.0);
  initial.rotor_speed_rpm = core::Vec4::Constant(speed_rpm);
  return Plant(config, initial);
}

/// One physics step at t_s: the fault makes the condition from the plant's state, the plant steps.
template <class Plant>
void step(Plant& plant, plant::VehiclePerturbation& fault, double t_s, const core::Vec4& cmd_rpm) {
  std::mt19937_64 rng(1);
  plant::PerturbationContext ctx;
  ctx.t_s = t_s;
  ctx.dt_s = kDt_s;
  ctx.pos_W_m = plant.state().pos_W_m;
  ctx.vel_W_mps = plant.state().vel_W_mps;
  ctx.rotor_speed_rpm = plant.state().rotor_speed_rpm;
  plant::VehicleCondition condition;
  fault.apply(ctx, rng, condition);
  plant.step(cmd_rpm, condition);
}

template <class Plant>
class RotorFailures : public ::testing::Test {};
using Plants = ::testing::Types<plant::BulletPlant, plant::ReferencePlant>;
TYPED_TEST_SUITE(RotorFailures, Plants);

TYPED_TEST(RotorFailures, StuckRotorHoldsItsOnsetSpeedWhileItsCommandChanges) {
  // Rotor 0 sticks at t = 0.1 s. Its command then sweeps 2000 -> 7000 RPM while the others follow
  // theirs: rotor 0 stays at the speed it had at onset (its command replaced by that speed, so the
  // lag of eq 2 has no gap: exact), rotor 1 reaches its command within the lag.
  auto plant = plant_at<TypeParam>(3000.0);
  RotorStuck stuck({Schedule{0.1, std::nullopt}, 0, 0.0});
  for (int k = 0; k < 100; ++k) step(plant, stuck, k * kDt_s, core::Vec4::Constant(4000.0));
  const double at_onset_rpm = plant.state().rotor_speed_rpm[0];
  EXPECT_GT(at_onset_rpm, 3990.0);  // 4000 - 1000 e^(-0.1/0.017) = 3997.2
  for (int k = 100; k < 400; ++k) {
    const double cmd_rpm = 2000.0 + 5000.0 * (k - 100) / 300.0;
    step(plant, stuck, k * kDt_s, core::Vec4::Constant(cmd_rpm));
    EXPECT_EQ(plant.state().rotor_speed_rpm[0], at_onset_rpm) << k;
  }
  // Rotor 1 follows eq 2's lag, exact over each step with its command held: Omega_{k+1} = c_k +
  // (Omega_k - c_k) a, a = e^(-dt / tau). On the ramp c_k = 2000 + d (k - 100), d = 5000 / 300 RPM
  // per step, the solution is Omega_{k+1} = c_k - E + D a^(k - 99): the lag E = d a / (1 - a) =
  // 275.08 RPM (the continuous rate x tau = 283.33 RPM less rate x dt / 2, to O(dt^2)), D from the
  // speed at the ramp's start Omega_100 = 4000 - 1000 a^100 = c_99 - E + D. After the last
  // command c_399 = 6983.33 RPM: Omega_400 = c_399 - E + D a^300 = 6708.25 RPM.
  const double a = std::exp(-kDt_s / kTau_s), d_rpm = 5000.0 / 300.0;
  const double lag_rpm = d_rpm * a / (1.0 - a);
  const double start_rpm = 4000.0 - 1000.0 * std::pow(a, 100);
  const double transient_rpm = start_rpm - (2000.0 - d_rpm - lag_rpm);
  const double expected_rpm = 2000.0 + d_rpm * 299 - lag_rpm + transient_rpm * std::pow(a, 300);
  // Measured 6708.251688 RPM in both plants, equal to the closed form to the last bit; tolerance
  // 1e-6 RPM for rounding in another order. The continuous ramp error 7000 - rate x tau = 6716.67 RPM
  // is 8.4 RPM off.
  EXPECT_NEAR(plant.state().rotor_speed_rpm[1], expected_rpm, 1e-6);
}

TYPED_TEST(RotorFailures, StuckAtAGivenSpeedGoesThereThroughTheLag) {
  auto plant = plant_at<TypeParam>(3000.0);
  RotorStuck stuck({Schedule{0.0, std::nullopt}, 2, 5000.0});
  for (int k = 0; k < 17; ++k) step(plant, stuck, k * kDt_s, core::Vec4::Constant(1000.0));
  // After one tau: 5000 - 2000 e^-1 = 4264.2 RPM for rotor 2; rotor 0 falls towards 1000: 1735.8.
  EXPECT_NEAR(plant.state().rotor_speed_rpm[2], 5000.0 - 2000.0 * std::exp(-1.0), 1e-6);
  EXPECT_NEAR(plant.state().rotor_speed_rpm[0], 1000.0 + 2000.0 * std::exp(-1.0), 1e-6);
}

TYPED_TEST(RotorFailures, SlowRotorTakesFactorTimesTauToRise63Percent) {
  // A step of the command from 2000 to 6000 RPM: Omega(t) = 6000 - 4000 e^(-t / (f tau)) (eq 2),
  // so Omega reaches 2000 + (1 - e^-1) 4000 = 4528.5 RPM at t = f tau = 3 x 17 = 51 ms for the slow
  // rotor 1, and at 17 ms for the healthy rotor 0. Found to the physics step (1 ms).
  auto plant = plant_at<TypeParam>(2000.0);
  RotorSlow slow({Schedule{0.0, std::nullopt}, 1, 3.0});
  const double level_rpm = 2000.0 + (1.0 - std::exp(-1.0)) * 4000.0;
  double rise_s[2] = {-1.0, -1.0};
  for (int k = 0; k < 200; ++k) {
    step(plant, slow, k * kDt_s, core::Vec4::Constant(6000.0));
    for (int r = 0; r < 2; ++r)
      if (rise_s[r] < 0.0 && plant.state().rotor_speed_rpm[r] >= level_rpm) rise_s[r] = (k + 1) * kDt_s;
  }
  EXPECT_NEAR(rise_s[1], 3.0 * kTau_s, 1e-3 + 1e-9);
  EXPECT_NEAR(rise_s[0], kTau_s, 1e-3 + 1e-9);
}

TYPED_TEST(RotorFailures, ThrustCeilingCapsTheSpeedAndDeclinesLinearly) {
  // Full command (8000 RPM) under a 5000 RPM ceiling: the speed settles at 5000 and never exceeds
  // it; with a decline of 1000 RPM/s the speed follows the ceiling from above, the first-order
  // lag's ramp error being rate x tau = 1000 x 0.017 = 17 RPM.
  auto plant = plant_at<TypeParam>(3000.0);
  ThrustCeiling ceiling({Schedule{0.0, std::nullopt}, std::nullopt, 5000.0, 0.0});
  double peak_rpm = 0.0;
  for (int k = 0; k < 300; ++k) {
    step(plant, ceiling, k * kDt_s, core::Vec4::Constant(8000.0));
    peak_rpm = std::max(peak_rpm, plant.state().rotor_speed_rpm.maxCoeff());
  }
  EXPECT_LE(peak_rpm, 5000.0);
  EXPECT_NEAR(plant.state().rotor_speed_rpm[3], 5000.0, 1e-3);  // 2000 e^(-300/17) = 4e-5 RPM left

  auto sagging = plant_at<TypeParam>(5000.0);
  ThrustCeiling sag({Schedule{0.0, std::nullopt}, std::nullopt, 5000.0, 1000.0});
  for (int k = 0; k < 1000; ++k) step(sagging, sag, k * kDt_s, core::Vec4::Constant(8000.0));
  // At t = 1 s the ceiling was 5000 - 1000 x 0.999 = 4001 RPM during the last step.
  EXPECT_NEAR(sagging.state().rotor_speed_rpm[0] - 4001.0, 1000.0 * kTau_s, 1.0);
}

TYPED_TEST(RotorFailures, RotorOffSpinsDownThroughTheLagOrStopsAtOnce) {
  // Through the lag: Omega(t) = 4000 e^(-t/tau), 4000 e^-1 = 1471.5 RPM after 17 ms (no 1 RPM
  // floor for a stopped rotor). At once: 0 after the first step, and no thrust.
  auto plant = plant_at<TypeParam>(4000.0);
  RotorOff off({Schedule{0.0, std::nullopt}, 0, false});
  for (int k = 0; k < 17; ++k) step(plant, off, k * kDt_s, core::Vec4::Constant(4000.0));
  EXPECT_NEAR(plant.state().rotor_speed_rpm[0], 4000.0 * std::exp(-1.0), 1e-6);
  EXPECT_EQ(plant.state().rotor_speed_rpm[1], 4000.0);

  auto blade_lost = plant_at<TypeParam>(4000.0);
  RotorOff all({Schedule{0.0, std::nullopt}, std::nullopt, true});
  const core::Vec3 v0 = blade_lost.state().vel_W_mps;
  for (int k = 0; k < 100; ++k) step(blade_lost, all, k * kDt_s, core::Vec4::Constant(4000.0));
  EXPECT_EQ(blade_lost.state().rotor_speed_rpm, core::Vec4::Zero());
  // Nothing but gravity and drag: after 0.1 s, v_z = -g t (drag at 1 m/s: 0.03 m/s^2, 0.1 % of g).
  EXPECT_NEAR(blade_lost.state().vel_W_mps.z() - v0.z(), -9.81 * 0.1, 9.81 * 0.1 * 2e-3);
}

TEST(RotorFailureParams, RejectOutOfRangeValues) {
  EXPECT_THROW(RotorOff({Schedule{0.0, std::nullopt}, 4, false}), InvalidParameter);
  EXPECT_THROW(RotorStuck({Schedule{0.0, std::nullopt}, 0, 9000.0}), InvalidParameter);
  EXPECT_THROW(RotorSlow({Schedule{0.0, std::nullopt}, 0, 0.5}), InvalidParameter);
  EXPECT_THROW(ThrustCeiling({Schedule{0.0, std::nullopt}, std::nullopt, 0.0, 0.0}), InvalidParameter);
  EXPECT_THROW(ThrustCeiling({Schedule{0.0, std::nullopt}, std::nullopt, 5000.0, -1.0}), InvalidParameter);
}

}  // namespace
}  // namespace quadfault::faults
