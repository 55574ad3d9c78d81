// Settling time (s) from step_time_s, in the pre-fault window (a fault's effect is the recovery
// time's business): with j the last pre-fault post-step sample outside the band (|e_j| > B), the
// time t* in (t_j, t_{j+1}] where the linear interpolation of e crosses the band edge, minus
// step_time_s; 0 when every sample of the window is inside the band. never_settled when the last
// sample of the window is outside (the signal is not inside the band for good before the fault, or
// before the end); not_applicable when the window holds no sample.
#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric settling_time(const detail::MetricInput& in) {
  return detail::settling_from(in, in.spec.step_time_s, detail::pre_fault_samples(in).to);
}

}  // namespace

constinit const MetricDefinition metric_definitions::settling_time_s{
    "Settling (s)", 2, "s",
    "from the step until the response enters the band and stays there up to the fault onset (or the end)", true,
    std::nullopt, MetricDefinition::Source::trace, &settling_time};

}  // namespace quadfault::reports
