// A report on a small synthetic catalog: the expected files, rows, columns and verdicts; CSV, JSON
// and Markdown agree; the bytes are reproducible; without gnuplot the tables still come with a note.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "quadfault/reports/detail/gnuplot.hpp"
#include "quadfault/reports/detail/plots.hpp"
#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/detail/number_format.hpp"
#include "quadfault/reports/report.hpp"
#include "report_files.hpp"
#include "synthetic_traces.hpp"
#include "table_readers.hpp"
#include "thrown.hpp"

namespace quadfault::reports {
namespace {

using faults::MetricSpec;
using testing::sampled_flight;
using testing::second_order_step;
using testing::step_reference;

using testing::read;

using quadfault::testing::Rows;
using quadfault::testing::parse_csv;

/// Rows of the first Markdown table in `text`, keyed by its header cells.
Rows parse_markdown_table(const std::string& text) {
  const std::vector<std::vector<std::string>> lines = quadfault::testing::markdown_table_lines(text);
  Rows rows;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < lines[0].size(); ++c) row[lines[0][c]] = lines[r].at(c);
    rows.push_back(row);
  }
  return rows;
}

MetricSpec spec_of(int axis, double initial_m, double target_m, double fault_onset_s) {
  MetricSpec spec;
  spec.axis = axis;
  spec.step_time_s = 1.0;
  spec.initial = initial_m;
  spec.target = target_m;
  spec.fault_onset_s = fault_onset_s;
  spec.step_m = std::abs(target_m - initial_m);
  testing::judge_last_seconds(spec);
  return spec;
}

PaperClaim claim(std::string controller, std::string figure, std::optional<double> sse_pct, bool inside,
                 std::optional<double> within_s = std::nullopt) {
  return PaperClaim{std::move(controller), std::move(figure), sse_pct, inside, within_s, ""};
}

/// Two scenarios. "payload-step" (z, 0 -> 1 m at 1 s, fault at 4 s): "dob" dips 5 cm and returns
/// (recovery ~2.2 s), with an observer estimate lagging the true disturbance; "bs" dips and stays
/// 5 cm low (SSE ~5 %). "wind-diverged" (x, 0 -> 2 m, fault at 3 s): "dob" settles; "bs" diverges.
std::vector<ScenarioReportInput> small_catalog() {
  const auto response = second_order_step(1.0, 0.0, 1.0, 0.7, 5.0);
  const auto dip = [](double t_s, bool stays) {
    const double x = t_s - 4.0;
    if (x < 0.0) return 0.0;
    return stays ? -0.05 * (1.0 - std::exp(-x / 0.3)) : -0.05 * (x / 0.4) * std::exp(1.0 - x / 0.4);
  };
  const auto disturbance = [](double t_s) { return t_s < 4.0 ? 0.0 : -3.6; };
  const auto estimate = [](double t_s) { return t_s < 4.0 ? 0.0 : -3.6 * (1.0 - std::exp(-(t_s - 4.0))); };

  ScenarioReportInput payload{.id = "payload-step",
                              .title = "Payload | 200 g at 4 s",
                              .spec = spec_of(2, 0.0, 1.0, 4.0),
                              .claims = {claim("dob", "SSE 2 % within 3 s", 2.0, true, 3.0),
                                         claim("bs", "SSE 10 %, c1i = 0.05", 10.0, false), claim("bs-hi", "15 % overshoot", std::nullopt, true)},
                              .runs = {}};
  payload.runs.push_back({"dob", sampled_flight(10.0, 0.01, 2, [&](double t) { return response(t) + dip(t, false); },
                                                step_reference(1.0, 0.0, 1.0), estimate, disturbance), {}});
  payload.runs.push_back({"bs", sampled_flight(10.0, 0.01, 2, [&](double t) { return response(t) + dip(t, true); },
                                               step_reference(1.0, 0.0, 1.0), {}, disturbance), {}});

  const auto wind_response = second_order_step(1.0, 0.0, 2.0, 0.8, 4.0);
  ScenarioReportInput wind{.id = "wind-diverged",
                           .title = "Wind, 4 m/s along -X",
                           .spec = spec_of(0, 0.0, 2.0, 3.0),
                           .claims = {claim("dob", "SSE 2 %", 2.0, true), claim("bs", "does not reach 2 %", std::nullopt, false)},
                           .runs = {}};
  wind.runs.push_back({"dob", sampled_flight(8.0, 0.01, 0, wind_response, step_reference(1.0, 0.0, 2.0)), {}});
  plant::FlightResult diverged = sampled_flight(2.5, 0.01, 0, wind_response, step_reference(1.0, 0.0, 2.0));
  diverged.outcome = plant::FlightOutcome::diverged;
  diverged.message = "attitude beyond 90 deg | \"tumbling\" at t = 2.5 s";
  wind.runs.push_back({"bs", diverged, {}});
  return {payload, wind};
}

