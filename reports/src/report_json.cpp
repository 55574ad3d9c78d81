#include "quadfault/reports/detail/report_json.hpp"

#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/detail/number_format.hpp"
#include "quadfault/reports/detail/report_tables.hpp"

namespace quadfault::reports {
namespace {

using Json = nlohmann::ordered_json;

Json number(double v) { return Json(round_for_machines(v)); }
Json optional_number(const std::optional<double>& v) { return v ? number(*v) : Json(); }

}  // namespace

Json spec_json(const faults::MetricSpec& spec) {
  Json j;
  j["axis"] = faults::axis_name(spec.axis);
  j["step_time_s"] = number(spec.step_time_s);
  // initial, target, step and band are in `unit`: m, or m/s for a velocity study (issue 14: no
  // velocity in a key named _m).
  j["unit"] = spec.unit();
  j["initial"] = number(spec.initial);
  j["target"] = number(spec.target);
  j["step"] = number(spec.step());
  j["band_pct"] = number(spec.band_pct);
  j["band"] = number(spec.band());
  j["final_window_s"] = number(spec.window_length_s());
  j["fault_onset_s"] = optional_number(spec.fault_onset_s);
  // Only for velocity: version-1 files written before the key existed have none, so a reader takes
  // a missing key as "position" in any case (reports/SCHEMA.md).
  if (spec.quantity() != faults::MeasuredQuantity::position) j["quantity"] = to_string(spec.quantity());
  j["window_end_s"] = number(spec.window_to_s);
  return j;
}

Json scenario_json(const ScenarioComparison& scenario, const ScenarioFiles& files) {
  Json runs = Json::array();
  for (const RunComparison& r : scenario.runs) {
    Json run;
    run["controller"] = r.controller;
    run["outcome"] = plant::to_string(r.metrics.outcome);
    run["message"] = r.metrics.message;
    run["end_time_s"] = number(r.metrics.end_time_s);
    run["sample_count"] = r.metrics.sample_count;
    run["metrics"] = metrics_json(r.metrics);
    run["verdict"] = to_string(row_verdict(scenario, r.controller));
    runs.push_back(std::move(run));
  }
  Json claims = Json::array();
  for (const ClaimComparison& c : scenario.claims) {
    Json claim;
    claim["controller"] = c.claim.controller;
    claim["paper_figure"] = c.claim.paper_figure;
    claim["paper_sse_pct"] = optional_number(c.claim.paper_sse_pct);
    claim["inside_band"] = c.claim.inside_band;
    claim["within_s"] = optional_number(c.claim.within_s);
    if (!c.claim.less_vibration_than.empty()) claim["less_vibration_than"] = c.claim.less_vibration_than;
    claim["verdict"] = to_string(c.verdict.verdict);
    claim["reason"] = c.verdict.reason;
    claims.push_back(std::move(claim));
  }
  Json j;
  j["id"] = scenario.id;
  j["title"] = scenario.title;
  j["spec"] = spec_json(scenario.spec);
  j["runs"] = std::move(runs);
  j["claims"] = std::move(claims);
  j["files"] = {{"page", files.page}, {"images", files.images}, {"notes", files.notes}};
  return j;
}

Json report_json(const std::string& title, const std::vector<ScenarioComparison>& scenarios,
                 const std::vector<ScenarioFiles>& files, bool plots_drawn, const std::string& plot_note) {
  const ClaimTally t = tally(scenarios);
  Json j;
  j["schema"] = "quadfault.report";
  j["schema_version"] = kReportSchemaVersion;
  j["title"] = title;
  j["plots"] = {{"drawn", plots_drawn}, {"note", plot_note}};
  j["claims"] = {{"reproduced", t.reproduced}, {"judged", t.judged}, {"not_run", t.not_run}};
  Json list = Json::array();
  for (std::size_t i = 0; i < scenarios.size(); ++i) list.push_back(scenario_json(scenarios[i], files.at(i)));
  j["scenarios"] = std::move(list);
  return j;
}

}  // namespace quadfault::reports
