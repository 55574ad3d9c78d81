// Metrics of the velocity quantity (the speed-control study, Fig 8) on synthetic velocity traces
// with hand-derived answers: a first-order approach of v to the target speed, a wind gust that
// knocks it back, and a controller that keeps an 8 % steady-state error.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <limits>

#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/metrics.hpp"
#include "metric_value.hpp"
#include "velocity_traces.hpp"

namespace quadfault::reports {
namespace {

using namespace testing::fig8;
using faults::MeasuredQuantity;
using faults::MetricSpec;

using testing::value;

TEST(VelocityMetrics, ExponentialApproachAndGustRecovery) {
  // v = S (1 - exp(-x / tau)), x = t - t0, S = 1 m/s, tau = 0.2 s, t0 = 1 s; from tf = 4 s the gust
  // subtracts D exp(-y / tau_g), y = t - tf, D = 0.5 m/s, tau_g = 0.25 s. dt = 0.01 s, 8 s, x axis;
  // band B = 0.02 m/s. The position decoy (pos = t, ref_pos = 0) must not matter.
  const FlightMetrics m = compute_metrics(dob_flight(), velocity_spec());

  // Settling: S exp(-x / tau) = B at x = tau ln 50 = 0.7824046 s (the approach is inside the band
  // before tf). Linear interpolation of the convex error: error <= dt^2 / (8 tau) = 6.3e-5 s;
  // tolerance 1e-4 s (measured 4.6e-5).
  EXPECT_NEAR(value(m.settling_time_s), kTau_s * std::log(50.0), 1e-4);
  // Rise 10-90 %: tau ln 9 = 0.4394449 s; tolerance 1e-4 s (measured 1.2e-5).
  EXPECT_NEAR(value(m.rise_time_s), kTau_s * std::log(9.0), 1e-4);
  // A first-order approach never passes the target speed.
  EXPECT_EQ(value(m.overshoot_pct), 0.0);
  // Recovery: D exp(-y / tau_g) = B at y = tau_g ln(D / B) = 0.25 ln 25 = 0.8047190 s (the approach's
  // remainder e^-15 = 3e-7 m/s moves it by 4e-6 s). Interpolation error <= dt^2 / (8 tau_g) = 5e-5 s;
  // tolerance 1e-4 s (measured 5.0e-5).
  EXPECT_NEAR(value(m.recovery_time_s), kGustTau_s * std::log(kGustDrop_mps / 0.02), 1e-4);
  // Peak |v - target| after tf: at the sample t = tf, D + e^-15 = 0.5000003 m/s = 50.00003 % of S;
  // tolerance 1e-6 m/s, 1e-4 % (measured 0).
  EXPECT_NEAR(value(m.peak_deviation_after_fault_mps), kGustDrop_mps + std::exp(-15.0), 1e-6);
  EXPECT_NEAR(value(m.peak_deviation_after_fault_pct), 100.0 * (kGustDrop_mps + std::exp(-15.0)), 1e-4);
  // RMSE after tf over [4, 8] s: integral of d^2 = D^2 tau_g / 2 (1 - e^-32) = 0.03125, mean over
  // 4 s 0.0078125 -> 0.0883883 m/s. The trapezoid rule overestimates exp(-2y / tau_g) by
  // (dt^2 / 12)(2 / tau_g)^2 = 5.3e-4 relative, +2.4e-5 m/s; tolerance 5e-5 m/s (measured 2.4e-5).
  const double gust_integral = kGustDrop_mps * kGustDrop_mps * kGustTau_s / 2.0;
  EXPECT_NEAR(value(m.rmse_after_fault_mps), std::sqrt(gust_integral / 4.0), 5e-5);
  // RMSE over the whole flight: d = v - initial = 0 before t0 (the reference is the step, so the
  // hover part adds nothing; against the target it would add 1 (m/s)^2 s). The step sample t0 has
  // d = -S, so the trapezoid over [0.99, 1] adds 0.5 dt S^2 = 0.005; likewise the gust sample tf
  // (d = -D after d = -3e-7) adds 0.5 dt D^2 = 0.00125 over [3.99, 4]. The approach adds
  // S^2 tau / 2 = 0.1, the gust 0.03125 (cross term 2 D e^-15 / (1/tau + 1/tau_g) = 3.4e-8): total
  // 0.1375 over 8 s -> sqrt(0.0171875) = 0.1311011 m/s. Trapezoid: +8.3e-5 on the approach,
  // +1.7e-5 on the gust -> +4.8e-5 m/s; tolerance 1e-4 m/s (measured 4.8e-5).
  const double jumps = 0.5 * kDt_s * (1.0 + kGustDrop_mps * kGustDrop_mps);
  EXPECT_NEAR(value(m.rmse_mps), std::sqrt((jumps + kTau_s / 2.0 + gust_integral) / 8.0), 1e-4);
  // SSE over the final window [6, 8] s (x in [5, 7], y in [2, 4]): mean |e| =
  // [tau (e^-25 - e^-35) + D tau_g (e^-8 - e^-16)] / 2 = 2.09594e-5 m/s -> 2.09594e-3 % of S;
  // the trapezoid adds at most 5.3e-4 relative (1.1e-6 %); tolerance 1e-5 % (measured 2.8e-7).
  const double sse_pct = 100.0 *
                         (kTau_s * (std::exp(-25.0) - std::exp(-35.0)) +
                          kGustDrop_mps * kGustTau_s * (std::exp(-8.0) - std::exp(-16.0))) /
                         2.0;
  EXPECT_NEAR(value(m.sse_abs_pct), sse_pct, 1e-5);
  EXPECT_NEAR(value(m.sse_signed_pct), -sse_pct, 1e-5);  // below the target speed: negative
}

TEST(VelocityMetrics, EightPercentShortfallNeverSettles) {
  // v = 0.92 S (1 - exp(-x / tau_b)), tau_b = 0.3 s, plus the same gust: the speed ends 0.08 m/s
  // short, outside the 0.02 m/s band, so neither settling nor recovery exists. SSE over [6, 8] s,
  // every term of e negative: mean |e| = 0.08 + 0.92 tau_b (e^(-5/0.3) - e^(-7/0.3)) / 2
  // + D tau_g (e^-8 - e^-16) / 2 = 0.0800210 m/s -> 8.00210 %, signed -8.00210 %; tolerance 1e-4 %
  // (trapezoid error <= 1e-6 %; measured 2.8e-7).
  const FlightMetrics m = compute_metrics(bs_flight(), velocity_spec());
  EXPECT_EQ(m.settling_time_s.status(), MetricStatus::never_settled);
  EXPECT_EQ(m.recovery_time_s.status(), MetricStatus::never_settled);
  const double sse_pct = 100.0 * (1.0 - kBsFraction +
                                  kBsFraction * kBsTau_s * (std::exp(-5.0 / kBsTau_s) - std::exp(-7.0 / kBsTau_s)) / 2.0 +
                                  kGustDrop_mps * kGustTau_s * (std::exp(-8.0) - std::exp(-16.0)) / 2.0);
  EXPECT_NEAR(value(m.sse_abs_pct), sse_pct, 1e-4);
  EXPECT_NEAR(value(m.sse_signed_pct), -sse_pct, 1e-4);
  // Peak |d| after tf at the sample tf: 0.08 + 0.92 e^(-3/0.3) + D = 0.5800418 m/s; tolerance 1e-6
  // (measured 1e-16).
  EXPECT_NEAR(value(m.peak_deviation_after_fault_mps), 1.0 - kBsFraction + kBsFraction * std::exp(-3.0 / kBsTau_s) + kGustDrop_mps,
              1e-6);
}

TEST(VelocityMetrics, TheSameTraceJudgedOnPositionUsesTheDecoy) {
  // pos = t, ref_pos = 0 and the spec's step 0 -> 1 m: d = t, so the RMSE over [0, 8] s is
  // sqrt(mean t^2) = sqrt(64 / 3) = 4.618802 m (the trapezoid adds 8 dt^2 / 6 = 1.3e-4 to the
  // integral 170.7, +1.8e-6 m; tolerance 1e-4 m, measured 1.8e-6): far from the velocity RMSE of 0.13 m/s, so the
  // quantity really selects the signal.
  MetricSpec spec = velocity_spec();
  spec.step_mps.reset();
  spec.step_m = 1.0;
  EXPECT_NEAR(value(compute_metrics(dob_flight(), spec).rmse_m), std::sqrt(64.0 / 3.0), 1e-4);
}

TEST(VelocityMetrics, NonFiniteVelocityCountsAsAborted) {
  plant::FlightResult flight = dob_flight();
  flight.trace[250].vel_W_mps.x() = std::numeric_limits<double>::infinity();
  const FlightMetrics m = compute_metrics(flight, velocity_spec());
  // Every metric is aborted but the position study's members, which do not apply to it.
  for (const MetricColumn& c : kMetricColumns)
    EXPECT_EQ((m.*c.member).status(), c.definition->only_for == MeasuredQuantity::position ? MetricStatus::not_applicable
                                                                               : MetricStatus::flight_aborted)
        << c.key;
  // A non-finite position does not matter to velocity metrics.
  plant::FlightResult decoy = dob_flight();
  decoy.trace[250].pos_W_m.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(compute_metrics(decoy, velocity_spec()).rmse_mps.ok());
}

TEST(VelocityMetrics, SpecUnitsAndReference) {
  const MetricSpec spec = velocity_spec();
  EXPECT_EQ(spec.unit(), "m/s");
  EXPECT_EQ(MetricSpec{}.unit(), "m");
  EXPECT_EQ(to_string(spec.quantity()), "velocity");
  plant::TraceSample sample;
  sample.ref_pos_W_m.x() = 7.0;  // ignored for velocity: the reference is the step
  sample.t_s = kStepTime_s - 0.01;
  EXPECT_EQ(spec.reference(sample), 0.0);
  sample.t_s = kStepTime_s;
  EXPECT_EQ(spec.reference(sample), kTarget_mps);
}

TEST(VelocityMetrics, VelocityStudiesFillOnlyTheMetresPerSecondMembers) {
  // Issue 14: no velocity in a member or column named _m. The velocity study's RMSE is in rmse_mps
  // (the value of VelocityMetrics.DobRecoversFromTheGust), rmse_m says not_applicable; the
  // position study of the same trace fills rmse_m and leaves rmse_mps not_applicable.
  const FlightMetrics v = compute_metrics(dob_flight(), velocity_spec());
  for (const MetricColumn& c : kMetricColumns) {
    if (c.definition->only_for == MeasuredQuantity::position) {
      EXPECT_EQ((v.*c.member).status(), MetricStatus::not_applicable) << c.key;
    }
  }
  for (const Metric FlightMetrics::*member : {&FlightMetrics::vibration_mps, &FlightMetrics::rmse_mps,
                                              &FlightMetrics::rmse_after_fault_mps, &FlightMetrics::peak_deviation_after_fault_mps})
    EXPECT_TRUE((v.*member).ok());
  MetricSpec position = velocity_spec();
  position.step_mps.reset();
  position.step_m = 1.0;
  const FlightMetrics p = compute_metrics(dob_flight(), position);
  EXPECT_TRUE(p.rmse_m.ok());
  EXPECT_EQ(p.rmse_mps.status(), MetricStatus::not_applicable);
  // The per-study tables show the study's own members, titled in its unit.
  const std::vector<std::string_view> keys = metric_keys_for(MeasuredQuantity::velocity);
  EXPECT_NE(std::find(keys.begin(), keys.end(), "rmse_mps"), keys.end());
  EXPECT_EQ(std::find(keys.begin(), keys.end(), "rmse_m"), keys.end());
  EXPECT_EQ(markdown_headers({"rmse_mps", "peak_deviation_after_fault_mps", "rmse_m"}),
            (std::vector<std::string>{"RMSE (m/s)", "Peak dev. (m/s)", "RMSE (m)"}));
}

}  // namespace
}  // namespace quadfault::reports
