// Issue 3's done criterion: the paper's controllers fly a 1 m step in the Bullet plant.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "flight_helpers.hpp"

namespace quadfault::plant {
namespace {

using testing::fly_with;
using testing::settling_time_s;
using testing::step_flight;

struct StepStats {
  double settle_s;       ///< time the step stays inside the 2 % band from
  double overshoot_m;
  double max_tilt_rad;
  double final_error_m;
};

StepStats stats(const FlightResult& r, int axis, double target) {
  StepStats s{settling_time_s(r, axis, target, 0.02), 0.0, 0.0, 0.0};
  for (const TraceSample& t : r.trace) {
    s.overshoot_m = std::max(s.overshoot_m, t.pos_W_m[axis] - target);
    s.max_tilt_rad = std::max({s.max_tilt_rad, std::abs(t.euler_rad.x()), std::abs(t.euler_rad.y())});
  }
  s.final_error_m = std::abs(r.trace.back().pos_W_m[axis] - target);
  return s;
}

void print(const StepStats& s) {
  std::printf("settles in 2%% band at t = %.3f s, overshoot %.4f m, max tilt %.4f rad, final error %.5f m\n",
              s.settle_s, s.overshoot_m, s.max_tilt_rad, s.final_error_m);
}

/// z1 = z - z_r, t_s after a 1 m altitude step, in the linear error dynamics of eq 13-21 on an
/// exact plant with the paper's c1p = 2/s, c2 = 5/s: z2' = -c2 z2 and z1' = z2 - c1p z1 - c1i int z1,
/// from rest when the reference jumps (z1 = -1 m, z2 = -c1p m/s). So z1'' + c1p z1' + c1i z1 = z2'
/// = c1p c2 e^(-c2 t) with z1(0) = -1, z1'(0) = 0: z1 = A e^(r1 t) + B e^(r2 t) + C e^(-c2 t),
/// r1,2 = -c1p / 2 +- sqrt(c1p^2 / 4 - c1i), C = c1p c2 / (c2^2 - c1p c2 + c1i).
double linear_step_error_m(double c1i_per_s2, double t_s) {
  const double c1p = 2.0, c2 = 5.0;
  const double root = std::sqrt(c1p * c1p / 4.0 - c1i_per_s2);
  const double r1 = -c1p / 2.0 + root, r2 = -c1p / 2.0 - root;
  const double c = c1p * c2 / (c2 * c2 - c1p * c2 + c1i_per_s2);
  // A + B = -1 - C and r1 A + r2 B = c2 C.
  const double a = (c2 * c - r2 * (-1.0 - c)) / (r1 - r2), b = -1.0 - c - a;
  return a * std::exp(r1 * t_s) + b * std::exp(r2 * t_s) + c * std::exp(-c2 * t_s);
}

/// The stats of the linear model's altitude step on the trace's own sample times (step at 1 s).
StepStats linear_model_stats(const FlightResult& r, double c1i_per_s2) {
  FlightResult model = r;
  for (TraceSample& t : model.trace) t.pos_W_m.z() = 2.0 + (t.t_s < 1.0 ? -1.0 : linear_step_error_m(c1i_per_s2, t.t_s - 1.0));
  return stats(model, 2, 2.0);
}

/// Flies a 1 m step along `axis` (step at 1 s) with a registered controller and prints its stats.
StepStats fly_step(const char* name, int axis, double duration_s, FlightResult* flown = nullptr) {
  core::Vec3 step = core::Vec3::Zero();
  step[axis] = 1.0;
  const FlightModel config = step_flight(step, duration_s);
  FlightResult r = fly_with(config, name);
  EXPECT_EQ(r.outcome, FlightOutcome::completed) << name << ": " << r.message;
  const StepStats s = stats(r, axis, config.initial.pos_W_m[axis] + 1.0);
  std::printf("%s, axis %d: ", name, axis);
  print(s);
  if (flown) *flown = std::move(r);
  return s;
}

/// The altitude step against linear_step_error_m with the controller's c1i. The model leaves out the
/// 40 ms command link, the 50 Hz hold, the attitude loop and the 17 ms rotor lag: measured (bs, dob)
/// in the 2 % band from 2.97 s and 2.99 s against the model's 2.93 s, overshoot 0.0159 m and 0.0162 m
/// against 0.0160 m. Tolerances 0.1 s (measured 0.06 s at most) and 1 mm (measured 0.2 mm).
void expect_altitude_step_like_the_linear_model(const char* name, double c1i_per_s2) {
  FlightResult r;
  const StepStats s = fly_step(name, 2, 10.0, &r);
  const StepStats model = linear_model_stats(r, c1i_per_s2);
  EXPECT_NEAR(s.settle_s, model.settle_s, 0.1) << name;
  EXPECT_NEAR(s.overshoot_m, model.overshoot_m, 1e-3) << name;
}

// The lateral step saturates the 0.5 rad tilt limit at first: no closed form. At constant altitude
// the limit caps the acceleration at g tan 0.5 = 5.36 m/s^2, so from rest the vehicle cannot reach the
// band (0.98 m) sooner than sqrt(2 x 0.98 / 5.36) = 0.605 s after the step; above, the bound is the
// measured time plus about 0.3 s.
constexpr double kTiltLimitedSettle_s = 1.0 + 0.605;

TEST(StepFlight, DobFliesOneMetreStepsIntoTwoPercentBand) {
  expect_altitude_step_like_the_linear_model("dob", 0.05);  // the paper's Fig 7, 10; w~ = 0 without a fault
  const StepStats lateral = fly_step("dob", 0, 10.0);
  EXPECT_GT(lateral.settle_s, kTiltLimitedSettle_s);
  EXPECT_LT(lateral.settle_s, 5.5);  // measured 5.18 s
}

TEST(StepFlight, PlainBacksteppingFliesOneMetreSteps) {
  expect_altitude_step_like_the_linear_model("bs", 0.05);
  const StepStats lateral = fly_step("bs", 0, 10.0);
  EXPECT_GT(lateral.settle_s, kTiltLimitedSettle_s);
  EXPECT_LT(lateral.settle_s, 3.5);  // measured 3.15 s
}

// The paper's fast-integral baseline (c1i = 0.5): PI poles s^2 + c1p s + c1i = 0 at -0.29 and -1.71
// 1/s, so the integral wound up during the step overshoots (the paper reports 15 % when a payload is
// removed) and decays with a 3.4 s time constant: it needs longer than 9 s to enter the 2 % band.
// linear_step_error_m gives an overshoot of 0.1149 m and the band from 9.19 s after the step (10.19 s
// on the 10 ms trace); measured 0.1124 m and 10.20 s. Tolerances 5 mm (measured 2.5 mm) and 0.05 s
// (measured one 10 ms sample).
TEST(StepFlight, FastIntegralBacksteppingOvershootsThenSettles) {
  FlightResult r;
  const StepStats s = fly_step("bs-hi", 2, 20.0, &r);
  const StepStats model = linear_model_stats(r, 0.5);
  EXPECT_GT(s.settle_s - 1.0, 9.0);
  EXPECT_NEAR(s.settle_s, model.settle_s, 0.05);
  EXPECT_NEAR(s.overshoot_m, model.overshoot_m, 0.005);
}

}  // namespace
}  // namespace quadfault::plant
