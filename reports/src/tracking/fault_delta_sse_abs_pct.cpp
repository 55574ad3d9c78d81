// Fault-induced steady-state error (% of |step|): the step metric sse_abs_pct of the flight minus
// that of its fault-free pair (step studies).
#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric fault_delta_sse_abs(const detail::PairInput& in) {
  return detail::difference(in.faulty_step.sse_abs_pct, in.fault_free_step.sse_abs_pct);
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::fault_delta_sse_abs_pct{
    "Fault dSSE (%)", 2, "% of \\|step\\|", "sse_abs_pct minus that of the fault-free pair (step studies)", nullptr,
    &fault_delta_sse_abs};

}  // namespace quadfault::reports
