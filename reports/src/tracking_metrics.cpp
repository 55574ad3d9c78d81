#include "quadfault/reports/tracking_metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "quadfault/core/validation.hpp"
#include "series.hpp"

namespace quadfault::reports {
namespace {

using core::Vec3;

/// sqrt of the time average of f from t0 (f already squared), or not_applicable.
Metric root_mean(const std::vector<double>& t, const std::vector<double>& f, double t0) {
  const std::optional<double> mean = detail::time_average(t, f, t0);
  return mean ? Metric::of(std::sqrt(std::max(0.0, *mean))) : Metric::missing(MetricStatus::not_applicable);
}

/// Distance from p to the segment [a, b].
double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

/// The reference polyline with consecutive repeats (holds) dropped.
std::vector<Vec3> path_of(const std::vector<plant::TraceSample>& trace) {
  std::vector<Vec3> path;
  for (const auto& s : trace)
    if (path.empty() || s.ref_pos_m != path.back()) path.push_back(s.ref_pos_m);
  return path;
}

double path_distance(const Vec3& p, const std::vector<Vec3>& path) {
  if (path.size() == 1) return (p - path.front()).norm();
  double best = INFINITY;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) best = std::min(best, segment_distance(p, path[j], path[j + 1]));
  return best;
}

bool finite_trace(const plant::FlightResult& flight) {
  return std::all_of(flight.trace.begin(), flight.trace.end(), [](const plant::TraceSample& s) {
    return std::isfinite(s.t_s) && s.pos_m.allFinite() && s.ref_pos_m.allFinite();
  });
}

void abort_all(TrackingMetrics& m) {
  for (const TrackingColumn& c : kTrackingColumns) m.*c.member = Metric::missing(MetricStatus::flight_aborted);
}

}  // namespace

TrackingMetrics compute_tracking_metrics(const plant::FlightResult& flight, const faults::TrackingSpec& spec) {
  spec.validate_resolved();
  TrackingMetrics m;
  if (flight.outcome != plant::FlightOutcome::completed || !finite_trace(flight)) {
    abort_all(m);
    m.failed = true;
    m.failure = flight.outcome != plant::FlightOutcome::completed ? std::string(plant::to_string(flight.outcome))
                                                                   : "non-finite trace";
    return m;
  }
  const std::size_t n = flight.trace.size();
  if (n < 2) return m;  // every metric not_applicable
  std::vector<double> t(n), d2(n), axis2[3], path(n), inside(n);
  for (auto& a : axis2) a.resize(n);
  const std::vector<Vec3> reference_path = path_of(flight.trace);
  for (std::size_t k = 0; k < n; ++k) {
    const plant::TraceSample& s = flight.trace[k];
    const Vec3 d = s.pos_m - s.ref_pos_m;
    t[k] = s.t_s;
    d2[k] = d.squaredNorm();
    for (int i = 0; i < 3; ++i) axis2[i][k] = d[i] * d[i];
    path[k] = path_distance(s.pos_m, reference_path);
    inside[k] = d.norm() <= spec.tube_radius_m ? 1.0 : 0.0;
    if (!m.failed && d.norm() > spec.safety_radius_m) {
      m.failed = true;
      m.failure = fmt::format("left the {} m safety tube at t = {:.3f} s", spec.safety_radius_m, s.t_s);
    }
  }
  m.rmse_3d_m = root_mean(t, d2, t.front());
  m.rmse_x_m = root_mean(t, axis2[0], t.front());
  m.rmse_y_m = root_mean(t, axis2[1], t.front());
  m.rmse_z_m = root_mean(t, axis2[2], t.front());
  if (spec.fault_onset_s && *spec.fault_onset_s < t.back())
    m.rmse_after_fault_3d_m = root_mean(t, d2, std::max(*spec.fault_onset_s, t.front()));
  if (const auto mean = detail::time_average(t, path, t.front())) m.mean_path_error_m = Metric::of(*mean);
  m.max_path_error_m = Metric::of(*std::max_element(path.begin(), path.end()));
  if (const auto share = detail::time_average(t, inside, t.front())) m.time_in_tube_fraction = Metric::of(*share);
  // Vibration: over the window's samples, sqrt(mean |d|^2 - |mean d|^2) (both time averages).
  const double from_s = std::max(spec.window_from_s.value_or(t.front()), t.front());
  const double to_s = std::min(spec.window_to_s.value_or(t.back()), t.back());
  if (to_s > from_s) {
    std::vector<double> tw, dw[3], dw2;
    for (std::size_t k = 0; k < n; ++k) {
      if (t[k] < from_s || t[k] > to_s) continue;
      const Vec3 d = flight.trace[k].pos_m - flight.trace[k].ref_pos_m;
      tw.push_back(t[k]);
      for (int i = 0; i < 3; ++i) dw[i].push_back(d[i]);
      dw2.push_back(d.squaredNorm());
    }
    if (tw.size() >= 2) {
      double mean_sq = detail::time_average(tw, dw2, tw.front()).value_or(0.0);
      for (auto& axis : dw) mean_sq -= std::pow(detail::time_average(tw, axis, tw.front()).value_or(0.0), 2);
      m.vibration_3d_m = Metric::of(std::sqrt(std::max(0.0, mean_sq)));
    }
  }
  return m;
}

