// Max path error (m): the largest distance from a sample's position to the reference's path (as
// mean_path_error_m; sample maximum).
#include <algorithm>

#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric max_path_error(const detail::TrackingInput& in) {
  return Metric::of(*std::max_element(in.path_error_m.begin(), in.path_error_m.end()));
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::max_path_error_m{
    "Max path err. (m)", 4, "m", "largest distance of a sample to the reference's path", &max_path_error, nullptr};

}  // namespace quadfault::reports
