// Time in the tube (fraction of the flight): the time average of the indicator |d_k| <= tube_radius_m
// (per interval: the mean of its two ends' indicators, the trapezoid rule).
#include <vector>

#include "../series.hpp"
#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric time_in_tube(const detail::TrackingInput& in) {
  std::vector<double> inside(in.d_m.size());
  for (std::size_t k = 0; k < inside.size(); ++k) inside[k] = in.d_m[k].norm() <= in.spec.tube_radius_m ? 1.0 : 0.0;
  const std::optional<double> share = detail::time_average(in.t_s, inside, in.t_s.front());
  return share ? Metric::of(*share) : Metric();
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::time_in_tube_fraction{
    "In tube", 3, "fraction", "share of the flight with \\|d\\| within tube_radius_m", &time_in_tube, nullptr};

}  // namespace quadfault::reports
