#include "tracking_input.hpp"

#include <algorithm>
#include <cmath>

#include "../series.hpp"

namespace quadfault::reports::detail {
namespace {

using core::Vec3;

/// Distance from p to the segment [a, b].
double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

/// The reference polyline with consecutive repeats (holds) dropped.
std::vector<Vec3> path_of(const std::vector<plant::TraceSample>& trace) {
  std::vector<Vec3> path;
  for (const auto& s : trace)
    if (path.empty() || s.ref_pos_W_m != path.back()) path.push_back(s.ref_pos_W_m);
  return path;
}

double path_distance(const Vec3& p, const std::vector<Vec3>& path) {
  if (path.size() == 1) return (p - path.front()).norm();
  double best = INFINITY;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) best = std::min(best, segment_distance(p, path[j], path[j + 1]));
  return best;
}

}  // namespace

TrackingInput tracking_input(const plant::FlightResult& flight, const faults::TrackingSpec& spec) {
  TrackingInput in{flight, spec, {}, {}, {}, {}};
  const std::size_t n = flight.trace.size();
  in.t_s.reserve(n);
  in.d_m.reserve(n);
  in.d2_m2.reserve(n);
  in.path_error_m.reserve(n);
  const std::vector<Vec3> reference_path = path_of(flight.trace);
  for (const plant::TraceSample& s : flight.trace) {
    in.t_s.push_back(s.t_s);
    in.d_m.push_back(s.pos_W_m - s.ref_pos_W_m);
    in.d2_m2.push_back(in.d_m.back().squaredNorm());
    in.path_error_m.push_back(path_distance(s.pos_W_m, reference_path));
  }
  return in;
}

Metric root_mean(const std::vector<double>& t_s, const std::vector<double>& f, double t0_s) {
  const std::optional<double> mean = time_average(t_s, f, t0_s);
  return mean ? Metric::of(std::sqrt(std::max(0.0, *mean))) : Metric::missing(MetricStatus::not_applicable);
}

Metric difference(const Metric& a, const Metric& b) noexcept {
  if (a.status() == MetricStatus::flight_aborted || b.status() == MetricStatus::flight_aborted)
    return Metric::missing(MetricStatus::flight_aborted);
  return a.ok() && b.ok() ? Metric::of(*a.value() - *b.value()) : Metric::missing(MetricStatus::not_applicable);
}

}  // namespace quadfault::reports::detail
