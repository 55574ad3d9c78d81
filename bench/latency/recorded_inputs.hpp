#pragma once
// Controller inputs recorded from real closed-loop flights, replayed by the latency benchmark so
// that every timed step sees the states, references and commands of a flight (not a constant input
// the branch predictor learns).
#include <filesystem>
#include <vector>

#include "quadfault/core/controller.hpp"

namespace quadfault::bench {

/// One ground-station tick: what the position step read, and what the attitude step read on the
/// same physics step (the full step replays both, the attitude step on the position step's output).
struct PositionTick {
  core::PositionMeasurement measurement;
  core::Reference reference;
  double dt_s = 0.0;
  core::AttitudeMeasurement attitude;  ///< the on-board measurement of that physics step
};

/// One on-board tick: the attitude step's measurement and the command it executed.
struct AttitudeTick {
  core::AttitudeMeasurement measurement;
  core::AttitudeCommand command;
  double dt_s = 0.0;
};

/// The inputs of one flight, in flight order.
struct RecordedFlight {
  std::vector<PositionTick> position;
  std::vector<AttitudeTick> attitude;
};

/// Flies every scenario of the catalog folder with the registered `dob` controller on the reference
/// plant and records what its steps read. Throws BadInput (tool_io.hpp) for a bad catalog (the
/// ScenarioError's message) and for a flight that does not complete (a user's catalog,
/// faults/failures: the message names the file and the scenario).
[[nodiscard]] std::vector<RecordedFlight> record_catalog(const std::filesystem::path& catalog_dir);

}  // namespace quadfault::bench
