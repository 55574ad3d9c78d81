// Fan field (eq 40 on its axis, Gaussian decay off it, ramp-up), uniform wind ramp and turbulence.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fault_probe.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/fan_wind.hpp"
#include "quadfault/faults/uniform_wind.hpp"

namespace quadfault::faults {
namespace {

using testing::condition_at;

/// Eq 40 as printed, independent of FanWind's coefficients: V_w = 1.4 x^2 - 2.0 x + 2.4 (m/s).
double eq40(double x_m) { return 1.4 * x_m * x_m - 2.0 * x_m + 2.4; }

FanWindParams paper_fan(double onset_s = 0.0, double ramp_up_s = 0.0) {
  FanWindParams p;  // defaults: fan at (-0.6, 0, 0.85) blowing along +X, eq 40
  p.schedule.onset_s = onset_s;
  p.ramp_up_s = ramp_up_s;
  return p;
}

TEST(FanWind, OnItsAxisTheFieldIsEq40) {
  FanWind fan(paper_fan());
  for (double x_m = -0.55; x_m <= 0.70; x_m += 0.05) {
    const core::Vec3 w = fan.wind_at(1.0, core::Vec3(x_m, 0.0, 0.85));
    EXPECT_NEAR(w.x(), eq40(x_m), 1e-12) << "x = " << x_m;  // rounding only
    EXPECT_EQ(w.y(), 0.0);
    EXPECT_EQ(w.z(), 0.0);
  }
  // The paper quotes V_w(-0.25) ~ 2.8 m/s; eq 40 as printed gives 1.4 * 0.0625 + 0.5 + 2.4 = 2.9875.
  EXPECT_NEAR(fan.wind_at(1.0, core::Vec3(-0.25, 0.0, 0.85)).x(), 2.9875, 1e-12);
  // Through the apply() the plant calls, at the vehicle's position:
  EXPECT_NEAR(condition_at(fan, 1.0, core::Vec3(-0.25, 0.0, 0.85)).wind_W_mps.x(), 2.9875, 1e-12);
}

TEST(FanWind, ZeroBehindTheFanAndHeldPastTheFit) {
  FanWind fan(paper_fan());
  EXPECT_EQ(fan.wind_at(1.0, core::Vec3(-0.61, 0.0, 0.85)).norm(), 0.0);
  // Past the vertex x = 2.0 / 2.8 = 0.7143 the quadratic would rise again; the field holds its value
  // at fit_end_m = 0.714: eq40(0.714) = 1.685714 m/s.
  EXPECT_NEAR(fan.wind_at(1.0, core::Vec3(1.5, 0.0, 0.85)).x(), eq40(0.714), 1e-12);
}

TEST(FanWind, DecaysOffTheAxisAsAGaussianJet) {
  // At x = -0.25 the jet has run s = 0.35 m: half-velocity radius b = 0.15 + 0.094 * 0.35 = 0.1829 m.
  // At r = b the speed is half the axis value, at r = 2 b one sixteenth (exp(-4 ln 2)).
  FanWind fan(paper_fan());
  const double b_m = 0.15 + 0.094 * 0.35;
  const double axis_mps = eq40(-0.25);
  EXPECT_NEAR(fan.wind_at(1.0, core::Vec3(-0.25, b_m, 0.85)).x(), axis_mps / 2.0, 1e-12);
  EXPECT_NEAR(fan.wind_at(1.0, core::Vec3(-0.25, 0.0, 0.85 - 2.0 * b_m)).x(), axis_mps / 16.0, 1e-12);
  double previous = axis_mps;
  for (double r_m = 0.05; r_m < 1.0; r_m += 0.05) {
    const double v = fan.wind_at(1.0, core::Vec3(-0.25, r_m * std::sqrt(0.5), 0.85 + r_m * std::sqrt(0.5))).x();
    EXPECT_LT(v, previous) << "r = " << r_m;
    previous = v;
  }
  EXPECT_LT(previous, 1e-6 * axis_mps);
}

TEST(FanWind, RampReachesFullSpeedAtItsEnd) {
  // Onset 1 s, ramp-up 2 s: zero before 1 s, half at 2 s, full from 3 s.
  FanWind fan(paper_fan(1.0, 2.0));
  const core::Vec3 p(-0.25, 0.0, 0.85);
  EXPECT_EQ(fan.wind_at(0.999, p).x(), 0.0);
  EXPECT_NEAR(fan.wind_at(2.0, p).x(), eq40(-0.25) / 2.0, 1e-12);
  EXPECT_LT(fan.wind_at(2.999, p).x(), eq40(-0.25));
  EXPECT_NEAR(fan.wind_at(3.0, p).x(), eq40(-0.25), 1e-12);
  EXPECT_NEAR(fan.wind_at(9.0, p).x(), eq40(-0.25), 1e-12);
}

TEST(FanWind, RejectsANegativeProfileAndAZeroDirection) {
  FanWindParams negative = paper_fan();
  negative.c0_mps = 0.5;  // minimum at the vertex: 0.5 - 2.0^2 / (4 * 1.4) = -0.214 m/s
  EXPECT_THROW(FanWind{negative}, InvalidParameter);
  FanWindParams still = paper_fan();
  still.direction_W = core::Vec3::Zero();
  EXPECT_THROW(FanWind{still}, InvalidParameter);
}

TEST(UniformWind, StepAndRampReachFullStrengthOnTime) {
  // The paper's Fig 7c: 4 m/s along -X at t = 3 s, as a step; and as a 2 s ramp (half at 4 s).
  UniformWind step({Schedule{3.0, std::nullopt}, core::Vec3(-4.0, 0.0, 0.0), 0.0, std::nullopt});
  EXPECT_EQ(condition_at(step, 2.999).wind_W_mps, core::Vec3::Zero());
  EXPECT_EQ(condition_at(step, 3.0).wind_W_mps, core::Vec3(-4.0, 0.0, 0.0));
  UniformWind ramp({Schedule{3.0, std::nullopt}, core::Vec3(-4.0, 0.0, 0.0), 2.0, std::nullopt});
  EXPECT_NEAR(condition_at(ramp, 4.0).wind_W_mps.x(), -2.0, 1e-12);
  EXPECT_GT(condition_at(ramp, 4.999).wind_W_mps.x(), -4.0);
  EXPECT_EQ(condition_at(ramp, 5.0).wind_W_mps.x(), -4.0);
}

/// The gust sequence (wind minus its mean) of a 4 m/s wind with turbulence, n steps of dt_s.
std::vector<core::Vec3> gusts(const TurbulenceParams& turbulence, std::uint64_t seed, int n, double dt_s) {
  UniformWind wind({Schedule{0.0, std::nullopt}, core::Vec3(-4.0, 0.0, 0.0), 0.0, turbulence});
  std::mt19937_64 rng(seed);
  std::vector<core::Vec3> out;
  out.reserve(static_cast<std::size_t>(n));
  plant::PerturbationContext ctx;
  ctx.dt_s = dt_s;
  for (int k = 0; k < n; ++k) {
    ctx.t_s = k * dt_s;
    plant::VehicleCondition c;
    wind.apply(ctx, rng, c);
    out.push_back(c.wind_W_mps - core::Vec3(-4.0, 0.0, 0.0));
  }
  return out;
}

TEST(Turbulence, HasTheConfiguredIntensityAndCorrelationTime) {
  // sigma = 0.5 m/s, L = 2 m carried at V = 4 m/s: correlation time L / V = 0.5 s. 2000 s at
  // dt = 0.01 s is 2000 independent stretches of 2 tau, so the sample sigma has a relative spread of
  // about sqrt(1 / 2000) = 2.2 %: tolerance 6 % (measured 0.503, 0.512, 0.507 m/s). The
  // autocorrelation at lag tau of a Gauss-Markov process is exp(-1) = 0.368; its estimate's spread is
  // about 0.02: tolerance 0.07 (measured 0.370, 0.403, 0.368).
  const TurbulenceParams params{0.5, 2.0, 1.0};
  constexpr double kDt_s = 0.01;
  constexpr int kLag = 50;  // 0.5 s
  const std::vector<core::Vec3> g = gusts(params, 11, 200000, kDt_s);
  for (int axis = 0; axis < 3; ++axis) {
    double sum = 0.0, sum2 = 0.0, lagged = 0.0;
    for (std::size_t k = 0; k < g.size(); ++k) {
      sum += g[k][axis];
      sum2 += g[k][axis] * g[k][axis];
      if (k >= kLag) lagged += g[k][axis] * g[k - kLag][axis];
    }
    const double n = static_cast<double>(g.size());
    const double mean = sum / n;
    const double var = sum2 / n - mean * mean;
    EXPECT_NEAR(std::sqrt(var), 0.5, 0.03) << "axis " << axis;
    EXPECT_NEAR(mean, 0.0, 0.05) << "axis " << axis;
    EXPECT_NEAR(lagged / (n - kLag) / var, std::exp(-1.0), 0.07) << "axis " << axis;
  }
}

TEST(Turbulence, SameSeedSameSequenceDifferentSeedDifferent) {
  const TurbulenceParams params{0.5, 2.0, 1.0};
  EXPECT_EQ(gusts(params, 5, 500, 1e-3), gusts(params, 5, 500, 1e-3));
  EXPECT_NE(gusts(params, 5, 500, 1e-3), gusts(params, 6, 500, 1e-3));
}

TEST(Turbulence, AFreshInstanceRestartsTheSequence) {
  // Each flight makes its own UniformWind (no reset): after one instance has drawn gusts, a new one
  // from the same parameters and seed starts with the same first gust.
  const UniformWindParams params{Schedule{0.0, std::nullopt}, core::Vec3(-4.0, 0.0, 0.0), 0.0,
                                 TurbulenceParams{0.5, 2.0, 1.0}};
  auto first_gust = [](UniformWind& wind) {
    std::mt19937_64 rng(3);
    plant::VehicleCondition c;
    wind.apply({0.0, 1e-3, core::Vec3::Zero(), core::Vec3::Zero()}, rng, c);
    return c.wind_W_mps;
  };
  UniformWind used(params);
  const core::Vec3 a = first_gust(used);
  const core::Vec3 second = first_gust(used);
  UniformWind fresh(params);
  EXPECT_NE(second, a);  // the used one continues its filter state
  EXPECT_EQ(first_gust(fresh), a);
}

}  // namespace
}  // namespace quadfault::faults
