#include "quadfault/reports/report_input.hpp"

#include <fmt/format.h>

#include <set>
#include <stdexcept>

namespace quadfault::reports {
namespace {

bool file_name_safe(const std::string& id) {
  if (id.empty() || id.front() == '.') return false;
  return id.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.=~-") == std::string::npos;
}

}  // namespace

void validate(const ScenarioReportInput& scenario) {
  if (!file_name_safe(scenario.id))
    throw std::invalid_argument(fmt::format("scenario id '{}': must match [A-Za-z0-9_.=~-]+ and not start with '.'", scenario.id));
  try {
    scenario.spec.validate_resolved();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("scenario '{}': {}", scenario.id, e.what()));
  }
  std::set<std::string> controllers;
  for (const ControllerRun& run : scenario.runs) {
    if (run.controller.empty()) throw std::invalid_argument(fmt::format("scenario '{}': a run has an empty controller name", scenario.id));
    if (!controllers.insert(run.controller).second)
      throw std::invalid_argument(fmt::format("scenario '{}': controller '{}' is run twice", scenario.id, run.controller));
  }
  for (const PaperClaim& claim : scenario.claims) {
    if (claim.within_s && !claim.inside_band)
      throw std::invalid_argument(fmt::format("scenario '{}': claim for '{}' has within_s but inside_band = false",
                                              scenario.id, claim.controller));
  }
}

void validate_catalog(const std::vector<ScenarioReportInput>& scenarios) {
  std::set<std::string> ids;
  for (const ScenarioReportInput& scenario : scenarios) {
    validate(scenario);
    if (!ids.insert(scenario.id).second) throw std::invalid_argument(fmt::format("scenario id '{}' appears twice", scenario.id));
  }
}

}  // namespace quadfault::reports