class ReportTest : public ::testing::Test {
 protected:
  std::filesystem::path fresh_dir(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                (std::string("quadfault_reports_") + info->name() + "_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    dirs_.push_back(dir);
    return dir;
  }
  ReportResult write(const std::filesystem::path& dir, bool plots = true, const std::string& gnuplot = "gnuplot") {
    ReportOptions options;
    options.output_dir = dir;
    options.plots = plots;
    options.gnuplot_executable = gnuplot;
    return write_report(small_catalog(), options);
  }
  void TearDown() override {
    for (const auto& dir : dirs_) std::filesystem::remove_all(dir);
  }

 private:
  std::vector<std::filesystem::path> dirs_;
};

TEST_F(ReportTest, WritesTheExpectedFilesRowsAndVerdicts) {
  const std::filesystem::path dir = fresh_dir("a");
  const ReportResult result = write(dir);
  // gnuplot is one of the packages scripts/setup.sh installs; without it the plots below would go
  // unchecked (WithoutGnuplotTheTablesComeWithANote covers a machine without it).
  const auto missing = gnuplot_unavailable_reason("gnuplot", std::filesystem::temp_directory_path());
  ASSERT_FALSE(missing.has_value()) << "gnuplot is missing: run scripts/setup.sh (" << missing.value_or("") << ")";
  std::vector<std::string> expected{"claims.csv", "index.md", "report.json", "scenarios/payload-step.md",
                                    "scenarios/wind-diverged.md", "summary.csv", "summary.md"};
  for (const std::string f : {"payload-step.dat", "payload-step_observer.gp", "payload-step_observer.png",
                              "payload-step_observer.svg", "payload-step_response.gp", "payload-step_response.png",
                              "payload-step_response.svg", "wind-diverged.dat", "wind-diverged_response.gp",
                              "wind-diverged_response.png", "wind-diverged_response.svg"})
    expected.push_back("plots/" + f);
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(result.files, expected);
  EXPECT_TRUE(result.plots_drawn) << result.plot_note;
  for (const std::string& f : result.files) EXPECT_TRUE(std::filesystem::is_regular_file(dir / f)) << f;
  // No temporary file is left behind.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();

  const Rows summary = parse_csv(read(dir / "summary.csv"));
  ASSERT_EQ(summary.size(), 4u);  // 2 scenarios x 2 controllers, in input order
  EXPECT_EQ(summary[0].at("scenario_id"), "payload-step");
  EXPECT_EQ(summary[0].at("controller"), "dob");
  EXPECT_EQ(summary[1].at("controller"), "bs");
  EXPECT_EQ(summary[3].at("scenario_id"), "wind-diverged");
  // Columns: keys, every metric with its status, the paper and the verdict.
  EXPECT_EQ(summary[0].size(), 3u + 2u * kMetricColumns.size() + 2u);
  EXPECT_EQ(summary[0].at("verdict"), "reproduced");      // dob: back in the band, recovery < 3 s
  EXPECT_EQ(summary[1].at("verdict"), "reproduced");      // bs: 5 % > 2 %, as the paper says
  EXPECT_EQ(summary[3].at("outcome"), "diverged");
  EXPECT_EQ(summary[3].at("sse_abs_pct"), "");
  EXPECT_EQ(summary[3].at("sse_abs_pct_status"), "flight_aborted");
  EXPECT_EQ(summary[3].at("verdict"), "not_reproduced");  // an aborted flight reproduces nothing
  // bs's SSE: the offset -0.05 (1 - e^(-x/0.3)) over the window [8, 10] s is 5 % within
  // 0.05 e^(-4/0.3) = 8e-7 of the step, plus the second-order tail (~e^(-3.5 * 7)): tolerance 1e-4 %.
  EXPECT_NEAR(std::stod(summary[1].at("sse_abs_pct")), 5.0, 1e-4);

  const Rows claims = parse_csv(read(dir / "claims.csv"));
  ASSERT_EQ(claims.size(), 5u);
  EXPECT_EQ(claims[2].at("controller"), "bs-hi");
  EXPECT_EQ(claims[2].at("verdict"), "not_run");
  EXPECT_EQ(result.claims.reproduced, 3);
  EXPECT_EQ(result.claims.judged, 4);
  EXPECT_EQ(result.claims.not_run, 1);

  const std::string index = read(dir / "index.md");
  EXPECT_NE(index.find("Paper claims reproduced: 3 of 4 judged (1 not run)."), std::string::npos) << index;
  EXPECT_NE(index.find("[payload-step](scenarios/payload-step.md)"), std::string::npos);
  EXPECT_NE(index.find("[report.json](report.json)"), std::string::npos);
  // A '|' in a cell is escaped so the Markdown table stays intact; a comma is quoted in CSV.
  EXPECT_NE(read(dir / "scenarios/wind-diverged.md").find("90 deg \\| \"tumbling\""), std::string::npos);
  EXPECT_EQ(claims[1].at("paper_figure"), "SSE 10 %, c1i = 0.05");
  EXPECT_EQ(summary[1].at("paper_figure"), "SSE 10 %, c1i = 0.05");
  EXPECT_NE(read(dir / "scenarios/payload-step.md").find("![plots/payload-step_response.png](../plots/payload-step_response.png)"),
            std::string::npos);
  EXPECT_NE(read(dir / "scenarios/wind-diverged.md").find("no observer plot"), std::string::npos);
}

TEST_F(ReportTest, CsvJsonAndMarkdownAgree) {
  const std::filesystem::path dir = fresh_dir("a");
  write(dir);
  const Rows csv = parse_csv(read(dir / "summary.csv"));
  const Rows md = parse_markdown_table(read(dir / "summary.md"));
  const nlohmann::json json = nlohmann::json::parse(read(dir / "report.json"));
  EXPECT_EQ(json.at("schema"), "quadfault.report");
  EXPECT_EQ(json.at("schema_version"), 1);
  ASSERT_EQ(md.size(), csv.size());
  std::vector<const nlohmann::json*> runs;
  for (const auto& s : json.at("scenarios"))
    for (const auto& r : s.at("runs")) runs.push_back(&r);
  ASSERT_EQ(runs.size(), csv.size());

  const std::map<std::string, std::string> md_title{{"settling_time_s", "Settling (s)"}, {"recovery_time_s", "Recovery (s)"},
                                                    {"sse_abs_pct", "SSE (%)"}, {"overshoot_pct", "Overshoot (%)"},
                                                    {"peak_deviation_after_fault_pct", "Peak dev. (%)"}};
  const std::map<std::string, std::string> status_words{
      {"never_settled", "never settled"}, {"never_reached", "never reached"}, {"flight_aborted", "aborted"}, {"not_applicable", "n/a"}};
  int numbers_compared = 0;
  for (std::size_t i = 0; i < csv.size(); ++i) {
    EXPECT_EQ(md[i].at("Scenario"), csv[i].at("scenario_id"));
    EXPECT_EQ(md[i].at("Controller"), csv[i].at("controller"));
    EXPECT_EQ(runs[i]->at("controller"), csv[i].at("controller"));
    EXPECT_EQ(runs[i]->at("outcome"), csv[i].at("outcome"));
    EXPECT_EQ(runs[i]->at("verdict"), csv[i].at("verdict"));
    for (const MetricColumn& c : kMetricColumns) {
      const std::string key(c.key);
      const auto& j = runs[i]->at("metrics").at(key);
      EXPECT_EQ(j.at("status"), csv[i].at(key + "_status")) << key;
      const std::string& value = csv[i].at(key);
      if (value.empty()) {
        EXPECT_TRUE(j.at("value").is_null()) << key;
      } else {
        // JSON holds the decimal the CSV prints (both rounded to 6 decimals).
        EXPECT_EQ(j.at("value").get<double>(), std::stod(value)) << key;
        ++numbers_compared;
      }
      const auto title = md_title.find(key);
      if (title == md_title.end()) continue;
      const std::string& cell = md[i].at(title->second);
      if (value.empty()) {
        EXPECT_EQ(cell, status_words.at(csv[i].at(key + "_status"))) << key;
      } else {
        // The Markdown shows the same number with fewer decimals: |md - csv| <= half a unit of its last digit.
        EXPECT_NEAR(std::stod(cell), std::stod(value), 0.5 * std::pow(10.0, -c.definition->decimals) + 1e-9) << key;
      }
    }
  }
  EXPECT_GT(numbers_compared, 20);
}

TEST_F(ReportTest, OutputIsByteIdenticalAcrossRuns) {
  const std::filesystem::path a = fresh_dir("a");
  const std::filesystem::path b = fresh_dir("b");
  const ReportResult first = write(a);
  const ReportResult second = write(b);
  ASSERT_EQ(first.files, second.files);
  for (const std::string& f : first.files) EXPECT_EQ(read(a / f), read(b / f)) << f;
}

TEST_F(ReportTest, WithoutGnuplotTheTablesComeWithANote) {
  const std::filesystem::path dir = fresh_dir("a");
  const ReportResult result = write(dir, true, "/nonexistent/quadfault-test/gnuplot");
  EXPECT_FALSE(result.plots_drawn);
  EXPECT_NE(result.plot_note.find("/nonexistent/quadfault-test/gnuplot"), std::string::npos) << result.plot_note;
  EXPECT_FALSE(std::filesystem::exists(dir / "plots"));
  EXPECT_EQ(parse_csv(read(dir / "summary.csv")).size(), 4u);
  EXPECT_NE(read(dir / "index.md").find("**Plots are missing:**"), std::string::npos);
  EXPECT_NE(read(dir / "scenarios/payload-step.md").find("no plots: "), std::string::npos);
  const nlohmann::json json = nlohmann::json::parse(read(dir / "report.json"));
  EXPECT_EQ(json.at("plots").at("drawn"), false);

  const ReportResult off = write(fresh_dir("b"), false);
  EXPECT_EQ(off.plot_note, "plots were switched off for this report");
}

/// The zoom panel's y range ("set yrange [lo:hi]" before its title) in a response script.
std::string zoom_range(const std::string& script) {
  const auto title = script.find("set title 'zoom on the band'");
  const auto at = script.rfind("set yrange", title);
  return script.substr(at, script.find('\n', at) - at);
}

// A crashed run does not size the zoom on the band: its last second is the fall, 10 m off the
// target here, which made the zoom panel span more than the full response (s12 hunt3 11). The zoom
// with the crashed run is the zoom without it: 5 band widths (0.2 m about the 2 m target, as the
// settled dob run's errors in its final window are below 5 x 0.04 m / 1.2).
TEST_F(ReportTest, ACrashedRunDoesNotSizeTheZoom) {
  const auto settled = second_order_step(1.0, 0.0, 2.0, 0.8, 4.0);
  ScenarioReportInput scenario{.id = "zoom", .title = "zoom", .spec = spec_of(0, 0.0, 2.0, 3.0), .claims = {}, .runs = {}};
  scenario.runs.push_back({"dob", sampled_flight(8.0, 0.01, 0, settled, step_reference(1.0, 0.0, 2.0)), {}});
  const std::filesystem::path alone = fresh_dir("alone"), with_crash = fresh_dir("crash");
  (void)write_scenario_plots(scenario, alone, "gnuplot");
  plant::FlightResult fell = sampled_flight(
      3.5, 0.01, 0, [&](double t) { return t < 3.0 ? settled(t) : settled(t) - 20.0 * (t - 3.0); }, step_reference(1.0, 0.0, 2.0));
  fell.outcome = plant::FlightOutcome::crashed;
  scenario.runs.push_back({"bs", fell, {}});
  (void)write_scenario_plots(scenario, with_crash, "gnuplot");
  const std::string expected = zoom_range(read(alone / "zoom_response.gp"));
  EXPECT_EQ(expected, "set yrange [1.800000:2.200000]");
  EXPECT_EQ(zoom_range(read(with_crash / "zoom_response.gp")), expected);
}

TEST_F(ReportTest, RejectsBadCatalogs) {
  std::vector<ScenarioReportInput> catalog = small_catalog();
  catalog[1].id = catalog[0].id;
  ReportOptions options;
  options.output_dir = fresh_dir("a");
  EXPECT_EQ(quadfault::testing::thrown_message<std::invalid_argument>([&] { (void)write_report(catalog, options); }),
            "scenario id '" + catalog[0].id + "' appears twice");
  catalog = small_catalog();
  catalog[0].id = "../escape";
  try {
    static_cast<void>(write_report(catalog, options));
    FAIL() << "a path in an id must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("../escape"), std::string::npos) << e.what();
  }
  catalog = small_catalog();
  catalog[0].runs.push_back(catalog[0].runs[0]);
  EXPECT_EQ(quadfault::testing::thrown_message<std::invalid_argument>([&] { (void)write_report(catalog, options); }),
            "scenario '" + catalog[0].id + "': controller '" + catalog[0].runs[0].controller + "' is run twice");
  EXPECT_FALSE(std::filesystem::exists(options.output_dir));  // rejected before anything is written
}

}  // namespace
}  // namespace quadfault::reports
