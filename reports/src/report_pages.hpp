#pragma once
// The Markdown pages of a report (internal to quadfault_reports).
#include <string>
#include <vector>

#include "quadfault/reports/comparison.hpp"
#include "quadfault/reports/detail/report_json.hpp"

namespace quadfault::reports::detail {

struct IndexInputs {
  const std::string& title;
  const std::vector<ScenarioComparison>& scenarios;
  const std::string& plot_note;  ///< empty when every plot was drawn
};

[[nodiscard]] std::string index_page(const IndexInputs& in);
[[nodiscard]] std::string scenario_page(const ScenarioComparison& scenario, const ScenarioFiles& files);

}  // namespace quadfault::reports::detail
