#pragma once
// report.json: the whole comparison for machines. Schema (version kReportSchemaVersion) in
// reports/SCHEMA.md; keys appear in a fixed order, numbers rounded by round_for_machines.
// Internal (detail/): write_report.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadfault/reports/comparison.hpp"

namespace quadfault::reports {

inline constexpr int kReportSchemaVersion = 1;

/// Files of one scenario, relative to the report directory.
struct ScenarioFiles {
  std::string page;                 ///< "scenarios/<id>.md"
  std::vector<std::string> images;  ///< "plots/<id>_response.svg", ...
  std::vector<std::string> notes;   ///< why images are missing
};

/// {"axis": "z", "step_time_s": .., "unit": "m" or "m/s", "initial": .., "target": .., "step": ..,
///  "band_pct": .., "band": .., "final_window_s": .., "fault_onset_s": number or null, then
/// "quantity": "velocity" for a spec measuring velocity (no key for position), "window_end_s": ..}:
/// the steady-state window is final_window_s long and ends at window_end_s (the file's window).
[[nodiscard]] nlohmann::ordered_json spec_json(const faults::MetricSpec& spec);

/// One scenario: id, title, spec, runs (controller, outcome, message, end_time_s, sample_count,
/// metrics, verdict), claims, files.
[[nodiscard]] nlohmann::ordered_json scenario_json(const ScenarioComparison& scenario, const ScenarioFiles& files);

/// The document: schema, schema_version, title, plots {"drawn", "note"}, claims tally, scenarios.
[[nodiscard]] nlohmann::ordered_json report_json(const std::string& title, const std::vector<ScenarioComparison>& scenarios,
                                                 const std::vector<ScenarioFiles>& files, bool plots_drawn,
                                                 const std::string& plot_note);

}  // namespace quadfault::reports
