// Tracking metrics (issue 14) on synthetic traces whose values follow from their construction.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "quadfault/reports/tracking_metrics.hpp"

namespace qr = quadfault::reports;
namespace qp = quadfault::plant;
using quadfault::core::Vec3;

namespace {

/// Samples every dt_s on [0, 10] s: reference along +X at 1 m/s, position = reference + offset(t).
qp::FlightResult line_flight(const std::function<Vec3(double)>& offset, double dt_s = 0.01) {
  qp::FlightResult f;
  for (int k = 0; k <= static_cast<int>(std::lround(10.0 / dt_s)); ++k) {
    qp::TraceSample s;
    s.t_s = k * dt_s;
    s.ref_pos_W_m = Vec3(s.t_s, 0.0, 1.0);
    s.pos_W_m = s.ref_pos_W_m + offset(s.t_s);
    f.trace.push_back(s);
  }
  f.end_time_s = 10.0;
  return f;
}

}  // namespace

// A definition with neither function would be not_applicable on every flight, without a word; one
// with both would be computed twice, from two different inputs.
TEST(TrackingMetrics, EveryDefinitionIsOfTheFlightOrOfThePairNotBoth) {
  for (const qr::TrackingColumn& c : qr::kTrackingColumns)
    EXPECT_NE(c.definition->of_flight == nullptr, c.definition->of_pair == nullptr) << c.key;
}

TEST(TrackingMetrics, ConstantCrossTrackOffsetGivesItsNormEverywhere) {
  // d = (0, 0.03, 0.04): |d| = 0.05 at every sample, perpendicular to the path, so the path error
  // equals the tracking error; constant, so no vibration; inside a 0.1 m tube all the time.
  const qr::TrackingMetrics m = qr::compute_tracking_metrics(line_flight([](double) { return Vec3(0, 0.03, 0.04); }), {});
  EXPECT_NEAR(*m.rmse_3d_m.value(), 0.05, 1e-12);
  EXPECT_NEAR(*m.rmse_x_m.value(), 0.0, 1e-12);
  EXPECT_NEAR(*m.rmse_y_m.value(), 0.03, 1e-12);
  EXPECT_NEAR(*m.rmse_z_m.value(), 0.04, 1e-12);
  EXPECT_NEAR(*m.mean_path_error_m.value(), 0.05, 1e-12);
  EXPECT_NEAR(*m.max_path_error_m.value(), 0.05, 1e-12);
  EXPECT_NEAR(*m.vibration_3d_m.value(), 0.0, 1e-7);  // sqrt of a difference of equal means: rounding ~1e-9
  EXPECT_EQ(*m.time_in_tube_fraction.value(), 1.0);
  EXPECT_FALSE(m.failed);
  EXPECT_EQ(m.rmse_after_fault_3d_m.status(), qr::MetricStatus::not_applicable);
  EXPECT_EQ(m.fault_delta_rmse_3d_m.status(), qr::MetricStatus::not_applicable);
}

TEST(TrackingMetrics, LagAlongThePathIsTrackingErrorButNoPathError) {
  // pos(t) = ref(t - 0.2) on the line (clamped at the start): tracking error 0.2 m after t = 0.2 s,
  // path error 0 (the vehicle is on the path, only late).
  const qr::TrackingMetrics m =
      qr::compute_tracking_metrics(line_flight([](double t) { return Vec3(-std::min(t, 0.2), 0, 0); }), {});
  EXPECT_NEAR(*m.max_path_error_m.value(), 0.0, 1e-12);
  EXPECT_NEAR(*m.mean_path_error_m.value(), 0.0, 1e-12);
  // RMSE: sqrt((integral_0^0.2 t^2 dt + 0.04 * 9.8) / 10) by the trapezoid rule on 0.01 s steps:
  // the first part is 2.67e-3 exact, 2.68e-3 trapezoid, so 0.19817 within 1e-5.
  EXPECT_NEAR(*m.rmse_3d_m.value(), std::sqrt((0.2 * 0.2 * 0.2 / 3.0 + 0.04 * 9.8) / 10.0), 1e-5);
}

