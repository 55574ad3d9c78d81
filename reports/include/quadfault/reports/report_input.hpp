#pragma once
// The input of a comparison report: scenarios, each flown by several controllers, with the paper's
// claims. The caller builds these (the CLI adapts faults::Scenario and plant::fly results).
#include <optional>
#include <string>
#include <vector>

#include "quadfault/plant/trace.hpp"
#include "quadfault/reports/claims.hpp"
#include "quadfault/reports/metrics.hpp"
#include "quadfault/faults/metric_spec.hpp"

namespace quadfault::reports {

/// One controller's flight in a scenario.
struct ControllerRun {
  std::string controller;     ///< registered name ("dob", "bs", "bs-hi"); unique within a scenario
  plant::FlightResult flight;
  /// The metrics its runner judged the flight by (a matrix cell's: results.csv's numbers, so the
  /// report says the same); compute_metrics(flight, spec) when absent.
  std::optional<FlightMetrics> judged;
};

struct ScenarioReportInput {
  std::string id;             ///< file-name safe, unique in the report: [A-Za-z0-9_.=~-]+, e.g. "fig7a-payload" or "fig7a~faults_0_.mass_kg=0.1" (matrix variants)
  std::string title;          ///< human title, e.g. "Fig 7a: 200 g payload attached at 3 s"
  faults::MetricSpec spec;
  std::vector<PaperClaim> claims;
  std::vector<ControllerRun> runs;  ///< rows appear in this order
};

/// Throws std::invalid_argument naming the scenario and the field: bad id, duplicate controller,
/// invalid spec. validate_catalog also rejects duplicate scenario ids.
void validate(const ScenarioReportInput& scenario);
void validate_catalog(const std::vector<ScenarioReportInput>& scenarios);

}  // namespace quadfault::reports
