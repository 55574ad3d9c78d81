// The paper's timed and comparative claims (issue 14) from the catalog file to claims.csv: read once
// from the scenario's paper: section, judged on the flown cells.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "quadfault/matrix/aggregate.hpp"
#include "quadfault/matrix/cell_runner.hpp"
#include "quadfault/matrix/cells.hpp"
#include "quadfault/matrix/matrix_parser.hpp"

namespace fs = std::filesystem;
namespace qm = quadfault::matrix;

namespace {

/// The claims.csv row of a scenario and controller ("" when there is none).
std::string claim_row(const std::string& csv, const std::string& scenario, const std::string& controller) {
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line))
    if (line.starts_with(scenario + "," + controller + ",")) return line;
  return "";
}

}  // namespace

TEST(PaperClaims, TimedAndVibrationClaimsReachTheVerdicts) {
  // fig7c: DOB "within approximately 3 s" of the gust (within_s: 3) is judged on its recovery time
  // (0.50 s in the paper matrix); fig14: "within about 2 s, less vibration" than BS, whose
  // vibration over [7, 14] s is below DOB's (0.0051 against 0.0053 m), so it is not reproduced.
  const fs::path root(QUADFAULT_SOURCE_DIR);
  qm::MatrixSpec spec = qm::parse_matrix_file(root / "reports/matrices/paper.yaml", root / "faults/catalog");
  spec.store_traces = false;  // the claims need the metrics only, not the response plots
  std::vector<qm::Cell> cells;
  std::vector<qm::CellResult> results;
  for (const qm::Cell& c : qm::expand(spec)) {
    if (c.id != "fig7c~dob" && c.id != "fig14~dob" && c.id != "fig14~bs") continue;
    cells.push_back(c);
    results.push_back(qm::run_cell(c, spec.digest).result);
  }
  ASSERT_EQ(results.size(), 3u);
  const fs::path out = fs::temp_directory_path() / ("quadfault-paper-claims-" + std::to_string(::getpid()));
  fs::remove_all(out);
  (void)qm::write_outputs(spec, cells, results, out);
  std::ifstream in(out / "claims.csv");
  std::ostringstream csv;
  csv << in.rdbuf();
  fs::remove_all(out);

  const std::string fig7c = claim_row(csv.str(), "fig7c", "dob");
  EXPECT_NE(fig7c.find(",true,3.000000,,"), std::string::npos) << fig7c;
  EXPECT_NE(fig7c.find(",reproduced,\"SSE 1.71 % <= 2.00 % band, recovery 0.50 s <= 3.00 s\""), std::string::npos) << fig7c;
  const std::string fig14 = claim_row(csv.str(), "fig14", "dob");
  EXPECT_NE(fig14.find(",true,2.000000,bs,"), std::string::npos) << fig14;
  EXPECT_NE(fig14.find(",not_reproduced,"), std::string::npos) << fig14;
  EXPECT_NE(fig14.find("but vibration 0.0053 m >= bs's 0.0051 m"), std::string::npos) << fig14;
}

TEST(PaperClaims, ADescendingStepIsJudgedInItsOwnDirection) {
  // fig14 ramps x from 0.6 m down to -0.25 m with metric step_m 0.85: the judged step runs from
  // 0.6 to -0.25 (step() = -0.85). Read as +0.85 from -1.1 m (before this was fixed), the start
  // itself counted as 100 % overshoot and the rise as 0 s.
  const fs::path root(QUADFAULT_SOURCE_DIR);
  const qm::MatrixSpec spec = qm::parse_matrix_file(root / "reports/matrices/paper.yaml", root / "faults/catalog");
  for (const qm::Cell& c : qm::expand(spec)) {
    if (c.id != "fig14~dob") continue;
    const quadfault::faults::MetricSpec m = quadfault::faults::resolve_metric(c.flown);
    EXPECT_EQ(m.initial, 0.6);
    EXPECT_EQ(m.target, -0.25);
    EXPECT_NEAR(m.step(), -0.85, 1e-15);
    const qm::CellRun run = qm::run_cell(c, spec.digest);
    ASSERT_TRUE(run.result.metrics.overshoot_pct.ok());
    EXPECT_LT(*run.result.metrics.overshoot_pct.value(), 10.0);
    ASSERT_TRUE(run.result.metrics.rise_time_s.ok());
    EXPECT_GT(*run.result.metrics.rise_time_s.value(), 1.0);  // a 0.25 m/s ramp over 0.85 m: 80 % of it takes 2.7 s
    return;
  }
  FAIL() << "no fig14~dob cell";
}
