// The fault matrix runner (issue 6): expansion and ids, determinism across thread counts, resume,
// shards and merge, gates and exit-code inputs, isolation of a failing cell.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/rotor_off.hpp"
#include "quadfault/faults/scenario_error.hpp"
#include "quadfault/faults/scenario_parameters.hpp"
#include "quadfault/matrix/aggregate.hpp"
#include "quadfault/matrix/cell_runner.hpp"
#include "quadfault/matrix/cells.hpp"
#include "quadfault/matrix/detail/junit.hpp"
#include "quadfault/matrix/matrix_parser.hpp"
#include "quadfault/matrix/merge.hpp"
#include "quadfault/matrix/output_lock.hpp"
#include "quadfault/matrix/runner.hpp"
#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/tracking_metrics.hpp"
#include "thrown.hpp"

namespace fs = std::filesystem;
namespace qm = quadfault::matrix;

namespace {

const fs::path kData = fs::path(QUADFAULT_TEST_DATA_DIR) / "matrix";

/// Every file below dir (relative path -> bytes).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel.starts_with("shard-")) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    files[rel] = s.str();
  }
  return files;
}

class MatrixRun : public ::testing::Test {
 protected:
  void SetUp() override {
    // The process id keeps concurrent runs (other build trees, ctest -j) out of each other's files.
    root_ = fs::temp_directory_path() / ("quadfault-matrix-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                         "-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    spec_ = qm::parse_matrix_file(kData / "small.yaml", kData);
    cells_ = qm::expand(spec_);
  }
  void TearDown() override { fs::remove_all(root_); }

  /// Runs (a shard of) the matrix into root_/name and, for a whole run, writes the outputs (the
  /// cells and the plots on `threads` threads).
  fs::path run(const std::string& name, int threads, std::optional<qm::Shard> shard = std::nullopt) {
    qm::RunOptions options;
    options.out_dir = root_ / name;
    options.threads = threads;
    options.shard = shard;
    (void)qm::run_cells(spec_, cells_, options);
    if (!shard)
      (void)qm::write_outputs(spec_, cells_, qm::read_cell_results(spec_, cells_, options.out_dir), options.out_dir, threads);
    return options.out_dir;
  }

  fs::path root_;
  qm::MatrixSpec spec_;
  std::vector<qm::Cell> cells_;
};

/// Parses matrix files written into a folder of the test's own (its name and the process id).
class MatrixParser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("quadfault-matrix-parser-" +
                                        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
                                        std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// yaml as m.yaml, parsed.
  qm::MatrixSpec parse(const std::string& yaml) {
    std::ofstream(dir_ / "m.yaml") << yaml;
    return qm::parse_matrix_file(dir_ / "m.yaml", kData);
  }
  /// The error parsing yaml gives, or "no error".
  std::string message(const std::string& yaml) {
    try {
      (void)parse(yaml);
    } catch (const quadfault::faults::ScenarioError& e) {
      return e.what();
    }
    return "no error";
  }
  /// Whether parsing yaml fails with an error containing text (the error shown when not).
  ::testing::AssertionResult says(const std::string& yaml, const std::string& text) {
    const std::string error = message(yaml);
    if (error.find(text) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "the error is: " << error << "\nexpected it to contain: " << text;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(MatrixRun, ExpandsToStableIds) {
  // climb-payload: 2 sweep points x 2 seeds x 2 controllers = 8; hover-jitter: 1 x 2 x 2 = 4.
  ASSERT_EQ(cells_.size(), 12u);
  EXPECT_EQ(cells_[0].id, "climb-payload~dob~faults_0_.mass_kg=0.05~s1");
  EXPECT_EQ(cells_[1].id, "climb-payload~bs-soft~faults_0_.mass_kg=0.05~s1");
  EXPECT_EQ(cells_[11].id, "hover-jitter~bs-soft~s2");
  EXPECT_EQ(cells_[0].variant_id, cells_[1].variant_id);
  EXPECT_DOUBLE_EQ(std::get<quadfault::faults::PayloadStepParams>(cells_[6].flown.faults[0]).mass_kg, 0.2);
  EXPECT_EQ(cells_[6].flown.seed, 2u);
  EXPECT_DOUBLE_EQ(cells_[1].variant->resolved->get("c2_per_s"), 4.0);
  // The same file expands to the same ids.
  const auto again = qm::expand(qm::parse_matrix_file(kData / "small.yaml", kData));
  for (std::size_t i = 0; i < cells_.size(); ++i) EXPECT_EQ(again[i].id, cells_[i].id);
}

TEST_F(MatrixRun, OneAndTwoThreadsWriteIdenticalBytes) {
  const auto one = snapshot(run("one", 1));
  const auto two = snapshot(run("two", 2));
  EXPECT_GT(one.size(), 12u);
  // The plots are drawn on the same threads: the report's and the robustness curves' images too.
  const auto images = std::count_if(one.begin(), one.end(), [](const auto& file) { return file.first.ends_with(".png"); });
  EXPECT_GE(images, 2);
  EXPECT_EQ(one, two);
}

TEST_F(MatrixRun, ResumeAfterAnInterruptedRunGivesTheSameBytes) {
  const auto full = snapshot(run("full", 2));
  // An interrupted run: only some cells finished, one more left a half-written temporary file.
  const fs::path partial = root_ / "partial";
  qm::RunOptions options;
  options.out_dir = partial;
  options.threads = 1;
  options.shard = qm::Shard{1, 3};
  (void)qm::run_cells(spec_, cells_, options);
  std::ofstream(qm::cells_dir(partial) / (cells_[1].id + ".json.tmp-123-0")) << "{\"id\": \"trunc";
  fs::remove(partial / "shard-1-of-3.json");
  options.shard.reset();
  const qm::RunCounts counts = qm::run_cells(spec_, cells_, options);
  EXPECT_EQ(counts.skipped, 4u);
  EXPECT_EQ(counts.flown, 8u);
  EXPECT_FALSE(fs::exists(qm::cells_dir(partial) / (cells_[1].id + ".json.tmp-123-0")));  // cleaned up
  (void)qm::write_outputs(spec_, cells_, qm::read_cell_results(spec_, cells_, partial), partial);
  EXPECT_EQ(snapshot(partial), full);
}

TEST_F(MatrixRun, MergedShardsEqualASingleRun) {
  const auto single = snapshot(run("single", 2));
  std::vector<fs::path> shards;
  for (int k = 1; k <= 3; ++k) shards.push_back(run("shard" + std::to_string(k), 1, qm::Shard{k, 3}));
  const fs::path merged = root_ / "merged";
  qm::merge_shards(spec_, cells_, shards, merged);
  (void)qm::write_outputs(spec_, cells_, qm::read_cell_results(spec_, cells_, merged), merged);
  EXPECT_EQ(snapshot(merged), single);
}

TEST_F(MatrixRun, MergeRejectsMissingAndDuplicatedShards) {
  std::vector<fs::path> shards;
  for (int k = 1; k <= 2; ++k) shards.push_back(run("s" + std::to_string(k), 1, qm::Shard{k, 2}));
  EXPECT_EQ(quadfault::testing::thrown_message<qm::MergeError>([&] { qm::merge_shards(spec_, cells_, {shards[0]}, root_ / "m1"); }),
            "shard 2/2 is missing");
  EXPECT_NE(quadfault::testing::thrown_message<qm::MergeError>(
                [&] { qm::merge_shards(spec_, cells_, {shards[0], shards[0], shards[1]}, root_ / "m2"); })
                .find("shard 1/2 given twice: "),
            std::string::npos);
  EXPECT_FALSE(fs::exists(root_ / "m1"));  // a failed merge writes nothing
  EXPECT_FALSE(fs::exists(root_ / "m2"));
  // A shard folder that also holds another shard's cell: the cell is in two shards.
  fs::path doctored = run("s2b", 1, qm::Shard{2, 2});
  {
    std::ifstream in(shards[0] / "shard-1-of-2.json");
    nlohmann::json doc = nlohmann::json::parse(in);
    std::ifstream in2(doctored / "shard-2-of-2.json");
    nlohmann::json doc2 = nlohmann::json::parse(in2);
    doc2["cells"].push_back(doc["cells"][0]);
    std::ofstream(doctored / "shard-2-of-2.json") << doc2.dump();
  }
  try {
    qm::merge_shards(spec_, cells_, {shards[0], doctored}, root_ / "m3");
    FAIL() << "a duplicated cell was merged";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is in two shards"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root_ / "m3"));  // nothing written
  // A manifest with a wrong type is bad input (MergeError), not an internal JSON error.
  std::ofstream(doctored / "shard-2-of-2.json") << R"({"digest": 5, "shard": "2/2", "cells": []})";
  EXPECT_THROW(qm::merge_shards(spec_, cells_, {shards[0], doctored}, root_ / "m4"), qm::MergeError);
}

// A cell that threw is an "error" in every output: the summary tables (summary.md, summary.csv and
// the table printed at the end) said controller_failed, which reads as a controller that rejected
// its input, while results.csv said error.
TEST_F(MatrixRun, ACellThatThrewIsAnErrorInTheSummaryTables) {
  const auto broken = std::find_if(cells_.begin(), cells_.end(), [](const qm::Cell& c) { return c.has_paper; });
  ASSERT_NE(broken, cells_.end());
  broken->flown.duration_s = -1.0;  // the flight's set-up throws
  const fs::path out = run("error", 1);
  const std::vector<qm::CellResult> results = qm::read_cell_results(spec_, cells_, out);
  ASSERT_EQ(results[static_cast<std::size_t>(broken - cells_.begin())].outcome, "error");
  const auto summary = qm::write_outputs(spec_, cells_, results, out);
  const std::string row_start = "| " + broken->variant_id + " | " + broken->controller + " | ";
  EXPECT_NE(summary.summary_markdown.find(row_start + "error |"), std::string::npos) << summary.summary_markdown;
  EXPECT_EQ(summary.summary_markdown.find("controller_failed"), std::string::npos) << summary.summary_markdown;
  std::ifstream csv(out / "summary.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_NE(text.str().find("\n" + broken->variant_id + "," + broken->controller + ",error,"), std::string::npos) << text.str();
  EXPECT_EQ(text.str().find("controller_failed"), std::string::npos) << text.str();
}

// A folder holding another matrix's outputs is refused before anything is flown: a run or merge
// into it left that matrix's report/, traces and cells beside this one's (hunt2 10 of s11).
TEST_F(MatrixRun, AFolderWithAnotherMatrixsOutputsIsRefused) {
  const fs::path out = run("other", 1);
  EXPECT_NO_THROW(qm::check_no_other_matrix(spec_, out));
  const qm::MatrixSpec holds = qm::parse_matrix_file(kData / "holds.yaml", kData);
  ASSERT_NE(holds.name, spec_.name);
  EXPECT_EQ(quadfault::testing::thrown_message<qm::OutputUnusable>([&] { qm::check_no_other_matrix(holds, out); }),
            "the output folder '" + out.string() + "' holds the outputs of another matrix, 'small' (" +
                (out / "results.json").string() + "); this run would leave them beside those of '" + holds.name +
                "': use another folder, or remove it");
  // A shard's folder names its matrix in its manifest.
  const fs::path shard = run("other-shard", 1, qm::Shard{1, 2});
  EXPECT_NO_THROW(qm::check_no_other_matrix(spec_, shard));
  EXPECT_NE(quadfault::testing::thrown_message<qm::OutputUnusable>([&] { qm::check_no_other_matrix(holds, shard); })
                .find("holds the outputs of another matrix, 'small' (" + (shard / "shard-1-of-2.json").string() + ")"),
            std::string::npos);
  // A folder that does not exist yet, or holds none of ours, is fine.
  EXPECT_NO_THROW(qm::check_no_other_matrix(holds, root_ / "not-yet"));
}

// The traces an earlier version of the matrix stored are removed when it stores none, so its cells
// folder holds what the index says; a folder it no longer writes (report/ here) is left as it is,
// with whatever a user put in it.
TEST_F(MatrixRun, TracesTheMatrixNoLongerStoresAreRemovedAndFoldersLeft) {
  const fs::path out = run("stale", 1);
  ASSERT_TRUE(fs::exists(out / "report" / "report.json"));
  ASSERT_TRUE(fs::exists(qm::cell_trace_path(out, cells_[0].id)));
  std::ofstream(out / "report" / "notes.txt") << "mine";
  qm::MatrixSpec no_traces = spec_;
  no_traces.store_traces = false;
  (void)qm::write_outputs(no_traces, cells_, qm::read_cell_results(no_traces, cells_, out), out);
  for (const qm::Cell& cell : cells_) {
    EXPECT_FALSE(fs::exists(qm::cell_trace_path(out, cell.id))) << cell.id;
    EXPECT_TRUE(fs::exists(qm::cell_json_path(out, cell.id))) << cell.id;
  }
  EXPECT_TRUE(fs::exists(out / "report" / "notes.txt"));
  EXPECT_TRUE(fs::exists(out / "report" / "report.json"));
}

// A matrix of the user's own studies (no paper: section) writes sentences where the tables against
// the paper would be empty, and its index says why report/ holds no response plots.
TEST_F(MatrixRun, AMatrixWithoutPaperStudiesSaysSoInsteadOfEmptyTables) {
  for (quadfault::faults::Scenario& s : spec_.scenarios) s.paper.reset();
  cells_ = qm::expand(spec_);
  const fs::path out = run("no-paper", 1);
  const auto files = snapshot(out);
  EXPECT_NE(files.at("summary.md").find("\n\nNo study of this matrix has a paper: section.\n"), std::string::npos)
      << files.at("summary.md");
  EXPECT_NE(files.at("claims.md").find("\n\nNo study of this matrix states a result of the paper (paper.results).\n"),
            std::string::npos)
      << files.at("claims.md");
  EXPECT_NE(files.at("index.md").find("- Response plots: none (report/ holds the studies with a paper: section"),
            std::string::npos)
      << files.at("index.md");
  EXPECT_FALSE(fs::exists(out / "report"));
}

TEST_F(MatrixRun, GatesHoldOrFailWithTheOffendingCells) {
  const fs::path out = run("gates", 2);
  const auto summary = qm::write_outputs(spec_, cells_, qm::read_cell_results(spec_, cells_, out), out);
  std::map<std::string, qm::GateResult> by_name;
  for (const auto& g : summary.gates) by_name[g.name] = g;
  EXPECT_TRUE(by_name["dob-sse"].holds);
  EXPECT_EQ(by_name["dob-sse"].checked, 6);
  EXPECT_TRUE(by_name["no-divergence"].holds);
  EXPECT_EQ(by_name["dob-beats-bs"].checked, 4);  // the paper scenario's 4 variants
  EXPECT_FALSE(by_name["impossible"].holds);
  EXPECT_EQ(by_name["impossible"].failures.size(), 6u);
  EXPECT_FALSE(summary.all_gates_hold);
  std::ifstream junit(out / "junit.xml");
  std::stringstream xml;
  xml << junit.rdbuf();
  EXPECT_NE(xml.str().find("<testcase classname=\"gates\" name=\"impossible\">"), std::string::npos);
  EXPECT_NE(xml.str().find("<testcase classname=\"gates\" name=\"dob-sse\"/>"), std::string::npos);
  EXPECT_NE(xml.str().find("tests=\"16\""), std::string::npos);  // 4 gates + 12 cells
  EXPECT_TRUE(fs::exists(out / "robustness" / "breaking_points.md"));
}

TEST_F(MatrixRun, AFailingCellIsReportedAndIsolated) {
  // A controller variant whose attitude gains make the 500 Hz loop unstable (ka = kr = 300: the
  // continuous loop of about 20 rad/s becomes ~1000 rad/s, far past the sampling limit): the
  // vehicle flips (measured: at t = 0.83 s) and falls to the ground: the flight ends crashed. A
  // lateral component of the step is needed to excite the attitude loop at all. Its cells fail;
  // the others are unaffected.
  qm::MatrixSpec spec = spec_;
  spec.controllers[1].resolved->set("ka_per_s", 300.0);
  spec.controllers[1].resolved->set("kr_s_per_rad", 300.0);
  auto cells = qm::expand(spec);
  for (auto& cell : cells) quadfault::faults::set_parameter(cell.flown, "reference.target_W_m[0]", 1.0);
  const qm::CellRun bad = qm::run_cell(cells[1], spec.digest);
  EXPECT_EQ(bad.result.outcome, "crashed");
  EXPECT_FALSE(bad.result.message.empty());
  EXPECT_FALSE(bad.result.metrics.sse_abs_pct.ok());
  const qm::CellRun good = qm::run_cell(cells[0], spec.digest);
  EXPECT_EQ(good.result.outcome, "completed");
  // A cell that throws during setup becomes an "error" row, not an exception.
  auto broken = cells[2];
  broken.flown.duration_s = -1.0;
  const qm::CellRun error = qm::run_cell(broken, spec.digest);
  EXPECT_EQ(error.result.outcome, "error");
}

TEST_F(MatrixParser, BadFilesNameFileLineAndKey) {
  const std::string head = "name: t\nscenarios: [climb-payload]\n";
  EXPECT_TRUE(says(head + "controllers: [dob]\nbogus: 1\n", "m.yaml:4:1: key 'bogus'"));
  EXPECT_TRUE(says(head + "controllers: [no-such-law]\n", "key 'controllers[0]'"));
  EXPECT_TRUE(says(head + "controllers: [{name: x, base: dob, gains: {c9: 1}}]\n", "key 'controllers[0].gains.c9'"));
  EXPECT_TRUE(says(head + "controllers: [dob]\nsweeps: [{parameter: \"faults[0].mass_kg\", values: [-1]}]\n",
                   "sweeps[0]"));
  EXPECT_TRUE(says(head + "controllers: [dob]\ngates: [{name: g, kind: threshold, metric: nope, max: 1}]\n",
                   "gates[0].metric"));
  EXPECT_TRUE(says("name: t\nscenarios: [nowhere]\ncontrollers: [dob]\n", "m.yaml:2:"));
  // A swept value that breaks another key's rule names that key: climb-payload's payload is at 2 s.
  EXPECT_TRUE(says(head + "controllers: [dob]\nsweeps: [{parameter: duration_s, values: [1]}]\n",
                   "duration_s = 1 in scenario climb-payload: faults[0].onset_s = 2: is not before the end of the flight"));
  EXPECT_TRUE(says(head + "controllers: [dob]\nsweeps: [{parameter: nosuch, values: [1]}]\n",
                   "m.yaml:4:22: key 'sweeps[0].parameter': value 'nosuch': no scenario of the matrix has parameter nosuch"));
  // An empty seeds list (leave it out for the scenarios' own seeds) and empty names are refused.
  EXPECT_TRUE(says(head + "controllers: [dob]\nseeds: []\n", "m.yaml:4:8: key 'seeds': value '[]': an empty list"));
  EXPECT_TRUE(says("name: \"\"\nscenarios: [climb-payload]\ncontrollers: [dob]\n",
                   "m.yaml:1:7: key 'name': value '': an empty name"));
  EXPECT_TRUE(says(head + "controllers: [dob]\ngates: [{name: \"\", kind: no_divergence}]\n",
                   "key 'gates[0].name': value '': an empty name"));
  // A variant does not pass for another registered law, nor for its base's defaults under its
  // base's name; the same name and base without gains is the base itself.
  EXPECT_TRUE(says(head + "controllers: [dob, {name: pid, base: dob, gains: {c2_per_s: 4}}]\n",
                   "m.yaml:3:27: key 'controllers[1].name': value 'pid': 'pid' is a registered controller; a "
                   "variant of 'dob' needs a name of its own"));
  EXPECT_TRUE(says(head + "controllers: [{name: dob, gains: {c2_per_s: 4}}]\n",
                   "key 'controllers[0].name': value 'dob': 'dob' is a registered controller; a variant with its own "
                   "gains needs a name of its own"));
  EXPECT_NO_THROW((void)parse(head + "controllers: [{name: dob, base: dob}]\n"));
  EXPECT_NO_THROW((void)parse(head + "controllers: [{name: dob, gains: {}}]\n"));
  // A scope or a sweep's scenarios left empty is refused (left out, it means every one).
  EXPECT_TRUE(says(head + "controllers: [dob]\ngates: [{name: g, kind: no_divergence, controllers: []}]\n",
                   "key 'gates[0].controllers': value '[]': an empty list; leave controllers out to mean every one"));
  EXPECT_TRUE(says(head + "controllers: [dob]\nsweeps: [{parameter: duration_s, values: [20], scenarios: []}]\n",
                   "key 'sweeps[0].scenarios': value '[]': an empty list; leave scenarios out to mean every one"));
  // A gain out of range is reported at the gain, with its value.
  EXPECT_TRUE(says(head + "controllers: [{name: x, base: dob, gains: {c1p_per_s: -1}}]\n",
                   "m.yaml:3:55: key 'controllers[0].gains.c1p_per_s': value '-1'"));
  // Gains are validated once all are set (map order carries no meaning); a rule across two gains is
  // reported at the gain it belongs to when the file sets it, else at the gains map, with both values.
  EXPECT_NO_THROW((void)parse(head + "controllers: [{name: x, base: dob, gains: {min_thrust_N: 25, max_thrust_N: 30}}]\n"));
  EXPECT_TRUE(says(head + "controllers: [{name: x, base: dob, gains: {max_thrust_N: 20, min_thrust_N: 25}}]\n", "m.yaml:3:58: key 'controllers[0].gains.max_thrust_N': value '20': "
                      "dob.max_thrust_N = 20: must be > min_thrust_N (25)"));
  EXPECT_TRUE(says(head + "controllers: [{name: x, base: dob, gains: {min_thrust_N: 25}}]\n", "m.yaml:3:43: key 'controllers[0].gains': value '{min_thrust_N: 25}': "
                      "dob.max_thrust_N = 22: must be > min_thrust_N (25)"));
  // A gate's scope names only what the matrix has; min <= max; compare needs two controllers; keys
  // the gate's kind does not read are refused, at their value.
  const std::string gate = head + "controllers: [dob, bs]\ngates:\n  - ";
  EXPECT_TRUE(says(gate + "{name: g, kind: no_crash, scenarios: [climb-payload, nope]}\n",
                   "m.yaml:5:58: key 'gates[0].scenarios[1]': value 'nope': scenario 'nope' is not in the matrix"));
  EXPECT_TRUE(says(gate + "{name: g, kind: no_crash, controllers: [bs, nope]}\n",
                   "m.yaml:5:49: key 'gates[0].controllers[1]': value 'nope': controller 'nope' is not in the matrix"));
  EXPECT_TRUE(says(gate + "{name: g, kind: threshold, metric: rmse_m, min: 2, max: 1.5}\n",
                   "m.yaml:5:53: key 'gates[0].min': value '2': is above max (1.5)"));
  EXPECT_NO_THROW((void)parse(gate + "{name: g, kind: threshold, metric: rmse_m, min: 1.5, max: 1.5}\n"));
  EXPECT_TRUE(says(gate + "{name: g, kind: compare, metric: rmse_m, better: bs, worse: bs}\n",
                   "m.yaml:5:65: key 'gates[0].worse': value 'bs': is also better"));
  EXPECT_TRUE(says(gate + "{name: g, kind: no_crash, better: dob}\n", "m.yaml:5:39: key 'gates[0].better': value 'dob': does not apply to a no_crash gate (its keys: name, kind, "
                      "controllers, scenarios, paper_only, nominal_only)"));
  EXPECT_TRUE(says(gate + "{name: g, kind: no_divergence, max: 1}\n", "key 'gates[0].max': value '1': does not apply"));
  EXPECT_TRUE(says(gate + "{name: g, kind: compare, metric: rmse_m, better: dob, worse: bs, controllers: [dob]}\n",
                   "key 'gates[0].controllers': value '[dob]': does not apply to a compare gate"));
  EXPECT_TRUE(says(gate + "{name: g, kind: threshold, metric: rmse_m, max: 1, worse: bs}\n",
                   "key 'gates[0].worse': value 'bs': does not apply to a threshold gate"));
  // Names that reach junit.xml and the terminal hold no control character; values are shown escaped.
  EXPECT_TRUE(says(head + "controllers: [dob]\ngates: [{name: \"g\\e[31m\", kind: no_divergence}]\n",
                   "m.yaml:4:16: key 'gates[0].name': value 'g\\x1b[31m': contains a control character"));
  EXPECT_TRUE(says("name: \"t\\x7f\"\nscenarios: [climb-payload]\ncontrollers: [dob]\n",
                   "m.yaml:1:7: key 'name': value 't\\x7f': contains a control character"));
  EXPECT_TRUE(says(head + "controllers: [{name: \"d\\tx\", base: dob}]\n",
                   "key 'controllers[0].name': value 'd\\x09x'"));
  // The cell count is capped (matrix::kMaxCells) and counted from its factors, without making the cells.
  const std::string sweep = "sweeps: [{parameter: \"faults[0].mass_kg\", range: {from: 0.001, to: 5, step: 0.001}}]\n";
  const std::string two = "controllers: [dob, bs]\n";
  qm::MatrixSpec counted = parse(head + two + "sweeps: [{parameter: \"faults[0].mass_kg\", values: [0.1, 0.2]}]\n");
  counted.sweeps[0].values.resize(5000);
  counted.seeds.resize(10);
  EXPECT_EQ(qm::count_cells(counted).cells, qm::kMaxCells);
  EXPECT_TRUE(says(head + two + sweep + "seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]\n", "m.yaml: key 'cells': value '110000': 5000 scenario points (scenarios x their sweep values) x 11 seeds "
                      "x 2 controllers = 110000 cells, more than the limit of 100000"));
  // Repeated seeds or sweep values would give two cells one id.
  EXPECT_TRUE(says(head + "controllers: [dob]\nseeds: [1, 1]\n", "key 'seeds[1]'"));
  EXPECT_TRUE(says(head + "controllers: [dob]\nsweeps: [{parameter: \"faults[0].mass_kg\", values: [0.1, 0.1]}]\n",
                   "key 'sweeps[0].values[1]'"));
  EXPECT_TRUE(says(head + "controllers: [dob]\nsweeps: [{parameter: \"faults[0].mass_kg\", values: [0.1]},\n"
                           "  {parameter: \"faults[0].mass_kg\", values: [0.1]}]\n", "two sweeps give the same cell"));
}

// Scenario paths and catalogs that are not what they seem are named as what they are (hunt2 16 of s11).
TEST_F(MatrixParser, ScenarioFilesAndCatalogsAreNamedAsWhatTheyAre) {
  const std::string climb = (kData / "climb-payload.yaml").string();
  // One name in two files: both files are named (it said only "named twice").
  fs::copy_file(kData / "climb-payload.yaml", dir_ / "copy.yaml");
  EXPECT_TRUE(says("name: t\nscenarios: [climb-payload, copy.yaml]\ncontrollers: [dob]\n",
                   "m.yaml:2:28: key 'scenarios': value 'copy.yaml': scenario 'climb-payload' named twice: by " + climb +
                       " and " + (dir_ / "copy.yaml").string()));
  // A .yaml path that is a folder, at its entry (it said "key '': cannot read the file").
  fs::create_directory(dir_ / "dir.yaml");
  EXPECT_TRUE(says("name: t\nscenarios: [dir.yaml]\ncontrollers: [dob]\n",
                   "m.yaml:2:13: key 'scenarios[0]': value 'dir.yaml': " + (dir_ / "dir.yaml").string() +
                       " is a folder, not a scenario file"));
  // A catalog that is a file exists: it is not a directory (it said "does not exist").
  EXPECT_TRUE(says("name: t\ncatalog: copy.yaml\nscenarios: all\ncontrollers: [dob]\n", "the catalog is not a directory"));
  // A hidden .*.yaml file is skipped, as *.yaml leaves it; so is a .yml file (only *.yaml is read).
  fs::create_directory(dir_ / "cat");
  fs::copy_file(kData / "climb-payload.yaml", dir_ / "cat" / "climb-payload.yaml");
  std::ofstream(dir_ / "cat" / ".editor-backup.yaml") << "not: [a scenario";
  const qm::MatrixSpec hidden = parse("name: t\ncatalog: cat\nscenarios: all\ncontrollers: [dob]\n");
  ASSERT_EQ(hidden.scenarios.size(), 1u);
  EXPECT_EQ(hidden.scenarios[0].name, "climb-payload");
  fs::copy_file(kData / "hover-jitter.yaml", dir_ / "cat" / "hover.yml");
  EXPECT_EQ(parse("name: t\ncatalog: cat\nscenarios: all\ncontrollers: [dob]\n").scenarios.size(), 1u);
}

TEST_F(MatrixParser, Issue11BadInputIsLocatedAndNothingIsReinterpreted) {
  const std::string head = "name: t\nscenarios: [climb-payload]\n";
  // A count of 1e600 values does not fit any integer: rejected with the count and the limit.
  EXPECT_TRUE(says(head + "controllers: [dob]\nsweeps: [{parameter: \"faults[0].mass_kg\", "
                           "range: {from: 0.01, to: 1e300, step: 1e-300}}]\n", "m.yaml:4:50: key 'sweeps[0].range'"));
  EXPECT_TRUE(says(head + "controllers: [dob]\nsweeps: [{parameter: \"faults[0].mass_kg\", "
                           "range: {from: 0.01, to: 1e300, step: 1e-300}}]\n", "more than the limit of 10000"));
  // Subnormal bounds are numbers like any other (they once threw from std::stod: exit 3).
  const qm::MatrixSpec subnormal = parse(head + "controllers: [dob]\nsweeps: [{parameter: \"faults[0].mass_kg\", "
                                               "range: {from: 5e-321, to: 1e-320, step: 5e-321}}]\n");
  ASSERT_EQ(subnormal.sweeps.at(0).values.size(), 2u);
  EXPECT_EQ(subnormal.sweeps[0].values[0], 5e-321);
  // Controller names follow the scenario names' rule: never empty, file-name safe, bounded.
  EXPECT_TRUE(says(head + "controllers: [{name: '', base: dob}]\n", "m.yaml:3:22: key 'controllers[0].name'"));
  EXPECT_TRUE(says(head + "controllers: [{name: " + std::string(65, 'x') + ", base: dob}]\n", "longer than 64"));
  // A second YAML document is rejected at its line.
  EXPECT_TRUE(says(head + "controllers: [dob]\n---\nname: other\n", "m.yaml:5:1: "));
  // A missing catalog is reported at the matrix's catalog key.
  EXPECT_TRUE(says("name: t\ncatalog: nowhere\nscenarios: all\ncontrollers: [dob]\n", "m.yaml:2:10: key 'catalog'"));
  // A value is echoed at most kMaxShownBytes long, however long it is.
  const std::string huge = message(head + "controllers: [dob]\nbogus: " + std::string(100000, 'v') + "\n");
  EXPECT_NE(huge.find("key 'bogus'"), std::string::npos);
  EXPECT_LT(huge.size(), 2000u);
}

TEST_F(MatrixRun, MergeChecksEveryCellsDigestBeforeWritingAnything) {
  const fs::path s1 = run("s1", 1, qm::Shard{1, 2});
  const fs::path s2 = run("s2", 1, qm::Shard{2, 2});
  // One cell of shard 2 from another version of the matrix: its digest differs.
  const std::string id = qm::select_shard(cells_, qm::Shard{2, 2}).front()->id;
  std::ifstream in(qm::cell_json_path(s2, id));
  nlohmann::json cell = nlohmann::json::parse(in);
  cell["digest"] = "0000000000000000";
  std::ofstream(qm::cell_json_path(s2, id)) << cell.dump(2) << "\n";
  const fs::path out = root_ / "merged";
  try {
    qm::merge_shards(spec_, cells_, {s1, s2}, out);
    ADD_FAILURE() << "merged a cell of another matrix version";
  } catch (const qm::MergeError& e) {
    EXPECT_NE(std::string(e.what()).find(id), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

// A shard manifest that is a folder (it read as exit 3, "basic_filebuf::underflow") or a FIFO (the
// read blocked for ever) is refused by name.
TEST_F(MatrixRun, AManifestThatIsNotARegularFileIsRefused) {
  const fs::path s1 = run("fifo-s1", 1, qm::Shard{1, 2});
  const fs::path s2 = run("fifo-s2", 1, qm::Shard{2, 2});
  const fs::path manifest = s2 / qm::shard_manifest_name(qm::Shard{2, 2});
  fs::remove(manifest);
  fs::create_directory(manifest);
  const std::string expected = manifest.string() + ": is not a regular file";
  EXPECT_EQ(quadfault::testing::thrown_message<qm::MergeError>(
                [&] { qm::merge_shards(spec_, cells_, {s1, s2}, root_ / "fifo-merged"); }),
            expected);
  fs::remove(manifest);
  ASSERT_EQ(::mkfifo(manifest.c_str(), 0644), 0);
  EXPECT_EQ(quadfault::testing::thrown_message<qm::MergeError>(
                [&] { qm::merge_shards(spec_, cells_, {s1, s2}, root_ / "fifo-merged"); }),
            expected);
  EXPECT_FALSE(fs::exists(root_ / "fifo-merged"));
}

// A manifest's own content is named as such: its shard key (it was called --shard), a shard that is
// not the one its file name says, a cell listed twice in one manifest (it said "in two shards: m1 and m1").
TEST_F(MatrixRun, AManifestsContentIsNamedInItsErrors) {
  const fs::path s1 = run("manifest-s1", 1, qm::Shard{1, 2});
  const fs::path s2 = run("manifest-s2", 1, qm::Shard{2, 2});
  const fs::path file = s2 / qm::shard_manifest_name(qm::Shard{2, 2});
  std::ifstream in(file);
  const nlohmann::json pristine = nlohmann::json::parse(in);
  const auto merged_with = [&](const nlohmann::json& manifest) {
    std::ofstream(file) << manifest.dump(2) << "\n";
    return quadfault::testing::thrown_message<qm::MergeError>(
        [&] { qm::merge_shards(spec_, cells_, {s1, s2}, root_ / "manifest-merged"); });
  };
  nlohmann::json edited = pristine;
  edited["shard"] = "3/2";
  EXPECT_EQ(merged_with(edited), file.string() + ": key 'shard': value '3/2': need 1 <= K <= N");
  edited["shard"] = "1/2";
  EXPECT_EQ(merged_with(edited), file.string() + ": key 'shard': value '1/2': the file's name is that of another shard");
  // The manifest records the matrix and the plant, so a shard of another one says which (both
  // are in the digest, which said only "digest differs").
  EXPECT_EQ(pristine["matrix"], spec_.name);
  EXPECT_EQ(pristine["plant"], "bullet");
  edited = pristine;
  edited["plant"] = "reference";
  EXPECT_EQ(merged_with(edited), file.string() + ": key 'plant': value 'reference': flown on another plant than this "
                                                 "merge's bullet (merge with the shards' --plant)");
  edited = pristine;
  edited["matrix"] = "other";
  EXPECT_EQ(merged_with(edited), file.string() + ": key 'matrix': value 'other': written for another matrix (this one is 'small')");
  edited.erase("plant");
  EXPECT_EQ(merged_with(edited), file.string() + ": not a shard manifest of this version of quadfault (needs strings matrix, plant, digest and shard, a list of "
                                                 "cell ids)");
  edited = pristine;
  edited["cells"].push_back(edited["cells"][0]);
  EXPECT_EQ(merged_with(edited), "cell " + edited["cells"][0].get<std::string>() + " is listed twice in the manifest of " +
                                     s2.string());
  // A shard folder that is not there, or not a folder (it said "found 0" manifests).
  for (const fs::path& shard : {root_ / "no-such-shard", file})
    EXPECT_EQ(quadfault::testing::thrown_message<qm::MergeError>(
                  [&] { qm::merge_shards(spec_, cells_, {s1, shard}, root_ / "manifest-merged"); }),
              shard.string() + (shard == file ? ": is not a folder" : ": does not exist") + ", expected a shard's output folder");
  EXPECT_FALSE(fs::exists(root_ / "manifest-merged"));
}

// A cell file whose identity was edited (its digest and id kept) is read as what it is: a corrupt
// file, exit 2 naming the field, before resume flies or merge copies anything. It once reached the
// outputs: an unknown scenario threw map::at (exit 3), has_paper on a study without a paper section
// read an empty optional, a forged controller made a row of its own (exit 0).
TEST_F(MatrixRun, AnEditedCellIdentityIsACorruptCellFile) {
  const fs::path s1 = run("edited-s1", 1, qm::Shard{1, 2});
  const fs::path s2 = run("edited-s2", 1, qm::Shard{2, 2});
  const qm::Cell& cell = *qm::select_shard(cells_, qm::Shard{2, 2}).front();
  std::ifstream in(qm::cell_json_path(s2, cell.id));
  const nlohmann::json pristine = nlohmann::json::parse(in);
  const std::pair<const char*, nlohmann::json> edits[] = {
      {"scenario", "nosuch"}, {"controller", "nosuch"}, {"has_paper", !cell.has_paper}, {"seed", cell.seed + 1}};
  for (const auto& [key, value] : edits) {
    nlohmann::json edited = pristine;
    edited[key] = value;
    std::ofstream(qm::cell_json_path(s2, cell.id)) << edited.dump(2) << "\n";
    const std::string expected = fmt::format("{}: key '{}': value '{}'", qm::cell_json_path(s2, cell.id).string(), key,
                                             value.is_string() ? value.get<std::string>() : value.dump());
    qm::RunOptions resume;
    resume.out_dir = s2;
    resume.shard = qm::Shard{2, 2};
    const std::string resumed =
        quadfault::testing::thrown_message<qm::CorruptCellFile>([&] { (void)qm::run_cells(spec_, cells_, resume); });
    EXPECT_TRUE(resumed.starts_with(expected)) << resumed;
    const fs::path out = root_ / "edited-merged";
    const std::string merged =
        quadfault::testing::thrown_message<qm::MergeError>([&] { qm::merge_shards(spec_, cells_, {s1, s2}, out); });
    EXPECT_TRUE(merged.starts_with(expected)) << merged;
    EXPECT_FALSE(fs::exists(out)) << key;
  }
}

// Every field of a cell file is read as what the runner writes, or named with its value: a sample
// count beyond any trace (1e300 was cast to int: undefined behaviour), a negative seed (it wrapped
// to 2^64 - 1), a text where a number goes (the message named no key).
TEST_F(MatrixRun, ACellFileFieldOutsideWhatTheRunnerWritesIsNamed) {
  const fs::path done = run("fields", 1, qm::Shard{1, 1});
  const qm::Cell& cell = cells_.front();
  std::ifstream in(qm::cell_json_path(done, cell.id));
  const nlohmann::json pristine = nlohmann::json::parse(in);
  const std::pair<nlohmann::json::json_pointer, nlohmann::json> edits[] = {
      {nlohmann::json::json_pointer("/sample_count"), 1e300},
      {nlohmann::json::json_pointer("/sample_count"), -5},
      {nlohmann::json::json_pointer("/seed"), -1},
      {nlohmann::json::json_pointer("/end_time_s"), "soon"},
      {nlohmann::json::json_pointer("/metrics/rmse_m/value"), "big"}};
  const std::string messages[] = {"key 'sample_count': value '1e+300': must be a whole number in [0, 1000001]",
                                  "key 'sample_count': value '-5': must be a whole number in [0, 1000001]",
                                  "key 'seed': value '-1': must be a whole number in [0, 2^64)",
                                  "key 'end_time_s': value '\"soon\"': must be a finite time >= 0",
                                  "key 'value': value '\"big\"': must be a finite number"};
  for (std::size_t i = 0; i < std::size(edits); ++i) {
    nlohmann::json edited = pristine;
    edited[edits[i].first] = edits[i].second;
    std::ofstream(qm::cell_json_path(done, cell.id)) << edited.dump(2) << "\n";
    qm::RunOptions resume;
    resume.out_dir = done;
    resume.shard = qm::Shard{1, 1};
    const std::string message =
        quadfault::testing::thrown_message<qm::CorruptCellFile>([&] { (void)qm::run_cells(spec_, cells_, resume); });
    EXPECT_NE(message.find(messages[i]), std::string::npos) << message;
  }
}

namespace {
/// The pid of a process that has ended (forked, exited, reaped): a killed run's pid.
pid_t ended_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}
}  // namespace

TEST_F(MatrixRun, ResumeRemovesTheTemporaryFilesOfEveryOutput) {
  // What kill -9 in the output phase leaves: temporary files beside tables and plots, named by the
  // killed run's pid.
  const fs::path done = run("done", 1);
  const auto before = snapshot(done);
  const std::string dead = std::to_string(ended_pid());
  for (const fs::path& leftover : {done / ("results.md.tmp-" + dead + "-0"), done / "robustness" / ("x.svg.tmp-" + dead + "-4"),
                                  done / "cells" / ("a.json.tmp-" + dead + "-2")})
    std::ofstream(leftover) << "partial";
  qm::remove_temporary_files(done);
  EXPECT_EQ(snapshot(done), before);
  EXPECT_TRUE(qm::is_temporary_file_name("gates.md.tmp-4242-17"));
  EXPECT_FALSE(qm::is_temporary_file_name("notes.tmp-draft.md"));
}

// A run into A must not take the files of a run into A/sub (it did: that run then failed to rename
// its temporary, exit 3), nor those of another process that still runs (a `fly -o A/x.csv`; here
// the test's parent, ctest). A file under this process's own pid is an earlier process's: it goes.
TEST_F(MatrixRun, ResumeLeavesTheTemporaryFilesOfLiveWritersAndNestedRuns) {
  const fs::path done = run("outer", 1);
  const std::string dead = std::to_string(ended_pid()), live = std::to_string(::getppid());
  fs::create_directories(done / "sub" / "cells");
  std::ofstream(done / "sub" / ".quadfault.lock");
  const fs::path nested = done / "sub" / "cells" / ("a.json.tmp-" + dead + "-1");
  const fs::path writing = done / ("trace.csv.tmp-" + live + "-3");
  const fs::path stale = done / ("trace.csv.tmp-" + dead + "-3");
  const fs::path own_pid = done / ("trace.csv.tmp-" + std::to_string(::getpid()) + "-0");
  for (const fs::path& file : {nested, writing, stale, own_pid}) std::ofstream(file) << "partial";
  qm::remove_temporary_files(done);
  EXPECT_TRUE(fs::exists(nested));
  EXPECT_TRUE(fs::exists(writing));
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(own_pid));
}

// junit.xml cannot hold a control character other than tab, LF and CR (XML 1.0): a cell message
// with one (a plugin's exception text) is written escaped, the other text as it was.
TEST(Junit, ControlCharactersAreEscaped) {
  qm::CellResult r;
  r.id = "s~c";
  r.scenario = "s";
  r.outcome = "error";
  r.message = std::string("boom\x01\x1b[31m & <\n\tdone");
  const std::string xml = qm::junit_xml("m", {}, {r});
  EXPECT_NE(xml.find("boom\\x01\\x1b[31m &amp; &lt;\n\tdone</failure>"), std::string::npos) << xml;
  EXPECT_EQ(std::count_if(xml.begin(), xml.end(), [](char c) { return c != '\n' && c != '\t' && quadfault::core::is_control_character(c); }), 0);
}

// --shard K/N takes two whole decimal counts: no sign, space or trailing text, as a shell script
// that builds "$i/$n" would write them; anything else is refused, not read as the nearest number.
TEST(ParseShard, TakesTwoWholeCountsAndNothingElse) {
  const qm::Shard two_of_four = qm::parse_shard("2/4");
  EXPECT_EQ(two_of_four.index, 2);
  EXPECT_EQ(two_of_four.count, 4);
  for (const std::string text : {" 1/3", "+1/3", "1/ 3", "1/3 ", "1/+3", "-1/3", "1/3x", "1", "/3", "1/", "",
                                 "1/2/3", "99999999999/99999999999"})
    EXPECT_EQ(quadfault::testing::thrown_message<std::invalid_argument>([&] { (void)qm::parse_shard(text); }),
              "--shard '" + text + "': expected K/N, e.g. 2/4")
        << text;
  for (const std::string text : {"0/3", "4/3", "1/0"})
    EXPECT_EQ(quadfault::testing::thrown_message<std::invalid_argument>([&] { (void)qm::parse_shard(text); }),
              "--shard '" + text + "': need 1 <= K <= N")
        << text;
  // 2147483647 shards of a 4-cell matrix were accepted: shards no merge could complete.
  EXPECT_NO_THROW((void)qm::parse_shard("1/100000"));
  EXPECT_EQ(quadfault::testing::thrown_message<std::invalid_argument>([&] { (void)qm::parse_shard("1/100001"); }),
            "--shard '1/100001': need N <= 100000, the most cells a matrix may have");
}

// JSON holds no infinity: nlohmann writes an infinite metric as null, which the cell reader then
// refused as a corrupt file on every run, --no-resume too. The writer says what it is instead.
TEST(CellFile, AnOkMetricThatIsNotFiniteIsRefusedAsABug) {
  qm::CellResult r;
  r.id = "climb~dob";
  r.outcome = "completed";
  r.metrics.sse_abs_pct = quadfault::reports::Metric::of(std::numeric_limits<double>::infinity());
  EXPECT_EQ(quadfault::testing::thrown_message<std::logic_error>([&] { (void)qm::to_json(r); }),
            "metric 'sse_abs_pct' is inf with status ok; a measured metric must be finite");
  r.metrics.sse_abs_pct = quadfault::reports::Metric::of(2.5);
  EXPECT_EQ(qm::to_json(r)["metrics"]["sse_abs_pct"]["value"], 2.5);
}

// The matrix fuzz target (tests/fuzz) mutates with tests/fuzz/matrix.dict: a controller or a gate
// metric missing from it is reached only by chance.
TEST(FuzzDictionary, TheMatrixDictionaryHoldsEveryControllerAndGateMetric) {
  std::ifstream in(std::string(QUADFAULT_SOURCE_DIR) + "/tests/fuzz/matrix.dict");
  const std::string dict((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(dict.empty());
  std::vector<std::string> words = quadfault::core::controller_names();
  for (const auto& c : quadfault::reports::kMetricColumns) words.emplace_back(c.key);
  for (const auto& c : quadfault::reports::kTrackingColumns) words.push_back("tracking." + std::string(c.key));
  for (const std::string& word : words)
    EXPECT_NE(dict.find("\n\"" + word + "\"\n"), std::string::npos) << '"' << word << "\" is not in tests/fuzz/matrix.dict";
}
