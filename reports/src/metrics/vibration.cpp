// Vibration (m, or m/s for a velocity study): the RMS of e about its mean over the steady-state
// error's final window, sqrt of the time average of (e - ebar)^2 with ebar the time average of e
// there (trapezoid rule): how much the response moves about where it sits (the paper's "less
// vibration", Fig 14). not_applicable as sse_abs_pct.
#include <cmath>
#include <vector>

#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric vibration(const detail::MetricInput& in) {
  const std::optional<double> mean = detail::final_window_mean_error(in);
  if (!mean) return Metric();
  std::vector<double> spread2(in.series.e.size());
  for (std::size_t k = 0; k < spread2.size(); ++k) {
    const double spread = in.series.e[k] - *mean;
    spread2[k] = spread * spread;
  }
  const std::optional<double> variance = detail::final_window_average(in, spread2);
  return variance ? Metric::of(std::sqrt(*variance)) : Metric();
}

}  // namespace

constinit const MetricDefinition metric_definitions::vibration_m{
    "Vibration (m)", 4, "m", "RMS of y - target about its mean over the final window (position studies)", false,
    faults::MeasuredQuantity::position, MetricDefinition::Source::trace, &vibration};
constinit const MetricDefinition metric_definitions::vibration_mps{
    "Vibration (m/s)", 4, "m/s", "the same for a velocity study", false, faults::MeasuredQuantity::velocity,
    MetricDefinition::Source::trace, &vibration};

}  // namespace quadfault::reports
