#include "quadfault/matrix/flight_judge.hpp"

#include <algorithm>
#include <variant>

#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/matrix/cell_runner.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::matrix {

namespace {

/// A trajectory's flight has no step: every step metric is not applicable (aborted when the flight is).
reports::FlightMetrics no_step_metrics(const plant::FlightResult& flight) {
  reports::FlightMetrics m;
  m.outcome = flight.outcome;
  m.message = flight.message;
  m.end_time_s = flight.trace.empty() ? 0.0 : flight.trace.back().t_s;
  m.sample_count = static_cast<int>(flight.trace.size());
  if (flight.outcome != plant::FlightOutcome::completed)
    for (const auto& column : reports::kMetricColumns)
      m.*column.member = reports::Metric::missing(reports::MetricStatus::flight_aborted);
  return m;
}

plant::FlightResult fly_one(const faults::Scenario& scenario, const std::string& base, const core::GainSet& gains,
                            plant::PlantKind kind) {
  plant::FlightModel config = faults::make_flight_model(scenario);
  config.plant = kind;
  auto controller = core::make_controller(base, gains, config.vehicle);
  return plant::fly(config, *controller.position, *controller.attitude);
}

reports::FlightMetrics step_metrics(const faults::Scenario& judged_as, const plant::FlightResult& flight) {
  reports::FlightMetrics m = faults::is_trajectory(judged_as.reference)
                                 ? no_step_metrics(flight)
                                 : reports::compute_metrics(flight, faults::resolve_metric(judged_as));
  // The time to impact counts from the first fault's onset, also one before the step.
  reports::measure_impact(flight, faults::first_fault_onset(judged_as), m);
  return m;
}

}  // namespace

bool judged_by_tracking(const faults::Scenario& scenario) noexcept {
  return faults::is_trajectory(scenario.reference) || scenario.tracking.has_value();
}

faults::Scenario without_faults(const faults::Scenario& scenario) {
  faults::Scenario clean = scenario;
  clean.faults.clear();
  return clean;
}

Judgement judge(const faults::Scenario& scenario, const plant::FlightResult& flight,
                const plant::FlightResult* fault_free) {
  Judgement out;
  out.step = step_metrics(scenario, flight);
  if (!fault_free && !judged_by_tracking(scenario)) return out;
  const faults::TrackingSpec spec = faults::resolve_tracking(scenario);
  out.tracking = reports::compute_tracking_metrics(flight, spec);
  if (!fault_free) return out;
  // The fault-free flight is judged exactly as the faulty one (same windows, same onset).
  const reports::FlightMetrics free_step = step_metrics(scenario, *fault_free);
  const reports::TrackingMetrics free_tracking = reports::compute_tracking_metrics(*fault_free, spec);
  reports::add_fault_effect(*out.tracking, flight, out.step, free_tracking, *fault_free, free_step, spec.fault_onset_s);
  return out;
}

JudgedFlight fly_and_judge(const faults::Scenario& scenario, const std::string& controller_base,
                           const core::GainSet& gains, bool paired, plant::PlantKind plant) {
  JudgedFlight out;
  out.flight = fly_one(scenario, controller_base, gains, plant);
  if (paired) out.fault_free = fly_one(without_faults(scenario), controller_base, gains, plant);
  Judgement j = judge(scenario, out.flight, out.fault_free ? &*out.fault_free : nullptr);
  out.step = std::move(j.step);
  out.tracking = std::move(j.tracking);
  return out;
}

}  // namespace quadfault::matrix
