// RMSE per world axis (m): sqrt of the time average of d_i^2 over the whole flight.
#include <vector>

#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

template <int axis>
Metric rmse_on_axis(const detail::TrackingInput& in) {
  std::vector<double> d2(in.d_m.size());
  for (std::size_t k = 0; k < d2.size(); ++k) d2[k] = in.d_m[k][axis] * in.d_m[k][axis];
  return detail::root_mean(in.t_s, d2, in.t_s.front());
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::rmse_x_m{
    "RMSE x (m)", 4, "m", "RMS of d_x over the whole flight", &rmse_on_axis<0>, nullptr};
constinit const TrackingMetricDefinition tracking_metric_definitions::rmse_y_m{
    "RMSE y (m)", 4, "m", "RMS of d_y over the whole flight", &rmse_on_axis<1>, nullptr};
constinit const TrackingMetricDefinition tracking_metric_definitions::rmse_z_m{
    "RMSE z (m)", 4, "m", "RMS of d_z over the whole flight", &rmse_on_axis<2>, nullptr};

}  // namespace quadfault::reports
