#pragma once
// The comparison report: one call turns scenarios x controllers (with the paper's claims) into a
// folder of Markdown, CSV, JSON and plots. The folder holds
//   index.md               start page: claims tally, summary table, claims table, links
//   summary.md             the summary table alone (pasteable Markdown)
//   summary.csv            one row per scenario and controller, every metric (see SCHEMA.md)
//   claims.csv             one row per paper claim with its verdict
//   report.json            everything above (schema "quadfault.report", see SCHEMA.md)
//   scenarios/<id>.md      per-scenario detail: settings, all metrics, claims, plots
//   plots/<id>.dat, plots/<id>_{response,observer}.{gp,svg,png}
// Every file is written atomically; the bytes depend only on the input (fixed formatting, input
// order). Files of earlier runs that this run does not write are left alone.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "quadfault/reports/comparison.hpp"
#include "quadfault/reports/report_input.hpp"

namespace quadfault::reports {

struct ReportOptions {
  std::filesystem::path output_dir;                           ///< created if missing
  std::string title = "quadfault: DOB-backstepping against plain backstepping";
  bool plots = true;                                          ///< false: tables only, with a note saying so
  std::string gnuplot_executable = "gnuplot";                 ///< looked up on PATH
  int threads = 0;                                            ///< scenarios plotted at once (0: the machine's cores)
};

struct ReportResult {
  std::vector<ScenarioComparison> scenarios;  ///< the numbers behind the files
  std::vector<std::string> files;             ///< written files, relative to output_dir, sorted
  std::string summary_markdown;               ///< the summary table (for the CLI to print)
  ClaimTally claims;
  bool plots_drawn = false;                   ///< every requested plot was drawn
  std::string plot_note;                      ///< why plots are missing; empty when plots_drawn
};

/// Validates the catalog (std::invalid_argument naming scenario and field), computes the
/// comparison and writes the folder. Without a usable gnuplot (or with plots = false) the tables
/// are written and index.md says why there are no plots. File system errors throw
/// std::runtime_error naming the path.
ReportResult write_report(const std::vector<ScenarioReportInput>& scenarios, const ReportOptions& options);

/// Why write_report could not write into `dir`, found before anything is written (a folder where
/// one of its fixed files goes, a file where scenarios/ or plots/ goes, a folder this process
/// cannot write; reports::why_unwritable for each). nullopt when it can.
[[nodiscard]] std::optional<std::string> why_report_unwritable(const std::filesystem::path& dir);

}  // namespace quadfault::reports
