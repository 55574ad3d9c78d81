#include "quadfault/reports/comparison.hpp"

namespace quadfault::reports {

const RunComparison* ScenarioComparison::find_run(const std::string& controller) const noexcept {
  for (const RunComparison& run : runs) {
    if (run.controller == controller) return &run;
  }
  return nullptr;
}

ScenarioComparison compare(const ScenarioReportInput& scenario) {
  validate(scenario);
  ScenarioComparison out{.id = scenario.id, .title = scenario.title, .spec = scenario.spec, .runs = {}, .claims = {}};
  for (const ControllerRun& run : scenario.runs)
    out.runs.push_back({run.controller, run.judged ? *run.judged : compute_metrics(run.flight, scenario.spec)});
  for (const PaperClaim& claim : scenario.claims) {
    const RunComparison* run = out.find_run(claim.controller);
    const RunComparison* rival = claim.less_vibration_than.empty() ? nullptr : out.find_run(claim.less_vibration_than);
    ClaimVerdict verdict = run ? judge_claim(claim, run->metrics, scenario.spec, rival ? &rival->metrics : nullptr)
                               : ClaimVerdict{Verdict::not_run, "controller not run in this scenario"};
    out.claims.push_back({claim, std::move(verdict)});
  }
  return out;
}

ClaimTally tally(const std::vector<ScenarioComparison>& scenarios) {
  ClaimTally t;
  for (const ScenarioComparison& s : scenarios) {
    for (const ClaimComparison& c : s.claims) {
      if (c.verdict.verdict == Verdict::not_run) {
        ++t.not_run;
        continue;
      }
      ++t.judged;
      if (c.verdict.verdict == Verdict::reproduced) ++t.reproduced;
    }
  }
  return t;
}

}  // namespace quadfault::reports
