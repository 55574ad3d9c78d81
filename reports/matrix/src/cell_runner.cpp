#include "quadfault/matrix/cell_runner.hpp"

#include <algorithm>
#include <exception>
#include <variant>

#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/matrix/flight_judge.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::matrix {

namespace {

/// The first fault onset after after_s (every FaultSpec alternative has a schedule).
std::optional<double> first_fault_onset_after(const faults::Scenario& s, double after_s) {
  std::optional<double> onset;
  for (const auto& fault : s.faults) {
    const double t = std::visit([](const auto& f) { return f.schedule.onset_s; }, fault);
    if (t > after_s) onset = onset ? std::min(*onset, t) : t;
  }
  return onset;
}

struct StepOnAxis {
  double time_s = 0.0, initial = 0.0, target = 0.0;
};

StepOnAxis step_of(const faults::ReferenceSpec& ref, int axis) {
  const auto i = static_cast<Eigen::Index>(axis);
  return std::visit(
      [i](const auto& r) -> StepOnAxis {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, faults::StepReferenceSpec>) return {r.time_s, r.start_m[i], r.target_m[i]};
        else if constexpr (std::is_same_v<T, faults::RampReferenceSpec>) return {r.start_s, r.start_m[i], r.target_m[i]};
        else if constexpr (std::is_same_v<T, faults::VelocityReferenceSpec>) return {r.start_s, 0.0, r.velocity_mps[i]};
        else if constexpr (std::is_same_v<T, faults::HoldReferenceSpec>) return {0.0, r.position_m[i], r.position_m[i]};
        else return {r.start_s, 0.0, 0.0};  // a trajectory: no step (tracking metrics judge it)
      },
      ref);
}

/// A cell that threw: outcome "error", every metric flight_aborted.
void fail(CellResult& result, const std::string& message) {
  result.outcome = "error";
  result.message = message;
  result.metrics = reports::FlightMetrics{};
  result.metrics.outcome = plant::FlightOutcome::controller_failed;
  result.metrics.message = message;
  for (const auto& column : reports::kMetricColumns)
    result.metrics.*column.member = reports::Metric::missing(reports::MetricStatus::flight_aborted);
}

}  // namespace

reports::MetricSpec report_metric_spec(const faults::Scenario& scenario) {
  const faults::MetricSpec& m = scenario.metric;
  const StepOnAxis step = step_of(scenario.reference, m.axis);
  reports::MetricSpec spec;
  spec.axis = m.axis;
  spec.quantity = m.judges_velocity() ? reports::MeasuredQuantity::velocity : reports::MeasuredQuantity::position;
  spec.step_time_s = step.time_s;
  spec.target = step.target;
  // The step's size is the metric's own (a hold, or a study that judges against a stated step);
  // its direction is the reference's (fig14 ramps from x = 0.6 m down to -0.25 m: a step of
  // -0.85 m, not +0.85 m from -1.1 m).
  const double direction = step.target < step.initial ? -1.0 : 1.0;
  spec.initial = step.target - direction * m.step();
  // Recovery is measured from the disturbance: the scenario's settle_from_s when it comes after the
  // step (a fault present from the start is part of the plant, not an event), else the first onset
  // after the step.
  if (m.settle_from_s && *m.settle_from_s > step.time_s) spec.fault_onset_s = m.settle_from_s;
  else spec.fault_onset_s = first_fault_onset_after(scenario, step.time_s);
  spec.band_pct = m.band_pct;
  spec.final_window_s = m.window_to_s - m.window_from_s;
  spec.window_end_s = m.window_to_s;
  return spec;
}

CellRun run_cell(const Cell& cell, const std::string& digest) noexcept {
  CellRun run;
  run.result = identity_of(cell, digest);
  try {
    JudgedFlight judged =
        fly_and_judge(cell.flown, cell.variant->base, cell.variant->resolved.value(), cell.paired, cell.plant);
    run.flight = std::move(judged.flight);
    run.result.outcome = std::string(plant::to_string(run.flight.outcome));
    run.result.message = run.flight.message;
    run.result.metrics = std::move(judged.step);
    run.result.tracking = std::move(judged.tracking);
  } catch (const std::exception& e) {
    fail(run.result, e.what());
  } catch (...) {
    fail(run.result, "unknown exception");
  }
  return run;
}

}  // namespace quadfault::matrix
