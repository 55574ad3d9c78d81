// resolve_metric, resolve_tracking and first_fault_onset (scenario.hpp): what a cell's judging needs from its
// reference and faults.
#include <algorithm>
#include <variant>

#include "quadfault/faults/scenario.hpp"

namespace quadfault::faults {

namespace {

struct StepOnAxis {
  double time_s = 0.0, initial = 0.0, target = 0.0;
};

StepOnAxis step_of(const ReferenceSpec& ref, int axis) {
  const auto i = static_cast<Eigen::Index>(axis);
  return std::visit(
      [i](const auto& r) -> StepOnAxis {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, StepReferenceSpec>) return {r.time_s, r.start_W_m[i], r.target_W_m[i]};
        else if constexpr (std::is_same_v<T, RampReferenceSpec>) return {r.start_s, r.start_W_m[i], r.target_W_m[i]};
        else if constexpr (std::is_same_v<T, VelocityReferenceSpec>) return {r.start_s, 0.0, r.velocity_W_mps[i]};
        else if constexpr (std::is_same_v<T, HoldReferenceSpec>) return {0.0, r.position_W_m[i], r.position_W_m[i]};
        else return {r.start_s, 0.0, 0.0};  // a trajectory: no step (tracking metrics judge it)
      },
      ref);
}

}  // namespace

std::optional<double> first_fault_onset(const Scenario& s, double after_s) {
  std::optional<double> onset;
  for (const auto& fault : s.faults) {
    const double t = std::visit([](const auto& f) { return f.schedule.onset_s; }, fault);
    if (t > after_s) onset = onset ? std::min(*onset, t) : t;
  }
  return onset;
}

MetricSpec resolve_metric(const Scenario& s) {
  MetricSpec spec = s.metric;
  const StepOnAxis step = step_of(s.reference, spec.axis);
  spec.step_time_s = step.time_s;
  spec.target = step.target;
  // The step's size is the file's (a hold, or a study that judges against a stated step); its
  // direction is the reference's (fig14 ramps from x = 0.6 m down to -0.25 m: a step of -0.85 m,
  // not +0.85 m from -1.1 m).
  const double direction = step.target < step.initial ? -1.0 : 1.0;
  spec.initial = step.target - direction * spec.step_size();
  // Recovery counts from the disturbance: settle_from_s when it comes after the step (a fault
  // present from the start is part of the plant, not an event), else the first onset after the step.
  if (spec.settle_from_s && *spec.settle_from_s > step.time_s) spec.fault_onset_s = spec.settle_from_s;
  else spec.fault_onset_s = first_fault_onset(s, step.time_s);
  return spec;
}

TrackingSpec resolve_tracking(const Scenario& s) {
  TrackingSpec spec = s.tracking.value_or(TrackingSpec{});
  if (!s.tracking && !is_trajectory(s.reference)) {
    spec.window_from_s = s.metric.window_from_s;  // a step study's vibration: its SSE window
    spec.window_to_s = s.metric.window_to_s;
  }
  spec.fault_onset_s = first_fault_onset(s);
  return spec;
}

}  // namespace quadfault::faults
