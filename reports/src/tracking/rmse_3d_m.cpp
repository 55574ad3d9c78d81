// RMSE 3D (m): sqrt of the time average of |d|^2 over the whole flight (trapezoid rule).
#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric rmse_3d(const detail::TrackingInput& in) { return detail::root_mean(in.t_s, in.d2_m2, in.t_s.front()); }

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::rmse_3d_m{
    "RMSE 3D (m)", 4, "m", "RMS of \\|d\\| over the whole flight, d = position - reference", &rmse_3d, nullptr};

}  // namespace quadfault::reports
