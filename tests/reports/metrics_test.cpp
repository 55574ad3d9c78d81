// Every metric of metrics.hpp against answers derived by hand (or, for the second-order response,
// with mpmath root finding and quadrature on the closed form, as the comments say).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quadfault/core/validation.hpp"
#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/metrics.hpp"
#include "metric_value.hpp"
#include "synthetic_traces.hpp"
#include "thrown.hpp"

namespace quadfault::reports {
namespace {

using faults::MeasuredQuantity;
using faults::MetricSpec;
using testing::exponential_approach;
using testing::judge_last_seconds;
using testing::sampled_flight;
using testing::second_order_step;
using testing::step_reference;

using testing::value;

/// A flight on z with the samples (t_k = k s, y_k = target + e_k) and a step at t = 0 from
/// target - 1 to target = 1 (S = 1, band 0.02).
plant::FlightResult hand_trace(const std::vector<double>& e) {
  plant::FlightResult flight;
  for (std::size_t k = 0; k < e.size(); ++k) {
    plant::TraceSample s;
    s.t_s = static_cast<double>(k);
    s.pos_W_m.z() = 1.0 + e[k];
    s.ref_pos_W_m.z() = 1.0;
    flight.trace.push_back(s);
  }
  return flight;
}

MetricSpec step_spec(int axis, double step_time_s, double initial_m, double target_m,
                     std::optional<double> fault_onset_s = std::nullopt) {
  MetricSpec spec;
  spec.axis = axis;
  spec.step_time_s = step_time_s;
  spec.initial = initial_m;
  spec.target = target_m;
  spec.fault_onset_s = fault_onset_s;
  spec.step_m = std::abs(target_m - initial_m);
  judge_last_seconds(spec);
  return spec;
}

MetricSpec unit_step_spec() { return step_spec(2, 0.0, 0.0, 1.0); }

TEST(Metrics, SettlingInterpolatesTheCrossingOfTheBandEdge) {
  // e = 0.03 at t = 2 (outside the 0.02 band), 0.01 at t = 3: the line crosses +0.02 at
  // t = 2 + (0.02 - 0.03) / (0.01 - 0.03) = 2.5. From below: -0.06 -> -0.01 crosses -0.02 at
  // t = 2 + (-0.02 + 0.06) / (-0.01 + 0.06) = 2.8. Exact arithmetic up to rounding: tolerance 1e-12.
  EXPECT_NEAR(value(compute_metrics(hand_trace({-1.0, -0.5, 0.03, 0.01, 0.0}), unit_step_spec()).settling_time_s), 2.5, 1e-12);
  EXPECT_NEAR(value(compute_metrics(hand_trace({-1.0, -0.5, -0.06, -0.01, 0.0}), unit_step_spec()).settling_time_s), 2.8, 1e-12);
  // Every sample inside the band from the step on: settled at once.
  EXPECT_EQ(value(compute_metrics(hand_trace({0.01, -0.01, 0.0}), unit_step_spec()).settling_time_s), 0.0);
  // Leaves the band at the very last sample: never settled.
  EXPECT_EQ(compute_metrics(hand_trace({-1.0, 0.0, 0.05}), unit_step_spec()).settling_time_s.status(),
            MetricStatus::never_settled);
}

TEST(Metrics, SteadyStateErrorWindowStartIsInterpolated) {
  // Samples e = 0, 0, 0.1, 0.3 at t = 0..3, window 1.5 s: [1.5, 3]. e(1.5) = 0.05 (linear), so the
  // integral is 0.5 * (0.05 + 0.1) * 0.5 + 0.5 * (0.1 + 0.3) * 1 = 0.2375, mean 0.2375 / 1.5 =
  // 0.158333.. -> 15.8333 % of S = 1. Exact up to rounding: tolerance 1e-12.
  MetricSpec spec = unit_step_spec();
  judge_last_seconds(spec, 1.5);
  const FlightMetrics m = compute_metrics(hand_trace({0.0, 0.0, 0.1, 0.3}), spec);
  EXPECT_NEAR(value(m.sse_abs_pct), 0.2375 / 1.5 * 100.0, 1e-12);
  EXPECT_NEAR(value(m.sse_signed_pct), 0.2375 / 1.5 * 100.0, 1e-12);
}

TEST(Metrics, ExponentialApproach) {
  // y = 1 + (1 - exp(-(t - 1) / 0.5)) from the step at t0 = 1 s, S = 1 m, tau = 0.5 s, dt = 0.01 s,
  // 10 s; reference: the step (k = 100 gives t = 1.0 exactly, so the step sample has d = -1).
  const double tau_s = 0.5;
  const plant::FlightResult flight =
      sampled_flight(10.0, 0.01, 2, exponential_approach(1.0, 1.0, 2.0, tau_s), step_reference(1.0, 1.0, 2.0));
  const MetricSpec spec = step_spec(2, 1.0, 1.0, 2.0);
  const FlightMetrics m = compute_metrics(flight, spec);

  // |e| = exp(-x / tau) <= 0.02 from x = tau ln 50 = 1.956012 s. Linear interpolation of a convex
  // curve: error <= dt^2 / (8 tau) = 2.5e-5 s; tolerance 1e-4 (measured 2.4e-5).
  EXPECT_NEAR(value(m.settling_time_s), tau_s * std::log(50.0), 1e-4);
  // 10 % at x = -tau ln 0.9, 90 % at x = tau ln 10: rise = tau ln 9 = 1.098612 s; tolerance 1e-4
  // (measured 8.4e-6).
  EXPECT_NEAR(value(m.rise_time_s), tau_s * std::log(9.0), 1e-4);
  // Never passes the target.
  EXPECT_EQ(value(m.overshoot_pct), 0.0);
  // Window [8, 10] s = x in [7, 9]: mean |e| = (tau / 2) (e^-14 - e^-18) = 2.040747e-7 -> 2.040747e-5 %.
  // Trapezoid rule overestimates by dt^2 / (12 tau^2) = 3.3e-5 relative; tolerance 1e-8 % (measured
  // 6.8e-10 %).
  const double sse_pct = 100.0 * tau_s / 2.0 * (std::exp(-14.0) - std::exp(-18.0));
  EXPECT_NEAR(value(m.sse_abs_pct), sse_pct, 1e-8);
  EXPECT_NEAR(value(m.sse_signed_pct), -sse_pct, 1e-8);  // short of the target: negative
  // d = 0 before the step, d = -exp(-x / tau) after: the trapezoid over [0.99, 1.0] adds 0.5 * dt * 1
  // to the integral of d^2, the exponential tail adds (tau / 2)(1 - e^-36) = 0.25, over 10 s:
  // rmse = sqrt((0.005 + 0.25) / 10) = 0.159687 m. Trapezoid on exp(-4x): +1.3e-4 relative of 0.25,
  // so +1.0e-5 m; tolerance 2e-5 m (measured 1.04e-5).
  EXPECT_NEAR(value(m.rmse_m), std::sqrt((0.005 + 0.25) / 10.0), 2e-5);
  // No fault: the fault metrics say so.
  EXPECT_EQ(m.recovery_time_s.status(), MetricStatus::not_applicable);
  EXPECT_EQ(m.rmse_after_fault_m.status(), MetricStatus::not_applicable);
  EXPECT_EQ(m.peak_deviation_after_fault_pct.status(), MetricStatus::not_applicable);
  EXPECT_EQ(m.sample_count, 1001);
  EXPECT_EQ(m.end_time_s, 10.0);
}

TEST(Metrics, ExponentialApproachWithThreePercentDeficitNeverSettles) {
  // Ends at 97 % of the step: |e| -> 0.03 > 0.02 band. SSE over [8, 10]: mean |e| / S =
  // 0.03 + 0.97 (tau / 2)(e^-14 - e^-18) = 0.0300001979 -> 3.0000198 %; tolerance 1e-6 %.
  const plant::FlightResult flight =
      sampled_flight(10.0, 0.01, 0, exponential_approach(1.0, 0.0, 1.0, 0.5, 0.97), step_reference(1.0, 0.0, 1.0));
  const FlightMetrics m = compute_metrics(flight, step_spec(0, 1.0, 0.0, 1.0));
  EXPECT_EQ(m.settling_time_s.status(), MetricStatus::never_settled);
  EXPECT_FALSE(m.settling_time_s.value().has_value());
  EXPECT_NEAR(value(m.sse_abs_pct), 100.0 * (0.03 + 0.97 * 0.25 * (std::exp(-14.0) - std::exp(-18.0))), 1e-6);
}

TEST(Metrics, OvershootingSecondOrderResponseWithFaultDip) {
  // Downward step 1.5 -> 1.0 m (S = -0.5 m, band 0.01 m) at t0 = 1 s, zeta = 0.5, wn = 4 rad/s; at
  // tf = 6 s a fault dip -0.1 |S| (x / 0.5) e^(1 - x / 0.5), x = t - tf (peak 0.05 m at x = 0.5 s,
  // beyond the target in the step's direction). dt = 1 ms, 12 s. Expected values from the closed
  // form with mpmath (tests/reports/second_order_expected.py: roots by bracketing + Anderson,
  // integrals by quadrature):
  //   overshoot = exp(-pi zeta / sqrt(1 - zeta^2)) = 16.303353 %   (sample max, error < 1e-4 %)
  //   t10 = 1.1220573, t90 = 1.5314506 -> rise 0.4093932 s
  //   last exit of |e| > 0.01 m before tf: 3.0190872 s -> settling 2.0190872 s
  //   last exit after tf: 7.9971493 s -> recovery 1.9971493 s
  //   max |e| after tf = 0.04999085 m = 9.998170 % of |S| (ringing e^-10 moves it from 0.05)
  //   final window [10, 12]: mean |e| = 0.01997433 % of |S|, signed e / S the same (beyond target)
  //   RMSE of d over [6, 12] = 0.01961576 m
  // Tolerances: times 1e-5 s (linear interpolation at 1 ms; measured <= 5.2e-7), metres 1e-6
  // (measured 1.5e-10), percentages 1e-4 % (sample maxima, trapezoid rule; measured <= 1.3e-6 %).
  const double abs_step_m = 0.5;
  const auto response = second_order_step(1.0, 1.5, 1.0, 0.5, 4.0);
  const auto y = [&](double t_s) {
    const double x = t_s - 6.0;
    const double dip = x < 0.0 ? 0.0 : -0.1 * abs_step_m * (x / 0.5) * std::exp(1.0 - x / 0.5);
    return response(t_s) + dip;
  };
  const plant::FlightResult flight = sampled_flight(12.0, 0.001, 1, y, step_reference(1.0, 1.5, 1.0));
  const MetricSpec spec = step_spec(1, 1.0, 1.5, 1.0, 6.0);
  const FlightMetrics m = compute_metrics(flight, spec);

  EXPECT_NEAR(value(m.overshoot_pct), 16.303353, 1e-4);
  EXPECT_NEAR(value(m.rise_time_s), 0.4093932, 1e-5);
  EXPECT_NEAR(value(m.settling_time_s), 2.0190872, 1e-5);
  EXPECT_NEAR(value(m.recovery_time_s), 1.9971493, 1e-5);
  EXPECT_NEAR(value(m.peak_deviation_after_fault_m), 0.04999085, 1e-6);
  EXPECT_NEAR(value(m.peak_deviation_after_fault_pct), 9.998170, 1e-4);
  EXPECT_NEAR(value(m.sse_abs_pct), 0.01997433, 1e-4);
  EXPECT_NEAR(value(m.sse_signed_pct), 0.01997433, 1e-4);
  EXPECT_NEAR(value(m.rmse_after_fault_m), 0.01961576, 1e-6);
}

TEST(Metrics, NeverSettlingRamp) {
  // y = t / 10 (S = 1 from 0 at t0 = 0) for 15 s at dt = 0.1 s: passes the target at 10 s and keeps
  // going. Linear, so every interpolation is exact (tolerance 1e-9):
  //   never settles (the last sample, 1.5, is outside the band);
  //   rise: 10 % at 1 s, 90 % at 9 s -> 8 s;
  //   overshoot: the last sample's 1.5 -> 50 %;
  //   final window [13, 15]: e = t / 10 - 1 > 0, mean at the midpoint 14 s: 40 %, signed +40 %.
  const plant::FlightResult flight =
      sampled_flight(15.0, 0.1, 2, [](double t_s) { return t_s / 10.0; }, step_reference(0.0, 0.0, 1.0));
  const FlightMetrics m = compute_metrics(flight, unit_step_spec());
  EXPECT_EQ(m.settling_time_s.status(), MetricStatus::never_settled);
  EXPECT_NEAR(value(m.rise_time_s), 8.0, 1e-9);
  EXPECT_NEAR(value(m.overshoot_pct), 50.0, 1e-9);
  EXPECT_NEAR(value(m.sse_abs_pct), 40.0, 1e-9);
  EXPECT_NEAR(value(m.sse_signed_pct), 40.0, 1e-9);
}

TEST(Metrics, RampThatNeverReachesNinetyPercent) {
  // y = t / 20 for 15 s: reaches 10 % (at 2 s) but never 90 %: the rise time says so.
  const plant::FlightResult flight =
      sampled_flight(15.0, 0.1, 2, [](double t_s) { return t_s / 20.0; }, step_reference(0.0, 0.0, 1.0));
  const FlightMetrics m = compute_metrics(flight, unit_step_spec());
  EXPECT_EQ(m.rise_time_s.status(), MetricStatus::never_reached);
  EXPECT_EQ(m.settling_time_s.status(), MetricStatus::never_settled);
}

TEST(Metrics, DivergedFlightHasNoMetrics) {
  plant::FlightResult flight =
      sampled_flight(3.0, 0.01, 2, exponential_approach(0.0, 0.0, 1.0, 0.3), step_reference(0.0, 0.0, 1.0));
  flight.outcome = plant::FlightOutcome::diverged;
  flight.message = "position non-finite at t = 3.0 s";
  MetricSpec spec = unit_step_spec();
  spec.fault_onset_s = 1.0;
  const FlightMetrics m = compute_metrics(flight, spec);
  EXPECT_EQ(m.outcome, plant::FlightOutcome::diverged);
  EXPECT_EQ(m.message, "position non-finite at t = 3.0 s");
  // Aborted, but the velocity study's members, which a position study never has.
  for (const MetricColumn& c : kMetricColumns) {
    EXPECT_EQ((m.*c.member).status(), c.definition->only_for == MeasuredQuantity::velocity ? MetricStatus::not_applicable
                                                                              : MetricStatus::flight_aborted)
        << c.key;
    EXPECT_FALSE((m.*c.member).value().has_value()) << c.key;
  }
}

TEST(Metrics, NonFiniteSampleInACompletedFlightCountsAsAborted) {
  plant::FlightResult flight = hand_trace({-1.0, 0.0, 0.0, 0.0});
  flight.trace[2].pos_W_m.z() = std::numeric_limits<double>::quiet_NaN();
  const FlightMetrics m = compute_metrics(flight, unit_step_spec());
  EXPECT_EQ(m.sse_abs_pct.status(), MetricStatus::flight_aborted);
  EXPECT_EQ(m.settling_time_s.status(), MetricStatus::flight_aborted);
}

TEST(Metrics, EmptyTraceIsNotApplicableNotZero) {
  const FlightMetrics m = compute_metrics(plant::FlightResult{}, unit_step_spec());
  for (const MetricColumn& c : kMetricColumns) EXPECT_EQ((m.*c.member).status(), MetricStatus::not_applicable) << c.key;
}

TEST(Metrics, RecoveryIsZeroWhenTheFaultNeverLeavesTheBandAndMissingWhenItEndsOutside) {
  MetricSpec spec = unit_step_spec();
  spec.fault_onset_s = 2.0;
  // After t = 2 every |e| <= 0.02.
  EXPECT_EQ(value(compute_metrics(hand_trace({-1.0, 0.0, 0.01, -0.015, 0.0}), spec).recovery_time_s), 0.0);
  // Pushed out at t = 3 and still out at the end.
  const FlightMetrics out = compute_metrics(hand_trace({-1.0, 0.0, 0.0, 0.05, 0.04}), spec);
  EXPECT_EQ(out.recovery_time_s.status(), MetricStatus::never_settled);
  // Settling is judged before the fault: inside from t = 1 to t = 2 (the fault's kick is not its business):
  // e crosses -0.02 between t = 0 (-1) and t = 1 (0) at 1 - 0.02 = 0.98 s.
  EXPECT_NEAR(value(out.settling_time_s), 0.98, 1e-12);
  // Peak deviation after the fault: max |d| over t >= 2 = 0.05 m = 5 % of S.
  EXPECT_NEAR(value(out.peak_deviation_after_fault_pct), 5.0, 1e-12);
}

TEST(Metrics, FinalWindowIsClippedToTheStep) {
  // Step at t = 2 of a 3 s trace, window 2 s: only [2, 3] counts. e = -1 at t = 2, 0 at t = 3:
  // mean |e| = 0.5 -> 50 %.
  MetricSpec spec = unit_step_spec();
  spec.step_time_s = 2.0;
  const FlightMetrics m = compute_metrics(hand_trace({0.3, 0.3, -1.0, 0.0}), spec);
  EXPECT_NEAR(value(m.sse_abs_pct), 50.0, 1e-12);
}

TEST(Metrics, VibrationIsTheSpreadAboutTheMeanNotTheOffset) {
  // Window [2, 4] (the default 2 s before the end), samples e = 0.2, 0, 0.2 at t = 2, 3, 4: the
  // trapezoid mean is 0.1, the squared deviations are 0.01 at every sample, so vibration =
  // sqrt(0.01) = 0.1 m, while SSE = mean |e| = 10 %. A constant offset of 0.05 m over the window
  // is 5 % SSE and no vibration. Exact up to rounding: tolerance 1e-12.
  const FlightMetrics wavy = compute_metrics(hand_trace({-1.0, 0.0, 0.2, 0.0, 0.2}), unit_step_spec());
  EXPECT_NEAR(value(wavy.vibration_m), 0.1, 1e-12);
  EXPECT_NEAR(value(wavy.sse_abs_pct), 10.0, 1e-12);
  EXPECT_EQ(wavy.vibration_mps.status(), MetricStatus::not_applicable);  // a position study
  const FlightMetrics offset = compute_metrics(hand_trace({-1.0, 0.05, 0.05, 0.05, 0.05}), unit_step_spec());
  EXPECT_NEAR(value(offset.vibration_m), 0.0, 1e-12);
  EXPECT_NEAR(value(offset.sse_abs_pct), 5.0, 1e-12);
}

TEST(MetricSpec, ValidateNamesTheField) {
  MetricSpec spec = unit_step_spec();
  spec.target = spec.initial;
  try {
    spec.validate_resolved();
    FAIL() << "a zero step must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("MetricSpec.target = 0: must differ from initial"), std::string::npos) << e.what();
  }
  spec = unit_step_spec();
  spec.axis = 3;
  EXPECT_NE(quadfault::testing::thrown_message<core::InvalidParameter>([&] { spec.validate_resolved(); })
                .find("MetricSpec.axis = 3: must be 0 (x), 1 (y) or 2 (z)"),
            std::string::npos);
  spec = unit_step_spec();
  spec.band_pct = 0.0;
  EXPECT_NE(quadfault::testing::thrown_message<core::InvalidParameter>([&] { spec.validate_resolved(); })
                .find("MetricSpec.band_pct = 0: must be in (0, 100]"),
            std::string::npos);
}

}  // namespace
}  // namespace quadfault::reports
