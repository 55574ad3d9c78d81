// Vibration 3D (m): the RMS of d about its time mean over the window's samples,
// sqrt(mean |d|^2 - |mean d|^2) (both time averages over [window_from_s, window_to_s], clipped to
// the flight). not_applicable when the window holds fewer than two samples.
#include <algorithm>
#include <cmath>
#include <vector>

#include "../series.hpp"
#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric vibration_3d(const detail::TrackingInput& in) {
  const std::vector<double>& t = in.t_s;
  const double from_s = std::max(in.spec.window_from_s.value_or(t.front()), t.front());
  const double to_s = std::min(in.spec.window_to_s.value_or(t.back()), t.back());
  if (to_s <= from_s) return Metric();
  std::vector<double> tw, dw[3], dw2;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < from_s || t[k] > to_s) continue;
    tw.push_back(t[k]);
    for (int i = 0; i < 3; ++i) dw[i].push_back(in.d_m[k][i]);
    dw2.push_back(in.d_m[k].squaredNorm());
  }
  if (tw.size() < 2) return Metric();
  double mean_sq = detail::time_average(tw, dw2, tw.front()).value_or(0.0);
  for (auto& axis : dw) mean_sq -= std::pow(detail::time_average(tw, axis, tw.front()).value_or(0.0), 2);
  return Metric::of(std::sqrt(std::max(0.0, mean_sq)));
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::vibration_3d_m{
    "Vibration (m)", 4, "m", "RMS of d about its time mean over the window", &vibration_3d, nullptr};

}  // namespace quadfault::reports
