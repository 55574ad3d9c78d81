#pragma once
// The tables of a comparison report (see SCHEMA.md for the CSV columns). Each returns a Table for
// to_markdown / to_csv, so the CLI can print the summary and the matrix runner can reuse them.
// Internal (detail/): write_report and the matrix's outputs.
#include <string>
#include <vector>

#include "quadfault/reports/comparison.hpp"
#include "quadfault/reports/table.hpp"

namespace quadfault::reports {

/// The row verdict of one controller in one scenario: every claim about it reproduced, some not, or
/// no claim (claims whose controller was not run do not count here).
enum class RowVerdict { reproduced, not_reproduced, no_claim };
[[nodiscard]] std::string_view to_string(RowVerdict verdict) noexcept;
[[nodiscard]] RowVerdict row_verdict(const ScenarioComparison& scenario, const std::string& controller);

/// Summary for people, one row per scenario and controller: Scenario | Controller | Outcome |
/// Settling (s) | Recovery (s) | SSE (%) | Overshoot (%) | Peak dev. (%) | Paper | Reproduced.
[[nodiscard]] Table summary_markdown_table(const std::vector<ScenarioComparison>& scenarios);
/// The same rows for machines, with every metric (value and status columns).
[[nodiscard]] Table summary_csv_table(const std::vector<ScenarioComparison>& scenarios);

/// One row per claim: Scenario | Controller | Paper | Paper SSE (%) | Claim | Our SSE (%) |
/// Our recovery (s) | Reproduced | Why.
[[nodiscard]] Table claims_markdown_table(const std::vector<ScenarioComparison>& scenarios);
[[nodiscard]] Table claims_csv_table(const std::vector<ScenarioComparison>& scenarios);

/// Every metric of one scenario, one row per controller, with the outcome and the flight's message.
[[nodiscard]] Table scenario_metrics_markdown_table(const ScenarioComparison& scenario);

/// The claim in words: "inside 2.00 % band", "inside 2.00 % band within 3.00 s", "outside 2.00 % band".
[[nodiscard]] std::string claim_text(const PaperClaim& claim, const faults::MetricSpec& spec);

}  // namespace quadfault::reports
