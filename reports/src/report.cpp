#include "quadfault/reports/report.hpp"

#include <algorithm>

#include "quadfault/reports/atomic_file.hpp"
#include "quadfault/reports/detail/gnuplot.hpp"
#include "quadfault/reports/detail/parallel_for.hpp"
#include "quadfault/reports/detail/plots.hpp"
#include "quadfault/reports/detail/report_json.hpp"
#include "quadfault/reports/detail/report_tables.hpp"
#include "report_pages.hpp"

namespace quadfault::reports {
namespace {

// The report's fixed names, relative to its folder (the pages and plots are named by the scenarios).
constexpr std::string_view kSummaryMd = "summary.md", kSummaryCsv = "summary.csv", kClaimsCsv = "claims.csv",
                           kReportJson = "report.json", kIndexMd = "index.md";
constexpr std::string_view kFixedFiles[] = {kSummaryMd, kSummaryCsv, kClaimsCsv, kReportJson, kIndexMd};
constexpr std::string_view kScenariosDir = "scenarios", kPlotsDir = "plots";

std::string in_folder(std::string_view folder, const std::string& name) { return std::string(folder) + "/" + name; }
std::string page_name(const std::string& scenario_id) { return in_folder(kScenariosDir, scenario_id + ".md"); }

/// Writes files relative to one directory and remembers their names.
class ReportWriter {
 public:
  explicit ReportWriter(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void write(std::string_view name, std::string_view contents) {
    write_file_atomically(dir_ / name, contents);
    files_.emplace_back(name);
  }
  void record(const std::string& name) { files_.push_back(name); }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  [[nodiscard]] std::vector<std::string> sorted_files() const {
    std::vector<std::string> out = files_;
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::filesystem::path dir_;
  std::vector<std::string> files_;
};

/// One scenario's plots: its file list for the pages, the files written under plots/ (relative to
/// the report folder) and whether a gnuplot script failed.
struct PlottedScenario {
  ScenarioFiles files;
  std::vector<std::string> written;
  bool failed = false;
};

/// Draws one scenario's plots into plot_dir (report folder/plots).
PlottedScenario plot_scenario(const ScenarioReportInput& scenario, const std::string& gnuplot,
                              const std::filesystem::path& plot_dir) {
  PlottedScenario out;
  out.files.page = page_name(scenario.id);
  const ScenarioPlots plots = write_scenario_plots(scenario, plot_dir, gnuplot);
  out.written.push_back(in_folder(kPlotsDir, scenario.id + ".dat"));
  for (const std::string& stem : {scenario.id + "_response", scenario.id + "_observer"}) {
    if (std::filesystem::exists(plot_dir / (stem + ".gp"))) out.written.push_back(in_folder(kPlotsDir, stem + ".gp"));
  }
  for (const std::string& image : plots.images) {
    out.files.images.push_back(in_folder(kPlotsDir, image));
    out.written.push_back(in_folder(kPlotsDir, image));
  }
  out.files.notes = plots.notes;
  out.failed = plots.gnuplot_failed;
  return out;
}

}  // namespace

ReportResult write_report(const std::vector<ScenarioReportInput>& scenarios, const ReportOptions& options) {
  validate_catalog(scenarios);
  ReportResult result;
  for (const ScenarioReportInput& s : scenarios) result.scenarios.push_back(compare(s));
  result.claims = tally(result.scenarios);

  ReportWriter writer(options.output_dir);
  std::filesystem::create_directories(writer.dir());  // the gnuplot probe runs in it
  std::optional<std::string> unavailable;
  if (!options.plots) {
    unavailable = "plots were switched off for this report";
  } else {
    unavailable = gnuplot_unavailable_reason(options.gnuplot_executable, writer.dir());
  }
  // Each scenario's plots are its own files (one gnuplot process per plot), drawn on the worker
  // pool; the file list is gathered in scenario order afterwards.
  std::vector<PlottedScenario> plotted(scenarios.size());
  if (!unavailable) {
    parallel_for(scenarios.size(), options.threads, [&](std::size_t i) {
      plotted[i] = plot_scenario(scenarios[i], options.gnuplot_executable, writer.dir() / kPlotsDir);
    });
  }
  std::vector<ScenarioFiles> files;
  bool plot_failed = false;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    if (unavailable) {
      files.push_back({.page = page_name(scenarios[i].id), .images = {}, .notes = {"no plots: " + *unavailable}});
      continue;
    }
    for (const std::string& name : plotted[i].written) writer.record(name);
    files.push_back(std::move(plotted[i].files));
    plot_failed = plot_failed || plotted[i].failed;
  }
  result.plots_drawn = !unavailable && !plot_failed;
  if (unavailable) {
    result.plot_note = *unavailable;
  } else if (plot_failed) {
    result.plot_note = "gnuplot failed on some plots; the scenario pages say which and why";
  }

  result.summary_markdown = to_markdown(summary_markdown_table(result.scenarios));
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    writer.write(files[i].page, detail::scenario_page(result.scenarios[i], files[i]));
  writer.write(kSummaryMd, result.summary_markdown);
  writer.write(kSummaryCsv, to_csv(summary_csv_table(result.scenarios)));
  writer.write(kClaimsCsv, to_csv(claims_csv_table(result.scenarios)));
  writer.write(kReportJson,
               report_json(options.title, result.scenarios, files, result.plots_drawn, result.plot_note).dump(2) + "\n");
  writer.write(kIndexMd, detail::index_page({options.title, result.scenarios, result.plot_note}));
  result.files = writer.sorted_files();
  return result;
}

std::optional<std::string> why_report_unwritable(const std::filesystem::path& dir) {
  if (auto reason = why_any_unwritable(dir, kFixedFiles)) return reason;
  for (const std::string_view folder : {kScenariosDir, kPlotsDir})
    if (auto reason = why_folder_unusable(dir / folder)) return reason;
  return std::nullopt;
}

}  // namespace quadfault::reports
