// RMSE (m, or m/s for a velocity study) of the tracking error d over the whole trace: sqrt of the
// time average of d^2 (trapezoid rule). not_applicable with fewer than two samples.
#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric rmse(const detail::MetricInput& in) { return detail::rms_deviation_from(in, in.series.t_s.front()); }

}  // namespace

constinit const MetricDefinition metric_definitions::rmse_m{
    "RMSE (m)", 4, "m", "RMS of y - reference over the whole flight (position studies)", false,
    faults::MeasuredQuantity::position, MetricDefinition::Source::trace, &rmse};
constinit const MetricDefinition metric_definitions::rmse_mps{
    "RMSE (m/s)", 4, "m/s", "the same for a velocity study", false, faults::MeasuredQuantity::velocity,
    MetricDefinition::Source::trace, &rmse};

}  // namespace quadfault::reports
