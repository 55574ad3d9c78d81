// Steady-state error (% of |S|): the time average of |e| over the final window (the scenario's
// window, slid back to end at t_end when the flight ends early, never before the step; trapezoid
// rule on the samples, the window's start interpolated), divided by |S|, times 100. not_applicable
// if the window is empty.
#include <algorithm>
#include <cmath>
#include <vector>

#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric sse_abs(const detail::MetricInput& in) {
  std::vector<double> abs_e(in.series.e.size());
  std::transform(in.series.e.begin(), in.series.e.end(), abs_e.begin(), [](double e) { return std::abs(e); });
  const std::optional<double> mean_abs = detail::final_window_average(in, abs_e);
  if (!mean_abs) return Metric();
  return Metric::of(*mean_abs / std::abs(in.spec.step()) * 100.0);
}

}  // namespace

constinit const MetricDefinition metric_definitions::sse_abs_pct{
    "SSE (%)", 2, "% of \\|step\\|", "time average of \\|y - target\\| over the final window", true, std::nullopt,
    MetricDefinition::Source::trace, &sse_abs};

}  // namespace quadfault::reports