void add_fault_effect(TrackingMetrics& faulty, const plant::FlightResult& faulty_flight,
                      const FlightMetrics& faulty_step, const TrackingMetrics& fault_free,
                      const plant::FlightResult& fault_free_flight, const FlightMetrics& fault_free_step,
                      std::optional<double> fault_onset_s) {
  const auto delta = [](const Metric& a, const Metric& b) {
    if (a.status() == MetricStatus::flight_aborted || b.status() == MetricStatus::flight_aborted)
      return Metric::missing(MetricStatus::flight_aborted);
    return a.ok() && b.ok() ? Metric::of(*a.value() - *b.value()) : Metric::missing(MetricStatus::not_applicable);
  };
  faulty.fault_delta_rmse_3d_m = delta(faulty.rmse_3d_m, fault_free.rmse_3d_m);
  faulty.fault_delta_max_path_error_m = delta(faulty.max_path_error_m, fault_free.max_path_error_m);
  faulty.fault_delta_sse_abs_pct = delta(faulty_step.sse_abs_pct, fault_free_step.sse_abs_pct);
  if (faulty.failed || fault_free.failed) {
    faulty.fault_peak_deviation_m = Metric::missing(MetricStatus::flight_aborted);
    return;
  }
  const double onset_s = fault_onset_s.value_or(-INFINITY);
  const std::size_t n = std::min(faulty_flight.trace.size(), fault_free_flight.trace.size());
  std::optional<double> peak;
  for (std::size_t k = 0; k < n; ++k) {
    const plant::TraceSample& a = faulty_flight.trace[k];
    const plant::TraceSample& b = fault_free_flight.trace[k];
    if (std::abs(a.t_s - b.t_s) > 1e-9) break;
    if (a.t_s < onset_s) continue;
    peak = std::max(peak.value_or(0.0), (a.pos_m - b.pos_m).norm());
  }
  faulty.fault_peak_deviation_m = peak ? Metric::of(*peak) : Metric::missing(MetricStatus::not_applicable);
}

const TrackingColumn* tracking_column(std::string_view key) noexcept {
  for (const TrackingColumn& c : kTrackingColumns)
    if (c.key == key) return &c;
  return nullptr;
}

std::string tracking_summary_line(const TrackingMetrics& m, const faults::TrackingSpec& spec) {
  const auto v = [](const Metric& x, int decimals) {
    return x.ok() ? fmt::format("{:.{}f}", *x.value(), decimals) : std::string(to_string(x.status()));
  };
  return fmt::format("RMSE 3D {} m (x {}, y {}, z {}), max path error {} m, {} % in the {} m tube, vibration {} m, {}",
                     v(m.rmse_3d_m, 4), v(m.rmse_x_m, 4), v(m.rmse_y_m, 4), v(m.rmse_z_m, 4), v(m.max_path_error_m, 4),
                     m.time_in_tube_fraction.ok() ? fmt::format("{:.1f}", 100.0 * *m.time_in_tube_fraction.value()) : "n/a",
                     spec.tube_radius_m, v(m.vibration_3d_m, 4), m.failed ? "FAILED: " + m.failure : "ok");
}

}  // namespace quadfault::reports
