#include "quadfault/reports/tracking_metrics.hpp"
#include "quadfault/reports/detail/number_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tracking/tracking_input.hpp"

namespace quadfault::reports {
namespace {

bool finite_trace(const plant::FlightResult& flight) {
  return std::all_of(flight.trace.begin(), flight.trace.end(), [](const plant::TraceSample& s) {
    return std::isfinite(s.t_s) && s.pos_W_m.allFinite() && s.ref_pos_W_m.allFinite();
  });
}

}  // namespace

TrackingMetrics compute_tracking_metrics(const plant::FlightResult& flight, const faults::TrackingSpec& spec) {
  spec.validate_resolved();
  TrackingMetrics m;
  if (flight.outcome != plant::FlightOutcome::completed || !finite_trace(flight)) {
    for (const TrackingColumn& c : kTrackingColumns) m.*c.member = Metric::missing(MetricStatus::flight_aborted);
    m.failed = true;
    m.failure = flight.outcome != plant::FlightOutcome::completed ? std::string(plant::to_string(flight.outcome))
                                                                   : "non-finite trace";
    return m;
  }
  if (flight.trace.size() < 2) return m;  // every metric not_applicable
  const detail::TrackingInput in = detail::tracking_input(flight, spec);
  for (std::size_t k = 0; k < in.d_m.size(); ++k) {
    if (in.d_m[k].norm() <= spec.safety_radius_m) continue;
    m.failed = true;
    m.failure = fmt::format("left the {} m safety tube at t = {:.3f} s", spec.safety_radius_m, in.t_s[k]);
    break;
  }
  for (const TrackingColumn& c : kTrackingColumns)
    if (c.definition->of_flight) m.*c.member = c.definition->of_flight(in);
  return m;
}

void add_fault_effect(TrackingMetrics& faulty, const plant::FlightResult& faulty_flight,
                      const FlightMetrics& faulty_step, const TrackingMetrics& fault_free,
                      const plant::FlightResult& fault_free_flight, const FlightMetrics& fault_free_step,
                      std::optional<double> fault_onset_s) {
  // A pair metric reads the flights' own metrics, never another pair metric.
  const detail::PairInput in{faulty, faulty_flight, faulty_step, fault_free, fault_free_flight, fault_free_step,
                             fault_onset_s};
  for (const TrackingColumn& c : kTrackingColumns)
    if (c.definition->of_pair) faulty.*c.member = c.definition->of_pair(in);
}

const TrackingColumn* tracking_column(std::string_view key) noexcept {
  for (const TrackingColumn& c : kTrackingColumns)
    if (c.key == key) return &c;
  return nullptr;
}

std::string tracking_summary_line(const TrackingMetrics& m, const faults::TrackingSpec& spec) {
  const Metric& in_tube = m.time_in_tube_fraction;
  const Metric in_tube_pct = in_tube.ok() ? Metric::of(100.0 * *in_tube.value()) : in_tube;
  return fmt::format("RMSE 3D {} (x {}, y {}, z {}), max path error {}, time in the {} m tube {}, vibration {}, {}",
                     metric_text(m.rmse_3d_m, 4, " m"), metric_text(m.rmse_x_m, 4, ""), metric_text(m.rmse_y_m, 4, ""),
                     metric_text(m.rmse_z_m, 4, ""), metric_text(m.max_path_error_m, 4, " m"), spec.tube_radius_m,
                     metric_text(in_tube_pct, 1, " %"), metric_text(m.vibration_3d_m, 4, " m"), m.failed ? "FAILED: " + m.failure : "ok");
}

}  // namespace quadfault::reports
