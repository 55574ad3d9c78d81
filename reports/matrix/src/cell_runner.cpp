#include "quadfault/matrix/cell_runner.hpp"

#include <algorithm>
#include <exception>
#include <variant>

#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/matrix/flight_judge.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::matrix {

namespace {

/// A cell that threw: outcome "error", every metric flight_aborted.
void fail(CellResult& result, const std::string& message) {
  result.outcome = std::string(plant::to_string(plant::FlightOutcome::error));
  result.message = message;
  result.metrics = reports::FlightMetrics{};
  result.metrics.outcome = plant::FlightOutcome::error;
  result.metrics.message = message;
  for (const auto& column : reports::kMetricColumns)
    result.metrics.*column.member = reports::Metric::missing(reports::MetricStatus::flight_aborted);
}

}  // namespace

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
