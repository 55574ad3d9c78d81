// Issue 3's done criterion: the paper's controllers fly a 1 m step in the Bullet plant.
#include <gtest/gtest.h>

#include <cmath>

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

/// Flies a 1 m step along `axis` (10 s, step at 1 s) with a registered controller and requires it to
/// settle inside the 2 % band (|error| <= 2 cm) before the end.
void expect_step_settles(const char* name, int axis) {
  core::Vec3 step = core::Vec3::Zero();
  step[axis] = 1.0;
  const FlightModel config = step_flight(step, 10.0);
  const FlightResult r = fly_with(config, name);
  ASSERT_EQ(r.outcome, FlightOutcome::completed) << name << ": " << r.message;
  const StepStats s = stats(r, axis, config.initial.pos_W_m[axis] + 1.0);
  std::printf("%s, axis %d: ", name, axis);
  print(s);
  EXPECT_GE(s.settle_s, 1.0) << name << " axis " << axis;
  EXPECT_LT(s.settle_s, 8.0) << name << " axis " << axis;
}

TEST(StepFlight, DobFliesOneMetreStepsIntoTwoPercentBand) {
  expect_step_settles("dob", 2);  // altitude (the paper's Fig 7, 10)
  expect_step_settles("dob", 0);  // lateral: saturates the 0.5 rad tilt limit at first
}

TEST(StepFlight, PlainBacksteppingFliesOneMetreSteps) {
  expect_step_settles("bs", 2);
  expect_step_settles("bs", 0);
}

// The paper's fast-integral baseline (c1i = 0.5): PI poles s^2 + c1p s + c1i = 0 at -0.29 and -1.71
// 1/s, so the integral wound up during the step overshoots (the paper reports 15 % when a payload is
// removed) and decays with a 3.4 s time constant: it needs longer than 9 s to enter the 2 % band.
TEST(StepFlight, FastIntegralBacksteppingOvershootsThenSettles) {
  const FlightModel config = step_flight(core::Vec3(0.0, 0.0, 1.0), 20.0);
  const FlightResult r = fly_with(config, "bs-hi");
  ASSERT_EQ(r.outcome, FlightOutcome::completed) << r.message;
  const StepStats s = stats(r, 2, 2.0);
  std::printf("bs-hi, axis 2: ");
  print(s);
  EXPECT_GT(s.overshoot_m, 0.05);
  EXPECT_LT(s.overshoot_m, 0.25);
  EXPECT_GE(s.settle_s, 1.0);
  EXPECT_LT(s.settle_s, 19.0);
}

}  // namespace
}  // namespace quadfault::plant
