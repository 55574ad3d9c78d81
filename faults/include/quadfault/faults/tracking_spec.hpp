#pragma once
// How a flight is judged as a tracking flight: one type from the scenario file to the tracking
// metrics (issue 14), like metric_spec.hpp for step studies. Its file fields are the scenario's
// `tracking:` section (required with a trajectory reference, which has no metric: section; optional
// with the others, whose flights then also carry the tracking metrics); resolve_tracking
// (scenario.hpp) adds the fault onset, and reports::compute_tracking_metrics judges with the result.
#include <optional>

#include "quadfault/faults/fields.hpp"

namespace quadfault::faults {

struct TrackingSpec {
  // From the file.
  double tube_radius_m = 0.1;           ///< the tube the time fraction is measured in, > 0
  double safety_radius_m = 1.0;         ///< leaving it (|d| > radius at a sample) is a failure, > tube
  /// Window of the vibration metric (the error about its mean); none: the whole flight.
  std::optional<double> window_from_s, window_to_s;

  // Resolved from the cell's faults by resolve_tracking, not read from the file.
  std::optional<double> fault_onset_s;  ///< the first fault's onset; none: a fault-free flight

  template <class V>
  void visit(V& v) {
    v.number("tube_radius_m", tube_radius_m, Need::required);
    v.number("safety_radius_m", safety_radius_m, Need::optional);
    v.optional_number("window_from_s", window_from_s);
    v.optional_number("window_to_s", window_to_s);
  }
  /// The file's rules for a flight of duration_s: radii > 0, safety > tube, the window inside
  /// [0, duration_s] and ordered (keys relative to the section).
  void validate(double duration_s) const;
  /// The rules the metrics need (positive radii, safety > tube, finite times). Both throw
  /// core::InvalidParameter naming the field, its value and the rule.
  void validate_resolved() const;
};

}  // namespace quadfault::faults
