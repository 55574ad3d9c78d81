#pragma once
// The numbers of a comparison report, before any formatting: per scenario, each controller's
// metrics and each paper claim's verdict.
#include <optional>
#include <string>
#include <vector>

#include "quadfault/reports/claims.hpp"
#include "quadfault/reports/metrics.hpp"
#include "quadfault/reports/report_input.hpp"

namespace quadfault::reports {

struct RunComparison {
  std::string controller;
  FlightMetrics metrics;
};

struct ClaimComparison {
  PaperClaim claim;
  ClaimVerdict verdict;
};

struct ScenarioComparison {
  std::string id;
  std::string title;
  faults::MetricSpec spec;
  std::vector<RunComparison> runs;      ///< in the input's run order
  std::vector<ClaimComparison> claims;  ///< in the input's claim order

  /// The run of `controller`, if it was flown.
  [[nodiscard]] const RunComparison* find_run(const std::string& controller) const noexcept;
};

/// Validates the scenario (see validate()), computes every run's metrics and judges every claim.
[[nodiscard]] ScenarioComparison compare(const ScenarioReportInput& scenario);

/// Claims reproduced / judged (claims whose controller was not run are not counted as judged).
struct ClaimTally {
  int reproduced = 0;
  int judged = 0;
  int not_run = 0;
};
[[nodiscard]] ClaimTally tally(const std::vector<ScenarioComparison>& scenarios);

}  // namespace quadfault::reports
