#pragma once
// What one cell produced, as stored in OUT/cells/<id>.json: the aggregate outputs are a pure function
// of these files, so a resumed, sharded or merged run writes the same bytes as a single one.
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "quadfault/matrix/cells.hpp"
#include "quadfault/reports/metrics.hpp"
#include "quadfault/reports/tracking_metrics.hpp"

namespace quadfault::matrix {

struct CellResult {
  std::string id, variant_id, scenario, controller;
  std::optional<std::string> parameter;
  double value = 0.0;
  std::uint64_t seed = 1;
  bool has_paper = false;
  /// plant::to_string of a FlightOutcome: "completed", "diverged", "controller_failed", "crashed", or
  /// "error" (the cell threw before, while or after flying: message says what).
  std::string outcome;
  std::string message;
  reports::FlightMetrics metrics;  ///< every metric flight_aborted unless the flight completed
  std::optional<reports::TrackingMetrics> tracking;  ///< trajectory studies and paired matrices (JSON key only then)
  std::string digest;              ///< MatrixSpec::digest of the run that wrote it
};

/// The flight outcome a stored outcome string names (FlightOutcome::error for a text the runner does
/// not write: cell_result_from_json refuses those).
[[nodiscard]] plant::FlightOutcome flight_outcome(const std::string& outcome) noexcept;

/// The result's identity fields from the cell (outcome and metrics left empty).
[[nodiscard]] CellResult identity_of(const Cell& cell, const std::string& digest);

/// Exact round trip: numbers are written with the shortest text that reads back the same double.
[[nodiscard]] nlohmann::ordered_json to_json(const CellResult& result);
/// Throws std::runtime_error naming the field on a malformed document (also an outcome the runner
/// does not write).
[[nodiscard]] CellResult cell_result_from_json(const nlohmann::json& doc);

}  // namespace quadfault::matrix
