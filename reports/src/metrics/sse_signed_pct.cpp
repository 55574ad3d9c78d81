// Signed steady-state error (% of S): the time average of e over the steady-state error's final
// window divided by S (not |S|), times 100: negative = short of the target, positive = beyond it.
#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric sse_signed(const detail::MetricInput& in) {
  const std::optional<double> mean_signed = detail::final_window_mean_error(in);
  if (!mean_signed) return Metric();
  return Metric::of(*mean_signed / in.spec.step() * 100.0);
}

}  // namespace

constinit const MetricDefinition metric_definitions::sse_signed_pct{
    "Signed SSE (%)", 2, "% of step",
    "time average of (y - target) / step over the final window: negative means short of the target", false,
    std::nullopt, MetricDefinition::Source::trace, &sse_signed};

}  // namespace quadfault::reports
