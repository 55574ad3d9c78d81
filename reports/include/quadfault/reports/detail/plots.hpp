#pragma once
// The paper's Fig 7 for one scenario, drawn by gnuplot: every controller's response against time
// with the reference, the band and the fault onset (full view above; below, a zoom of at least five
// band widths around the target that holds every run's final window); for a spec measuring velocity
// (Fig 8) the response is the velocity on the axis and the reference the velocity step; and
// each observer's estimate against the true disturbance (dist_est_W_mps2 vs dist_true_W_mps2).
// Internal (detail/): write_report.
#include <filesystem>
#include <string>
#include <vector>

#include "quadfault/reports/report_input.hpp"

namespace quadfault::reports {

struct ScenarioPlots {
  std::vector<std::string> images;  ///< written images, relative to the plot directory, e.g. "fig7a_response.png"
  std::vector<std::string> notes;   ///< why an image is missing (no observer, gnuplot failure)
  bool gnuplot_failed = false;      ///< some script failed (its note says how)
};

/// Writes <id>.dat (the traces), <id>_response.gp and <id>_observer.gp (the gnuplot scripts, kept so
/// a reader can redraw them) into plot_dir, runs gnuplot on them and renames its SVG and PNG outputs
/// into place (temporary file + rename). The observer plot is drawn for the runs whose estimate is
/// not identically zero on the axis; without such a run it is skipped with a note. A gnuplot
/// failure becomes a note, not an exception; file system errors throw std::runtime_error.
[[nodiscard]] ScenarioPlots write_scenario_plots(const ScenarioReportInput& scenario, const std::filesystem::path& plot_dir,
                                                 const std::string& gnuplot_executable);

}  // namespace quadfault::reports