TEST(TrackingMetrics, VibrationIsTheRmsAboutTheMean) {
  // d_y = 0.05 + 0.02 sin(2 pi t) over 10 whole periods: the RMS about the mean is 0.02 / sqrt 2;
  // the trapezoid rule on 100 samples per period integrates sin^2 over whole periods exactly
  // (to rounding), the mean of sin to 1e-17.
  const qr::TrackingMetrics m = qr::compute_tracking_metrics(
      line_flight([](double t) { return Vec3(0, 0.05 + 0.02 * std::sin(2 * std::numbers::pi * t), 0); }), {});
  EXPECT_NEAR(*m.vibration_3d_m.value(), 0.02 / std::sqrt(2.0), 1e-9);
  quadfault::faults::TrackingSpec window;
  window.window_from_s = 2.0;
  window.window_to_s = 4.0;
  EXPECT_NEAR(*qr::compute_tracking_metrics(line_flight([](double t) {
                                              return Vec3(0, 0.05 + 0.02 * std::sin(2 * std::numbers::pi * t), 0);
                                            }),
                                            window)
                   .vibration_3d_m.value(),
              0.02 / std::sqrt(2.0), 1e-9);
}

TEST(TrackingMetrics, TubeFractionFailureAndAbortedFlights) {
  // |d| = 0.05 before 5 s, 0.2 from 5 s: half the time in the 0.1 m tube; one interval (4.99, 5.0]
  // straddles the edge and counts half: 0.5 - 0.005 / 10... exactly (499.5 * 0.01) / 10 = 0.4995.
  const auto offset = [](double t) { return Vec3(0, t < 5.0 - 1e-9 ? 0.05 : 0.2, 0); };
  const qr::TrackingMetrics m = qr::compute_tracking_metrics(line_flight(offset), {});
  EXPECT_NEAR(*m.time_in_tube_fraction.value(), 0.4995, 1e-12);
  EXPECT_FALSE(m.failed);
  quadfault::faults::TrackingSpec tight;
  tight.tube_radius_m = 0.01;
  tight.safety_radius_m = 0.1;
  const qr::TrackingMetrics out = qr::compute_tracking_metrics(line_flight(offset), tight);
  EXPECT_TRUE(out.failed);
  EXPECT_EQ(out.failure, "left the 0.1 m safety tube at t = 5.000 s");
  qp::FlightResult diverged = line_flight(offset);
  diverged.outcome = qp::FlightOutcome::diverged;
  const qr::TrackingMetrics aborted = qr::compute_tracking_metrics(diverged, {});
  EXPECT_TRUE(aborted.failed);
  EXPECT_EQ(aborted.rmse_3d_m.status(), qr::MetricStatus::flight_aborted);
  quadfault::faults::TrackingSpec bad;
  bad.safety_radius_m = 0.05;  // inside the 0.1 m tube
  EXPECT_THROW((void)qr::compute_tracking_metrics(diverged, bad), std::invalid_argument);
}

TEST(TrackingMetrics, FaultEffectAgainstTheFaultFreeFlight) {
  // The faulty flight leaves the fault-free one by 0.1 m along z from the 5 s onset.
  const qp::FlightResult free = line_flight([](double) { return Vec3(0, 0.03, 0); });
  const qp::FlightResult faulty = line_flight([](double t) { return Vec3(0, 0.03, t >= 5.0 ? 0.1 : 0.0); });
  quadfault::faults::TrackingSpec spec;
  spec.fault_onset_s = 5.0;
  qr::TrackingMetrics a = qr::compute_tracking_metrics(faulty, spec);
  const qr::TrackingMetrics b = qr::compute_tracking_metrics(free, spec);
  qr::FlightMetrics step_a, step_b;
  step_a.sse_abs_pct = qr::Metric::of(3.0);
  step_b.sse_abs_pct = qr::Metric::of(1.25);
  qr::add_fault_effect(a, faulty, step_a, b, free, step_b, spec.fault_onset_s);
  EXPECT_NEAR(*a.fault_peak_deviation_m.value(), 0.1, 1e-12);
  // The faulty RMSE by the trapezoid rule on the 0.01 s samples: |d|^2 = 0.0009 m^2 throughout plus
  // 0.01 m^2 from the sample at 5 s, whose interval (4.99, 5] counts half: the integral is
  // 0.0009 x 10 + 0.01 x 5 + 0.5 x 0.01 x 0.01 = 0.05905 m^2 s, the RMSE sqrt(0.005905) = 0.0768440 m
  // and the delta against the fault-free 0.03 m is 0.0468440 m. Measured 2e-16 m off; tolerance 1e-12.
  EXPECT_NEAR(*a.fault_delta_rmse_3d_m.value(), std::sqrt(0.005905) - 0.03, 1e-12);
  EXPECT_GT(*a.fault_delta_rmse_3d_m.value(), 0.0);
  EXPECT_NEAR(*a.fault_delta_sse_abs_pct.value(), 1.75, 1e-12);
  // After the onset the faulty error is sqrt(0.03^2 + 0.1^2) throughout.
  EXPECT_NEAR(*a.rmse_after_fault_3d_m.value(), std::hypot(0.03, 0.1), 1e-12);
}
