// A report on a speed-control scenario (Fig 8 shaped, velocity quantity) beside a position scenario:
// units say m/s where the velocity is judged, report.json marks the quantity, the plot data and
// script show velocity against time with the band, and the position scenario is unchanged.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "quadfault/reports/detail/gnuplot.hpp"
#include "quadfault/reports/metrics.hpp"
#include "quadfault/reports/detail/number_format.hpp"
#include "quadfault/reports/report.hpp"
#include "report_files.hpp"
#include "velocity_traces.hpp"

namespace quadfault::reports {
namespace {

using namespace testing::fig8;
using faults::MetricSpec;

using testing::read;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<ScenarioReportInput> catalog() {
  ScenarioReportInput speed{
      .id = "fig8-speed",
      .title = "Fig 8: 1 m/s along x, gust along -X at 4 s",
      .spec = velocity_spec(),
      .claims = {PaperClaim{"dob", "reaches the desired speed within 1 s", std::nullopt, true, 1.0, ""},
                 PaperClaim{"bs", "SSE 8 %", 8.0, false, std::nullopt, ""}},
      .runs = {{"dob", dob_flight(), {}}, {"bs", bs_flight(), {}}}};
  MetricSpec position_spec;
  position_spec.axis = 0;
  position_spec.step_time_s = kStepTime_s;
  position_spec.step_m = 1.0;
  position_spec.target = 1.0;
  testing::judge_last_seconds(position_spec);
  ScenarioReportInput position{.id = "position-step",
                               .title = "Position step on x",
                               .spec = position_spec,
                               .claims = {},
                               .runs = {{"dob", testing::sampled_flight(4.0, 0.01, 0,
                                                                        testing::exponential_approach(kStepTime_s, 0.0, 1.0, 0.2),
                                                                        testing::step_reference(kStepTime_s, 0.0, 1.0)), {}}}};
  return {speed, position};
}

class VelocityReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("quadfault_reports_velocity_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    ReportOptions options;
    options.output_dir = dir_;
    result_ = write_report(catalog(), options);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  ReportResult result_;
};

TEST_F(VelocityReportTest, TablesAndJsonSayMetresPerSecond) {
  const std::string page = read(dir_ / "scenarios/fig8-speed.md");
  EXPECT_TRUE(contains(page, "| RMSE (m/s) | RMSE after fault (m/s) | Peak dev. (m/s) |")) << page;
  EXPECT_TRUE(contains(page, "| step | 0.000 m/s -> 1.000 m/s at 1.00 s |")) << page;
  EXPECT_TRUE(contains(page, "| band | +-2.0 % of the step = +-0.0200 m/s |")) << page;
  EXPECT_TRUE(contains(page, "| measured | velocity")) << page;
  const std::string position_page = read(dir_ / "scenarios/position-step.md");
  EXPECT_TRUE(contains(position_page, "| RMSE (m) | RMSE after fault (m) | Peak dev. (m) |")) << position_page;
  EXPECT_TRUE(contains(position_page, "| step | 0.000 m -> 1.000 m at 1.00 s |")) << position_page;
  EXPECT_FALSE(contains(position_page, "| measured |")) << position_page;
  EXPECT_TRUE(contains(read(dir_ / "index.md"), "measured on the velocity against the velocity step"));

  const nlohmann::json j = nlohmann::json::parse(read(dir_ / "report.json"));
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["scenarios"][0]["spec"]["quantity"], "velocity");
  EXPECT_FALSE(j["scenarios"][1]["spec"].contains("quantity"));
  // The velocity RMSE is under rmse_mps in m/s (the same value compute_metrics gives, rounded to 6
  // decimals as every machine number is); rmse_m, a position study's key, says not_applicable.
  const FlightMetrics dob = compute_metrics(dob_flight(), velocity_spec());
  EXPECT_EQ(j["scenarios"][0]["runs"][0]["metrics"]["rmse_mps"]["value"].get<double>(), round_for_machines(*dob.rmse_mps.value()));
  EXPECT_EQ(j["scenarios"][0]["runs"][0]["metrics"]["rmse_m"]["status"], "not_applicable");
  EXPECT_EQ(j["scenarios"][0]["spec"]["unit"], "m/s");
  EXPECT_EQ(j["scenarios"][0]["spec"]["step"].get<double>(), 1.0);
  EXPECT_TRUE(contains(read(dir_ / "summary.csv"), format_fixed(*dob.rmse_mps.value(), kMachineDecimals)));
  // Fig 8's claims: dob recovers the speed within 1 s (0.80 s), bs stays 8 % short.
  EXPECT_EQ(j["scenarios"][0]["claims"][0]["verdict"], "reproduced");
  EXPECT_EQ(j["scenarios"][0]["claims"][1]["verdict"], "reproduced");
}

TEST_F(VelocityReportTest, ResponsePlotShowsVelocityWithTheBand) {
  // gnuplot is one of the packages scripts/setup.sh installs (without it there is no plot to check).
  const auto missing = gnuplot_unavailable_reason("gnuplot", std::filesystem::temp_directory_path());
  ASSERT_FALSE(missing.has_value()) << "gnuplot is missing: run scripts/setup.sh (" << missing.value_or("") << ")";
  const std::string data = read(dir_ / "plots/fig8-speed.dat");
  EXPECT_TRUE(contains(data, "# one block per controller: t_s vel_mps ref_vel_mps dist_est_mps2 dist_true_mps2")) << data.substr(0, 300);
  // Column 2 is the velocity (not the decoy position t), column 3 the step: at t = 1.5 s the dob
  // speed is 1 - exp(-0.5 / 0.2) = 0.917915 m/s, the reference 1 m/s; at 0.5 s hover, reference 0.
  EXPECT_TRUE(contains(data, "\n1.5000 0.917915 1.000000 ")) << data.substr(0, 300);
  EXPECT_TRUE(contains(data, "\n0.5000 0.000000 0.000000 ")) << data.substr(0, 300);
  const std::string script = read(dir_ / "plots/fig8-speed_response.gp");
  EXPECT_TRUE(contains(script, "set ylabel 'vx (m/s)'")) << script;
  EXPECT_TRUE(contains(script, "1.020000 with lines dashtype 3")) << script;  // band edges target +- 0.02 m/s
  EXPECT_TRUE(contains(script, "0.980000 with lines dashtype 3")) << script;
  EXPECT_TRUE(contains(read(dir_ / "plots/position-step_response.gp"), "set ylabel 'x (m)'"));
  EXPECT_TRUE(contains(read(dir_ / "plots/position-step.dat"), "t_s pos_m ref_pos_m"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "plots/fig8-speed_response.svg"));
}

}  // namespace
}  // namespace quadfault::reports
