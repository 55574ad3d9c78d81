#include "report_pages.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "quadfault/reports/detail/number_format.hpp"
#include "quadfault/reports/detail/report_tables.hpp"

namespace quadfault::reports::detail {
namespace {

constexpr std::string_view kColumnGuide =
    "Settling: from the reference step until the response enters the band and stays there up to the fault onset "
    "(or the end). Recovery: the same from the fault onset to the end of the flight. SSE: mean |error| over the "
    "final window, in % of the step. Overshoot: largest excursion past the target before the fault, in % of the "
    "step. Peak dev.: largest |position - reference| after the fault, in % of the step. \"never settled\": outside "
    "the band at the end of the window; \"aborted\": the flight diverged or its controller failed; \"n/a\": the "
    "scenario has no such event. Reproduced: every paper claim about the row holds in our run.\n";

constexpr std::string_view kVelocityGuide =
    "In a speed-control scenario (its page says \"measured: velocity\") every metric is measured on the velocity "
    "against the velocity step instead of the position against its reference.\n";

bool any_velocity(const std::vector<ScenarioComparison>& scenarios) {
  return std::any_of(scenarios.begin(), scenarios.end(),
                     [](const ScenarioComparison& s) { return s.spec.quantity() == faults::MeasuredQuantity::velocity; });
}

std::string settings_table(const faults::MetricSpec& spec) {
  Table t;
  t.header = {"Setting", "Value"};
  const std::string_view unit = spec.unit();
  t.add_row({"axis", std::string(faults::axis_name(spec.axis))});
  if (spec.quantity() == faults::MeasuredQuantity::velocity)
    t.add_row({"measured", "velocity (vel_mps) against the velocity step (the trace records no reference velocity)"});
  t.add_row({"step", fmt::format("{} {} -> {} {} at {} s", format_fixed(spec.initial, 3), unit, format_fixed(spec.target, 3),
                                 unit, format_fixed(spec.step_time_s, 2))});
  t.add_row({"band", fmt::format("+-{} % of the step = +-{} {}", format_fixed(spec.band_pct, 1), format_fixed(spec.band(), 4), unit)});
  t.add_row({"final window (SSE)", fmt::format("{} s ending at {} s", format_fixed(spec.window_length_s(), 2),
                                                format_fixed(spec.window_to_s, 2))});
  t.add_row({"fault onset", spec.fault_onset_s ? fmt::format("{} s", format_fixed(*spec.fault_onset_s, 2)) : "none"});
  return to_markdown(t);
}

}  // namespace

std::string index_page(const IndexInputs& in) {
  const ClaimTally t = tally(in.scenarios);
  std::size_t runs = 0;
  for (const ScenarioComparison& s : in.scenarios) runs += s.runs.size();
  std::string out = fmt::format("# {}\n\n", in.title);
  out += fmt::format("Scenarios: {}; controller runs: {}. Paper claims reproduced: {} of {} judged ({} not run).\n\n",
                     in.scenarios.size(), runs, t.reproduced, t.judged, t.not_run);
  out += in.plot_note.empty() ? "Plots: drawn with gnuplot, linked from each scenario page.\n\n"
                              : fmt::format("**Plots are missing:** {}\n\n", in.plot_note);
  out += "## Summary\n\n" + to_markdown(summary_markdown_table(in.scenarios)) + "\n" + std::string(kColumnGuide);
  if (any_velocity(in.scenarios)) out.append("\n").append(kVelocityGuide);
  out += "\n## Paper claims\n\n" + to_markdown(claims_markdown_table(in.scenarios));
  out += "\n## Scenarios\n\n";
  for (const ScenarioComparison& s : in.scenarios) out += fmt::format("- [{}](scenarios/{}.md): {}\n", s.id, s.id, s.title);
  out += fmt::format(
      "\n## Files\n\n"
      "- [summary.md](summary.md): the summary table alone\n"
      "- [summary.csv](summary.csv): one row per scenario and controller, every metric with its status\n"
      "- [claims.csv](claims.csv): one row per paper claim with its verdict\n"
      "- [report.json](report.json): everything, schema `quadfault.report` version {} (reports/SCHEMA.md in the "
      "quadfault sources)\n",
      kReportSchemaVersion);
  return out;
}

std::string scenario_page(const ScenarioComparison& scenario, const ScenarioFiles& files) {
  std::string out = fmt::format("# {}: {}\n\n[Back to the index](../index.md)\n\n", scenario.id, scenario.title);
  out += settings_table(scenario.spec);
  out += "\n## Metrics\n\n" + to_markdown(scenario_metrics_markdown_table(scenario));
  out += "\n## Paper claims\n\n";
  out += scenario.claims.empty() ? "The paper makes no claim about this scenario.\n"
                                 : to_markdown(claims_markdown_table({scenario}));
  out += "\n## Plots\n\n";
  for (const std::string& image : files.images) {
    if (image.ends_with(".png")) {
      const std::string svg = image.substr(0, image.size() - 4) + ".svg";
      out += fmt::format("![{}](../{}) ([SVG](../{}))\n\n", image, image, svg);
    }
  }
  for (const std::string& note : files.notes) out += fmt::format("- {}\n", note);
  return out;
}

}  // namespace quadfault::reports::detail
