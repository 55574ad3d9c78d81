#include "quadfault/matrix/cell_runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <string>
#include <variant>

#include "quadfault/core/detail/shown_text.hpp"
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

/// The cell this thread flies, for the terminate handler: an exception thrown through a noexcept
/// step (a plugin's) ends the process, and the user needs to know which cell to look at.
thread_local const Cell* cell_in_flight = nullptr;
std::terminate_handler previous_terminate = nullptr;

[[noreturn]] void name_the_cell_and_terminate() noexcept {
  if (cell_in_flight != nullptr) {
    const std::string line = "quadfault: ended while flying cell " + core::shown(cell_in_flight->id) +
                             " (an exception thrown through a noexcept step: a controller's or a fault's?)\n";
    (void)!::write(STDERR_FILENO, line.data(), line.size());
  }
  if (previous_terminate != nullptr) previous_terminate();
  std::abort();
}

/// Names the cell for the terminate handler while it flies.
class CellInFlight {
 public:
  explicit CellInFlight(const Cell& cell) noexcept {
    static const bool installed = (previous_terminate = std::set_terminate(name_the_cell_and_terminate), true);
    (void)installed;
    cell_in_flight = &cell;
  }
  ~CellInFlight() { cell_in_flight = nullptr; }
  CellInFlight(const CellInFlight&) = delete;
  CellInFlight& operator=(const CellInFlight&) = delete;
};

}  // namespace

CellRun run_cell(const Cell& cell, const std::string& digest) noexcept {
  CellRun run;
  run.result = identity_of(cell, digest);
  const CellInFlight naming(cell);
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
