#include "quadfault/reports/detail/report_tables.hpp"

#include <fmt/format.h>

#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/detail/number_format.hpp"

namespace quadfault::reports {
namespace {

const std::vector<std::string_view> kSummaryKeys = summary_metric_keys();

/// The paper's figures about one controller in one scenario, joined with "; ".
std::string paper_figures(const ScenarioComparison& scenario, const std::string& controller, std::string_view none) {
  std::string out;
  for (const ClaimComparison& c : scenario.claims) {
    if (c.claim.controller != controller) continue;
    if (!out.empty()) out += "; ";
    out += c.claim.paper_figure;
  }
  return out.empty() ? std::string(none) : out;
}

std::string optional_number(const std::optional<double>& value, int decimals, std::string_view none) {
  return value ? format_fixed(*value, decimals) : std::string(none);
}

std::string human_verdict(Verdict verdict) {
  switch (verdict) {
    case Verdict::reproduced: return "yes";
    case Verdict::not_reproduced: return "no";
    case Verdict::not_run: return "not run";
  }
  return "?";
}

std::string human_row_verdict(RowVerdict verdict) {
  switch (verdict) {
    case RowVerdict::reproduced: return "yes";
    case RowVerdict::not_reproduced: return "no";
    case RowVerdict::no_claim: return "-";
  }
  return "?";
}

template <class Cells>
std::vector<std::string> joined(std::vector<std::string> front, const Cells& back) {
  front.insert(front.end(), back.begin(), back.end());
  return front;
}

}  // namespace

std::string_view to_string(RowVerdict verdict) noexcept {
  switch (verdict) {
    case RowVerdict::reproduced: return "reproduced";
    case RowVerdict::not_reproduced: return "not_reproduced";
    case RowVerdict::no_claim: return "no_claim";
  }
  return "unknown";
}

RowVerdict row_verdict(const ScenarioComparison& scenario, const std::string& controller) {
  RowVerdict out = RowVerdict::no_claim;
  for (const ClaimComparison& c : scenario.claims) {
    if (c.claim.controller != controller || c.verdict.verdict == Verdict::not_run) continue;
    if (c.verdict.verdict == Verdict::not_reproduced) return RowVerdict::not_reproduced;
    out = RowVerdict::reproduced;
  }
  return out;
}

std::string claim_text(const PaperClaim& claim, const faults::MetricSpec& spec) {
  const std::string band = format_fixed(spec.band_pct, 2);
  if (!claim.inside_band) return fmt::format("outside {} % band", band);
  std::string text = fmt::format("inside {} % band", band);
  if (claim.within_s) text += fmt::format(" within {} s", format_fixed(*claim.within_s, 2));
  if (!claim.less_vibration_than.empty()) text += ", less vibration than " + claim.less_vibration_than;
  return text;
}

Table summary_markdown_table(const std::vector<ScenarioComparison>& scenarios) {
  Table t;
  t.header = joined({"Scenario", "Controller", "Outcome"}, markdown_headers(kSummaryKeys));
  t.header.insert(t.header.end(), {"Paper", "Reproduced"});
  for (const ScenarioComparison& s : scenarios) {
    for (const RunComparison& r : s.runs) {
      std::vector<std::string> row =
          joined({s.id, r.controller, std::string(plant::to_string(r.metrics.outcome))}, markdown_cells(r.metrics, kSummaryKeys));
      row.push_back(paper_figures(s, r.controller, "-"));
      row.push_back(human_row_verdict(row_verdict(s, r.controller)));
      t.add_row(std::move(row));
    }
  }
  return t;
}

Table summary_csv_table(const std::vector<ScenarioComparison>& scenarios) {
  const std::vector<std::string_view> keys = all_metric_keys();
  Table t;
  t.header = joined({"scenario_id", "controller", "outcome"}, csv_headers(keys));
  t.header.insert(t.header.end(), {"paper_figure", "verdict"});
  for (const ScenarioComparison& s : scenarios) {
    for (const RunComparison& r : s.runs) {
      std::vector<std::string> row =
          joined({s.id, r.controller, std::string(plant::to_string(r.metrics.outcome))}, csv_cells(r.metrics, keys));
      row.push_back(paper_figures(s, r.controller, ""));
      row.emplace_back(to_string(row_verdict(s, r.controller)));
      t.add_row(std::move(row));
    }
  }
  return t;
}

Table claims_markdown_table(const std::vector<ScenarioComparison>& scenarios) {
  Table t;
  t.header = {"Scenario", "Controller", "Paper", "Paper SSE (%)", "Claim", "Our SSE (%)", "Our recovery (s)", "Reproduced", "Why"};
  const MetricColumn& sse = metric_column("sse_abs_pct");
  const MetricColumn& recovery = metric_column("recovery_time_s");
  for (const ScenarioComparison& s : scenarios) {
    for (const ClaimComparison& c : s.claims) {
      const RunComparison* run = s.find_run(c.claim.controller);
      t.add_row({s.id, c.claim.controller, c.claim.paper_figure, optional_number(c.claim.paper_sse_pct, 1, "-"),
                 claim_text(c.claim, s.spec), run ? markdown_cell(run->metrics.sse_abs_pct, sse.definition->decimals) : "-",
                 run ? markdown_cell(run->metrics.recovery_time_s, recovery.definition->decimals) : "-", human_verdict(c.verdict.verdict),
                 c.verdict.reason});
    }
  }
  return t;
}

Table claims_csv_table(const std::vector<ScenarioComparison>& scenarios) {
  Table t;
  t.header = {"scenario_id", "controller", "paper_figure", "paper_sse_pct", "claim_inside_band", "claim_within_s",
              "claim_less_vibration_than", "our_sse_pct", "our_recovery_time_s", "verdict", "reason"};
  for (const ScenarioComparison& s : scenarios) {
    for (const ClaimComparison& c : s.claims) {
      const RunComparison* run = s.find_run(c.claim.controller);
      t.add_row({s.id, c.claim.controller, c.claim.paper_figure, optional_number(c.claim.paper_sse_pct, kMachineDecimals, ""),
                 c.claim.inside_band ? "true" : "false", optional_number(c.claim.within_s, kMachineDecimals, ""),
                 c.claim.less_vibration_than, run ? csv_value(run->metrics.sse_abs_pct) : "", run ? csv_value(run->metrics.recovery_time_s) : "",
                 std::string(to_string(c.verdict.verdict)), c.verdict.reason});
    }
  }
  return t;
}

Table scenario_metrics_markdown_table(const ScenarioComparison& scenario) {
  const std::vector<std::string_view> keys = metric_keys_for(scenario.spec.quantity());
  Table t;
  t.header = joined({"Controller", "Outcome"}, markdown_headers(keys));
  t.header.emplace_back("Message");
  for (const RunComparison& r : scenario.runs) {
    std::vector<std::string> row = joined({r.controller, std::string(plant::to_string(r.metrics.outcome))}, markdown_cells(r.metrics, keys));
    row.push_back(r.metrics.message.empty() ? "-" : r.metrics.message);
    t.add_row(std::move(row));
  }
  return t;
}

}  // namespace quadfault::reports
