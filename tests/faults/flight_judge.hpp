#pragma once
// Judging a flown scenario the way its metric section says, computed here from the trace (not with
// reports/, which faults/ does not depend on): the error of the judged axis against the reference
// over the steady-state window, as a percentage of the step.
#include <algorithm>
#include <cmath>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/scenario_flight.hpp"

namespace quadfault::faults::testing {

struct Judgement {
  plant::FlightOutcome outcome = plant::FlightOutcome::completed;
  double sse_pct = 0.0;        ///< |mean error| over the window, % of the step
  double max_error_percent = 0.0;  ///< max |error| over the window, % of the step
  int samples = 0;
  [[nodiscard]] bool inside_band(double band_pct) const {
    return outcome == plant::FlightOutcome::completed && samples > 0 && max_error_percent <= band_pct;
  }
};

inline Judgement judge(const Scenario& s, const plant::FlightResult& r,
                       const core::ReferenceTrajectory& reference) {
  Judgement j;
  j.outcome = r.outcome;
  double sum = 0.0;
  const int axis = s.metric.axis;
  for (const plant::TraceSample& t : r.trace) {
    if (t.t_s < s.metric.window_from_s || t.t_s > s.metric.window_to_s) continue;
    const double error = (s.metric.quantity() == faults::MeasuredQuantity::velocity) ? t.vel_W_mps[axis] - reference.at(t.t_s).vel_W_mps[axis]
                                                    : t.pos_W_m[axis] - t.ref_pos_W_m[axis];
    const double percent = 100.0 * error / s.metric.step_size();
    sum += percent;
    j.max_error_percent = std::max(j.max_error_percent, std::abs(percent));
    ++j.samples;
  }
  j.sse_pct = j.samples > 0 ? std::abs(sum / j.samples) : 0.0;
  return j;
}

/// Flies s with the registered controller (default gains) and judges it.
inline Judgement fly_and_judge(const Scenario& s, std::string_view controller) {
  const plant::FlightModel config = make_flight_model(s);
  core::ControllerPair pair = core::make_controller(controller, core::default_gains(controller), config.vehicle);
  const plant::FlightResult r = plant::fly(config, *pair.position, *pair.attitude);
  return judge(s, r, *config.reference);
}

}  // namespace quadfault::faults::testing
