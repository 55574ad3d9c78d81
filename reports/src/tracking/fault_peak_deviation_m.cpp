// Fault peak deviation (m): max over the samples k with t_k >= the fault onset of
// |pos_k(flight) - pos_k(fault-free pair)|, the samples matched by index while their times agree to
// 1e-9 s. flight_aborted when either flight failed; not_applicable without a matched sample.
#include <algorithm>
#include <cmath>

#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric fault_peak_deviation(const detail::PairInput& in) {
  if (in.faulty.failed || in.fault_free.failed) return Metric::missing(MetricStatus::flight_aborted);
  const double onset_s = in.fault_onset_s.value_or(-INFINITY);
  const auto& faulty = in.faulty_flight.trace;
  const auto& fault_free = in.fault_free_flight.trace;
  const std::size_t n = std::min(faulty.size(), fault_free.size());
  std::optional<double> peak;
  for (std::size_t k = 0; k < n; ++k) {
    if (std::abs(faulty[k].t_s - fault_free[k].t_s) > 1e-9) break;
    if (faulty[k].t_s < onset_s) continue;
    peak = std::max(peak.value_or(0.0), (faulty[k].pos_W_m - fault_free[k].pos_W_m).norm());
  }
  return peak ? Metric::of(*peak) : Metric();
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::fault_peak_deviation_m{
    "Fault peak dev. (m)", 4, "m", "largest distance between the flight and its fault-free pair from the fault onset on",
    nullptr, &fault_peak_deviation};

}  // namespace quadfault::reports
