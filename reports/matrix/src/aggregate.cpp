#include "quadfault/matrix/detail/tracking_outputs.hpp"
#include "quadfault/matrix/aggregate.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "quadfault/core/detail/shown_text.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/matrix/cell_runner.hpp"
#include "quadfault/matrix/detail/junit.hpp"
#include "quadfault/matrix/detail/ranking.hpp"
#include "quadfault/matrix/detail/robustness.hpp"
#include "quadfault/matrix/flight_judge.hpp"
#include "quadfault/matrix/output_lock.hpp"
#include "quadfault/matrix/runner.hpp"
#include "quadfault/reports/atomic_file.hpp"
#include "quadfault/reports/detail/gnuplot.hpp"
#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/detail/parallel_for.hpp"
#include "quadfault/reports/report.hpp"
#include "quadfault/reports/detail/report_tables.hpp"

namespace quadfault::matrix {

namespace fs = std::filesystem;

namespace {

// The fixed names under OUT (the robustness curves' files are named by their sweeps); every one is
// checked before flying (check_outputs_writable).
constexpr std::string_view kResultsCsv = "results.csv", kResultsMd = "results.md", kResultsJson = "results.json",
                           kSummaryMd = "summary.md", kSummaryCsv = "summary.csv", kClaimsMd = "claims.md",
                           kClaimsCsv = "claims.csv", kGatesMd = "gates.md", kJunitXml = "junit.xml",
                           kRankingMd = "ranking.md", kRankingCsv = "ranking.csv", kIndexMd = "index.md";
constexpr std::string_view kFixedFiles[] = {kResultsCsv, kResultsMd, kResultsJson, kSummaryMd, kSummaryCsv, kClaimsMd,
                                            kClaimsCsv,  kGatesMd,   kJunitXml,    kRankingMd, kRankingCsv, kIndexMd};
constexpr std::string_view kRobustnessDir = "robustness", kBreakingPointsMd = "breaking_points.md",
                           kBreakingPointsCsv = "breaking_points.csv", kReportDir = "report";

/// The folders the matrix writes: robustness/ for sweeps, report/ for paper studies with traces,
/// tracking/ for studies judged by tracking or a paired matrix.
struct OutputFolders {
  bool robustness = false, report = false, tracking = false;
};
OutputFolders output_folders(const MatrixSpec& spec) {
  const auto any_scenario = [&](auto&& has) { return std::any_of(spec.scenarios.begin(), spec.scenarios.end(), has); };
  return {.robustness = !spec.sweeps.empty(),
          .report = spec.store_traces && any_scenario([](const faults::Scenario& s) { return s.paper.has_value(); }),
          .tracking = spec.paired || any_scenario(judged_by_tracking)};
}

/// The matrix a file of ours names at its "matrix" key (results.json, a shard manifest); nullopt
/// for anything else (no such file, not a regular file, not one of ours).
std::optional<std::string> matrix_named_in(const fs::path& file) {
  constexpr std::uintmax_t kMaxReadBytes = 256u << 20;
  std::error_code ec;
  if (!fs::is_regular_file(fs::status(file, ec)) || fs::file_size(file, ec) > kMaxReadBytes || ec) return std::nullopt;
  const auto text = reports::read_file(file);
  if (!text) return std::nullopt;
  const auto doc = nlohmann::json::parse(*text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("matrix") || !doc["matrix"].is_string()) return std::nullopt;
  return doc["matrix"].get<std::string>();
}

}  // namespace

void check_outputs_writable(const MatrixSpec& spec, const fs::path& out_dir) {
  const OutputFolders folders = output_folders(spec);
  std::optional<std::string> reason = reports::why_any_unwritable(out_dir, kFixedFiles);
  if (!reason && folders.robustness)
    reason = reports::why_any_unwritable(out_dir / kRobustnessDir, {kBreakingPointsMd, kBreakingPointsCsv});
  if (!reason && folders.report) reason = reports::why_report_unwritable(out_dir / kReportDir);
  if (!reason && folders.tracking) reason = why_tracking_unwritable(out_dir);
  if (reason) throw OutputUnusable(fmt::format("the output folder '{}': {}", out_dir.string(), *reason));
}

void check_no_other_matrix(const MatrixSpec& spec, const fs::path& out_dir) {
  std::vector<fs::path> ours{out_dir / kResultsJson};
  std::error_code ec;
  for (fs::directory_iterator it(out_dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (const std::string name = it->path().filename().string(); name.starts_with("shard-") && name.ends_with(".json"))
      ours.push_back(it->path());
  for (const fs::path& file : ours)
    if (const auto other = matrix_named_in(file); other && *other != spec.name)
      throw OutputUnusable(fmt::format("the output folder '{}' holds the outputs of another matrix, '{}' ({}); this run "
                                       "would leave them beside those of '{}': use another folder, or remove it",
                                       out_dir.string(), core::shown(*other), file.string(), spec.name));
}

std::vector<CellResult> read_cell_results(const MatrixSpec& spec, const std::vector<Cell>& cells,
                                          const fs::path& out_dir) {
  std::vector<CellResult> results;
  std::vector<std::string> missing;
  for (const Cell& cell : cells) {
    // Every cell file and stored trace is read here, before write_outputs writes anything.
    if (auto result = read_finished_cell(spec, out_dir, cell)) results.push_back(std::move(*result));
    else missing.push_back(cell.id);
  }
  // An internal error (exit 3), not bad input: run_cells has just flown or read every cell (a
  // corrupt one is CorruptCellFile, exit 2, and a missing or outdated one is flown again) and merge
  // has checked and copied every cell, all under the folder's lock; a cell can only be missing
  // here if something outside quadfault removed it meanwhile, or through a bug.
  if (!missing.empty())
    throw std::runtime_error(fmt::format("{} of {} cells missing or from another matrix version in {}: {}{}",
                                         missing.size(), cells.size(), cells_dir(out_dir).string(),
                                         fmt::join(missing.begin(), missing.begin() + std::min<std::ptrdiff_t>(5, std::ssize(missing)), ", "),
                                         missing.size() > 5 ? ", ..." : ""));
  return results;
}

namespace {

const std::vector<std::string> kKeyColumns = {"id", "scenario", "controller", "parameter", "value", "seed", "outcome", "message"};

std::vector<std::string> key_cells(const CellResult& r) {
  return {r.id, r.scenario, r.controller, r.parameter.value_or(""), r.parameter ? faults::number_text(r.value) : "",
          std::to_string(r.seed), r.outcome, r.message};
}

reports::Table results_csv(const std::vector<CellResult>& results) {
  reports::Table t;
  t.header = kKeyColumns;
  const auto keys = reports::all_metric_keys();
  for (auto& h : reports::csv_headers(keys)) t.header.push_back(h);
  for (const CellResult& r : results) {
    auto row = key_cells(r);
    for (auto& c : reports::csv_cells(r.metrics, keys)) row.push_back(c);
    t.add_row(std::move(row));
  }
  return t;
}

reports::Table results_markdown(const std::vector<CellResult>& results) {
  const std::vector<std::string_view> keys = reports::summary_metric_keys();
  reports::Table t;
  t.header = {"Cell", "Outcome"};
  for (auto& h : reports::markdown_headers(keys)) t.header.push_back(h);
  for (const CellResult& r : results) {
    std::vector<std::string> row = {r.id, r.outcome};
    for (auto& c : reports::markdown_cells(r.metrics, keys)) row.push_back(c);
    t.add_row(std::move(row));
  }
  return t;
}

std::string results_json(const MatrixSpec& spec, const std::vector<CellResult>& results) {
  nlohmann::ordered_json doc;
  doc["schema"] = "quadfault.matrix.results/1";
  doc["matrix"] = spec.name;
  auto cells = nlohmann::ordered_json::array();
  for (const CellResult& r : results) {
    nlohmann::ordered_json c;
    const auto keys = key_cells(r);
    for (std::size_t i = 0; i < kKeyColumns.size(); ++i) c[kKeyColumns[i]] = keys[i];
    c["value"] = r.parameter ? nlohmann::ordered_json(r.value) : nlohmann::ordered_json(nullptr);
    c["seed"] = r.seed;
    c["metrics"] = reports::metrics_json(r.metrics);
    cells.push_back(std::move(c));
  }
  doc["cells"] = std::move(cells);
  return doc.dump(2) + "\n";
}

/// The paper's claims of a scenario as the reports judge them.
std::vector<reports::PaperClaim> claims_of(const faults::Scenario& s) {
  std::vector<reports::PaperClaim> claims;
  if (!s.paper) return claims;
  for (const auto& [controller, result] : s.paper->results) {
    if (!result.inside_band) continue;
    reports::PaperClaim c;
    c.controller = controller;
    c.paper_figure = result.text;
    c.paper_sse_pct = result.sse_pct;
    c.inside_band = *result.inside_band;
    c.within_s = result.within_s;
    c.less_vibration_than = result.less_vibration_than;
    claims.push_back(std::move(c));
  }
  return claims;
}

/// One comparison per variant of a paper scenario (rows: the variant's controllers, in matrix order).
std::vector<reports::ScenarioComparison> paper_comparisons(const MatrixSpec& spec, const std::vector<CellResult>& results) {
  std::map<std::string, const faults::Scenario*> by_name;
  for (const auto& s : spec.scenarios) by_name[s.name] = &s;
  std::vector<reports::ScenarioComparison> out;
  std::vector<const faults::Scenario*> scenario_of;
  std::map<std::string, std::size_t> index;
  for (const CellResult& r : results) {
    if (!r.has_paper) continue;
    const auto [it, fresh] = index.try_emplace(r.variant_id, out.size());
    if (fresh) {
      const faults::Scenario& s = *by_name.at(r.scenario);
      reports::ScenarioComparison c;
      c.id = r.variant_id;
      c.title = s.paper->figure + ": " + s.description;
      c.spec = faults::resolve_metric(s);
      out.push_back(std::move(c));
      scenario_of.push_back(&s);
    }
    out[it->second].runs.push_back({r.controller, r.metrics});
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (const reports::PaperClaim& claim : claims_of(*scenario_of[i])) {
      const reports::RunComparison* run = out[i].find_run(claim.controller);
      reports::ClaimVerdict verdict;
      const reports::RunComparison* rival =
          claim.less_vibration_than.empty() ? nullptr : out[i].find_run(claim.less_vibration_than);
      if (run) verdict = reports::judge_claim(claim, run->metrics, out[i].spec, rival ? &rival->metrics : nullptr);
      out[i].claims.push_back({claim, verdict});
    }
  }
  return out;
}

/// The comparison report with plots (reports::write_report) for the paper variants, from the
/// stored traces. Returns the index line, or a note on why there is none.
std::string paper_report(const MatrixSpec& spec, const std::vector<CellResult>& results, const fs::path& out_dir,
                         int threads) {
  if (!spec.store_traces) return "- Response plots: none (the matrix sets store_traces: false)\n";
  std::map<std::string, const faults::Scenario*> by_name;
  for (const auto& s : spec.scenarios) by_name[s.name] = &s;
  std::vector<reports::ScenarioReportInput> inputs;
  std::map<std::string, std::size_t> index;
  for (const CellResult& r : results) {
    if (!r.has_paper) continue;
    const auto [it, fresh] = index.try_emplace(r.variant_id, inputs.size());
    if (fresh) {
      const faults::Scenario& s = *by_name.at(r.scenario);
      inputs.push_back({r.variant_id, s.paper->figure + ": " + s.description, faults::resolve_metric(s), claims_of(s), {}});
    }
    inputs[it->second].runs.push_back({r.controller, read_cell_trace(out_dir, r), r.metrics});
  }
  if (inputs.empty())
    return "- Response plots: none (report/ holds the studies with a paper: section, and no scenario of this matrix has "
           "one; the traces are in cells/)\n";
  reports::ReportOptions options;
  options.output_dir = out_dir / kReportDir;
  options.title = "quadfault matrix " + spec.name + ": comparison against the paper";
  options.threads = threads;
  const reports::ReportResult report = reports::write_report(inputs, options);
  return "- [Comparison report with plots](report/index.md)" +
         (report.plots_drawn ? std::string() : " (no plots: " + report.plot_note + ")") + "\n";
}

std::string gates_markdown(const std::vector<GateResult>& gates) {
  reports::Table t;
  t.header = {"Gate", "Holds", "Checked", "What", "Failures"};
  for (const GateResult& g : gates)
    t.add_row({g.name, g.holds ? "yes" : "NO", std::to_string(g.checked), g.description,
               g.failures.empty() ? "" : fmt::format("{}", fmt::join(g.failures, "; "))});
  return reports::to_markdown(t);
}

/// The curve's SSE against severity, one gnuplot index block per controller (aborted cells left out),
/// and the plot body with the band.
std::pair<std::string, std::string> curve_plot(const MatrixSpec& spec, const RobustnessCurve& curve,
                                               const std::vector<CellResult>& results, const std::string& data_name) {
  std::string data, plots;
  int block = 0;
  for (const ControllerVariant& controller : spec.controllers) {
    data += fmt::format("# {}\n", controller.name);
    for (const CellResult& r : results)
      if (r.scenario == curve.scenario && r.controller == controller.name && r.parameter == curve.parameter &&
          r.metrics.sse_abs_pct.ok())
        data += fmt::format("{} {}\n", faults::number_text(r.value), *r.metrics.sse_abs_pct.value());
    data += "\n\n";
    plots += fmt::format("{}{} index {} using 1:2 with linespoints linewidth 2 pointtype 7 title {}", block ? ", \\\n  " : "",
                         reports::gnuplot_string(data_name), block, reports::gnuplot_string(controller.name));
    ++block;
  }
  const std::string body = fmt::format(
      "set title {}\nset grid\nset key outside right top\nset xlabel {}\nset ylabel 'steady-state error (% of step)'\n"
      "set logscale y\nplot {}, \\\n  {} with lines dashtype 2 linecolor rgb 'black' title {}\n",
      reports::gnuplot_string(curve.scenario + ": robustness to " + curve.parameter), reports::gnuplot_string(curve.parameter),
      plots, curve.band_pct, reports::gnuplot_string(fmt::format("{} % band", curve.band_pct)));
  return {data, body};
}

/// One curve's files (table, data, plot) in OUT/robustness; returns the index line's plot link.
std::string write_curve(const MatrixSpec& spec, const RobustnessCurve& curve, const std::vector<CellResult>& results,
                        const fs::path& out_dir, const std::optional<std::string>& no_gnuplot) {
  const std::string stem = file_safe(curve.scenario + "~" + curve.parameter);
  reports::write_file_atomically(out_dir / kRobustnessDir / (stem + ".csv"), reports::to_csv(curve.table));
  reports::write_file_atomically(out_dir / kRobustnessDir / (stem + ".md"),
                                 fmt::format("# {}: {} sweep\n\n", curve.scenario, curve.parameter) +
                                     reports::to_markdown(curve.table));
  if (no_gnuplot) return " (no plot: " + *no_gnuplot + ")";
  const auto [data, body] = curve_plot(spec, curve, results, stem + ".dat");
  reports::write_file_atomically(out_dir / kRobustnessDir / (stem + ".dat"), data);
  std::vector<std::string> images;
  const auto failure = reports::draw_svg_png(out_dir / kRobustnessDir, stem, body, "gnuplot", images);
  return failure ? " (no plot: " + *failure + ")" : fmt::format(" ([plot](robustness/{}.svg))", stem);
}

std::string robustness_outputs(const MatrixSpec& spec, const std::vector<CellResult>& results, const fs::path& out_dir,
                               int threads) {
  std::string index;
  const std::optional<std::string> no_gnuplot = reports::gnuplot_unavailable_reason("gnuplot", out_dir);
  reports::Table breaking;
  breaking.header = {"Scenario", "Parameter", "Controller", "Breaking point", "Why"};
  // Each curve writes files of its own (one gnuplot process per plot), on the worker pool.
  const std::vector<RobustnessCurve> curves = robustness_curves(spec, results);
  std::vector<std::string> plot_links(curves.size());
  reports::parallel_for(curves.size(), threads, [&](std::size_t i) {
    plot_links[i] = write_curve(spec, curves[i], results, out_dir, no_gnuplot);
  });
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const RobustnessCurve& curve = curves[i];
    const std::string stem = file_safe(curve.scenario + "~" + curve.parameter);
    index += fmt::format("- [{} / {}](robustness/{}.md) ([CSV](robustness/{}.csv)){}\n", curve.scenario,
                         curve.parameter, stem, stem, plot_links[i]);
    for (const BreakingPoint& bp : curve.breaking_points)
      breaking.add_row({bp.scenario, bp.parameter, bp.controller, breaking_point_text(bp), bp.why});
  }
  if (!breaking.rows.empty()) {
    const std::string md = reports::to_markdown(breaking);
    reports::write_file_atomically(out_dir / kRobustnessDir / kBreakingPointsMd, "# Breaking points\n\n" + md);
    reports::write_file_atomically(out_dir / kRobustnessDir / kBreakingPointsCsv, reports::to_csv(breaking));
    index = "- [Breaking points](robustness/breaking_points.md)\n" + index;
  }
  return index;
}

/// The traces an earlier version of the matrix stored and this one does not (its own cells' files,
/// named by their ids): the folder then holds what its index says. Folders it no longer writes
/// (report/, robustness/, tracking/) are left: they may hold a user's files too.
void remove_traces_not_stored(const MatrixSpec& spec, const std::vector<Cell>& cells, const fs::path& out_dir) {
  if (spec.store_traces) return;
  std::error_code ec;
  for (const Cell& cell : cells) fs::remove(cell_trace_path(out_dir, cell.id), ec);
}

}  // namespace

AggregateSummary write_outputs(const MatrixSpec& spec, const std::vector<Cell>& cells,
                               const std::vector<CellResult>& results, const fs::path& out_dir, int threads) {
  AggregateSummary summary;
  reports::write_file_atomically(out_dir / kResultsCsv, reports::to_csv(results_csv(results)));
  reports::write_file_atomically(out_dir / kResultsMd, "# " + spec.name + ": every cell\n\n" +
                                                             reports::to_markdown(results_markdown(results)));
  reports::write_file_atomically(out_dir / kResultsJson, results_json(spec, results));

  const auto comparisons = paper_comparisons(spec, results);
  const reports::Table summary_table = reports::summary_markdown_table(comparisons);
  summary.summary_markdown = reports::to_markdown(summary_table);
  summary.summary_rows = summary_table.rows.size();
  reports::write_file_atomically(
      out_dir / kSummaryMd, "# " + spec.name + ": summary against the paper\n\n" +
                                reports::to_markdown_or(summary_table, "No study of this matrix has a paper: section."));
  reports::write_file_atomically(out_dir / kSummaryCsv, reports::to_csv(reports::summary_csv_table(comparisons)));
  reports::write_file_atomically(
      out_dir / kClaimsMd, "# " + spec.name + ": the paper's claims\n\n" +
                               reports::to_markdown_or(reports::claims_markdown_table(comparisons),
                                                       "No study of this matrix states a result of the paper (paper.results)."));
  reports::write_file_atomically(out_dir / kClaimsCsv, reports::to_csv(reports::claims_csv_table(comparisons)));

  summary.gates = evaluate_gates(spec, results);
  for (const auto& g : summary.gates) summary.all_gates_hold = summary.all_gates_hold && g.holds;
  reports::write_file_atomically(out_dir / kGatesMd, "# " + spec.name + ": gates\n\n" + gates_markdown(summary.gates));
  reports::write_file_atomically(out_dir / kJunitXml, junit_xml(spec.name, summary.gates, results));
  const std::string robustness_index = robustness_outputs(spec, results, out_dir, threads);
  const std::string report_index = paper_report(spec, results, out_dir, threads);
  const std::vector<Ranking> rankings = rank_controllers(cells, results);
  reports::write_file_atomically(out_dir / kRankingMd, "# " + spec.name + ": controllers ranked per metric and fault family\n\n" +
                                                             ranking_markdown(rankings));
  reports::write_file_atomically(out_dir / kRankingCsv, reports::to_csv(ranking_csv(rankings)));
  const std::string tracking_index = write_tracking_outputs(spec, results, out_dir, threads);

  std::string index = fmt::format("# Fault matrix {}\n\n{} cells ({} scenarios, {} controllers). Gates: {}.\n\n",
                                  spec.name, cells.size(), spec.scenarios.size(), spec.controllers.size(),
                                  summary.all_gates_hold ? "all hold" : "SOME FAIL");
  index += "- [Gates](gates.md), [JUnit XML](junit.xml)\n- [Summary against the paper](summary.md) ([CSV](summary.csv))\n"
           "- [The paper's claims](claims.md) ([CSV](claims.csv))\n- [Every cell](results.md) ([CSV](results.csv), "
           "[JSON](results.json))\n- [Controllers ranked per metric and fault family](ranking.md) ([CSV](ranking.csv))\n" +
           report_index;
  if (!robustness_index.empty()) index += "\n## Robustness curves\n\n" + robustness_index;
  if (!tracking_index.empty()) index += "\n## Tracking\n\n" + tracking_index;
  reports::write_file_atomically(out_dir / kIndexMd, index);
  remove_traces_not_stored(spec, cells, out_dir);
  return summary;
}

}  // namespace quadfault::matrix
