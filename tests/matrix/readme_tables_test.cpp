// The README's two tables of results are the matrices' numbers (they were copied by hand and could
// go stale: the newcomer's N15). Each table stands between <!-- NAME --> and <!-- /NAME --> in
// README.md; the matrices are flown here in the Bullet plant, as the README's commands fly them.
// After a change that moves a number, run the command the README gives above the table and copy.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/matrix/aggregate.hpp"
#include "quadfault/matrix/cell_runner.hpp"
#include "quadfault/matrix/cells.hpp"
#include "quadfault/matrix/matrix_parser.hpp"
#include "quadfault/reports/detail/parallel_for.hpp"
#include "table_readers.hpp"

namespace quadfault::matrix {
namespace {

namespace fs = std::filesystem;
using Key = std::pair<std::string, std::string>;  // scenario, controller

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The README's text between <!-- name --> and <!-- /name --> ("" when a marker is missing).
std::string readme_block(const std::string& name) {
  const std::string readme = read_text(fs::path(QUADFAULT_SOURCE_DIR) / "README.md");
  const std::string open = "<!-- " + name + " -->", close = "<!-- /" + name + " -->";
  const auto begin = readme.find(open), end = readme.find(close);
  if (begin == std::string::npos || end == std::string::npos || end < begin) return "";
  return readme.substr(begin + open.size(), end - begin - open.size());
}

MatrixSpec matrix_file(const std::string& name) {
  const fs::path root(QUADFAULT_SOURCE_DIR);
  MatrixSpec spec = parse_matrix_file(root / "reports/matrices" / name, root / "faults/catalog");
  spec.store_traces = false;  // the tables need the metrics only
  return spec;
}

/// Every cell of `cells` flown (on the machine's cores), in the order of `cells`.
std::vector<CellResult> fly(const MatrixSpec& spec, const std::vector<Cell>& cells) {
  std::vector<CellResult> results(cells.size());
  reports::parallel_for(cells.size(), 0, [&](std::size_t i) { results[i] = run_cell(cells[i], spec.digest).result; });
  return results;
}

// The CI matrices compare every law (.ci/run flies them and gates on them): a registered law that
// one of them leaves out would be missing from every table, ranking and gate without a word. A new
// law goes into their controllers: lines, and then into the README tables these tests compare. The
// matrices are the ones .ci/run names ("matrix run reports/matrices/NAME.yaml"), so a new CI
// matrix is held to it too.
TEST(ReadmeTables, TheCiMatricesFlyEveryRegisteredLaw) {
  const std::string ci = read_text(fs::path(QUADFAULT_SOURCE_DIR) / ".ci" / "run");
  std::vector<std::string> files;
  const std::regex run_line(R"(matrix run reports/matrices/([a-z0-9_-]+\.yaml))");
  for (auto it = std::sregex_iterator(ci.begin(), ci.end(), run_line); it != std::sregex_iterator(); ++it)
    files.push_back((*it)[1]);
  EXPECT_GE(files.size(), 6u) << ".ci/run names fewer matrices than the six it flew when this test was written";
  for (const std::string& file : files) {
    const MatrixSpec spec = matrix_file(file);
    std::set<std::string> flown;
    for (const ControllerVariant& c : spec.controllers) flown.insert(c.base);
    for (const std::string& law : core::controller_names())
      EXPECT_TRUE(flown.contains(law)) << "reports/matrices/" << file << " does not fly the registered law '" << law
                                       << "': add it to its controllers: line";
  }
}

/// How the README prints a percentage.
std::string two_decimals(double value) { return fmt::format("{:.2f}", value); }

// The baselines table: the SSE (% of the step) of every study and controller of
// reports/matrices/baselines.yaml, the mean over its seeds 1-3. The study column starts with the
// scenario's name; the header names the controllers in the matrix's order.
TEST(ReadmeTables, TheBaselinesTableIsTheBaselinesMatrixMeanOverSeeds) {
  const MatrixSpec spec = matrix_file("baselines.yaml");
  const std::vector<Cell> cells = expand(spec);
  const std::vector<CellResult> results = fly(spec, cells);
  std::map<Key, std::vector<double>> sse;
  for (const CellResult& r : results) {
    ASSERT_TRUE(r.metrics.sse_abs_pct.ok()) << r.id << ": " << r.outcome;
    sse[{r.scenario, r.controller}].push_back(*r.metrics.sse_abs_pct.value());
  }
  const auto lines = testing::markdown_table_lines(readme_block("baselines-table"));
  ASSERT_FALSE(lines.empty()) << "no table between <!-- baselines-table --> and <!-- /baselines-table -->";
  std::vector<std::string> controllers(lines[0].begin() + 1, lines[0].end());
  std::vector<std::string> expected_controllers;
  for (const ControllerVariant& c : spec.controllers) expected_controllers.push_back(c.name);
  EXPECT_EQ(lines[0].front(), "study");
  EXPECT_EQ(controllers, expected_controllers);
  std::set<std::string> studies;
  for (std::size_t row = 1; row < lines.size(); ++row) {
    const std::string study = lines[row][0].substr(0, lines[row][0].find(' '));
    studies.insert(study);
    ASSERT_EQ(lines[row].size(), lines[0].size()) << study;
    for (std::size_t c = 0; c < controllers.size(); ++c) {
      const std::vector<double>& values = sse[{study, controllers[c]}];
      ASSERT_EQ(values.size(), spec.seeds.size()) << study << " / " << controllers[c];
      double sum = 0.0;
      for (const double v : values) sum += v;
      EXPECT_EQ(lines[row][c + 1], two_decimals(sum / static_cast<double>(values.size())))
          << study << " / " << controllers[c];
    }
  }
  std::set<std::string> scenarios;
  for (const auto& s : spec.scenarios) scenarios.insert(s.name);
  EXPECT_EQ(studies, scenarios) << "the table has a row for every study of the matrix, and no other";
}

/// The claims.csv rows (claims.hpp's judgement) of the flown cells, by scenario and controller.
std::map<Key, std::map<std::string, std::string>> claims_of(const MatrixSpec& spec, const std::vector<Cell>& cells,
                                                            const std::vector<CellResult>& results) {
  const fs::path out = fs::temp_directory_path() / ("quadfault-readme-tables-" + std::to_string(::getpid()));
  fs::remove_all(out);
  (void)write_outputs(spec, cells, results, out);
  std::map<Key, std::map<std::string, std::string>> claims;
  for (auto& row : testing::parse_csv(read_text(out / "claims.csv")))
    claims[{row.at("scenario_id"), row.at("controller")}] = row;
  fs::remove_all(out);
  return claims;
}

const std::regex kDecimal(R"([0-9]+\.[0-9]+)");  // leftmost, longest: "10.50" is one number, not "0.50"

/// The measured numbers of a claim's reason as it prints them: every decimal but the thresholds,
/// the band's ("2.00 % band") and the claim's time (claim_within_s, "<= 3.00 s").
std::set<std::string> measured_numbers(const std::map<std::string, std::string>& claim) {
  const std::string& reason = claim.at("reason");
  const std::string& within = claim.at("claim_within_s");
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(reason.begin(), reason.end(), kDecimal); it != std::sregex_iterator(); ++it) {
    const bool band = reason.compare(static_cast<std::size_t>(it->position() + it->length()), 7, " % band") == 0;
    const bool time = !within.empty() && it->str() == two_decimals(std::stod(within));
    if (!band && !time) out.insert(it->str());
  }
  return out;
}

/// A paper column and its "reproduced" column against the claim: the paper's words, the verdict
/// (claims.csv's verdict with a space for the underscore), and every number in the verdict's
/// brackets one the claim measured (measured_numbers). No claim: "-" and nothing.
void expect_claim(const std::string& paper, const std::string& verdict,
                  const std::map<std::string, std::string>* claim, const std::string& where) {
  if (claim == nullptr) {
    EXPECT_EQ(paper, "-") << where;
    EXPECT_EQ(verdict, "") << where;
    return;
  }
  EXPECT_EQ(paper, claim->at("paper_figure")) << where;
  std::string word = claim->at("verdict");
  std::replace(word.begin(), word.end(), '_', ' ');
  EXPECT_TRUE(verdict == word || verdict.starts_with(word + " (")) << where << ": '" << verdict << "', claims.csv: " << word;
  const std::set<std::string> measured = measured_numbers(*claim);
  for (auto it = std::sregex_iterator(verdict.begin(), verdict.end(), kDecimal); it != std::sregex_iterator(); ++it)
    EXPECT_EQ(measured.count(it->str()), 1u)
        << where << ": " << it->str() << " is not a measured number of the reason '" << claim->at("reason") << "'";
}

// The paper table: per study of reports/matrices/paper.yaml, the SSE of dob, bs and bs-hi
// (columns 2, 5, 8), and for dob and bs the paper's claim (3, 6) and its verdict (4, 7).
TEST(ReadmeTables, TheReproductionTableIsThePaperMatrix) {
  const MatrixSpec spec = matrix_file("paper.yaml");
  std::vector<Cell> cells;
  for (const Cell& c : expand(spec))
    if (c.controller == "dob" || c.controller == "bs" || c.controller == "bs-hi")
      cells.push_back(c);
  const std::vector<CellResult> results = fly(spec, cells);
  std::map<Key, double> sse;
  for (const CellResult& r : results) {
    ASSERT_TRUE(r.metrics.sse_abs_pct.ok()) << r.id << ": " << r.outcome;
    sse[{r.scenario, r.controller}] = *r.metrics.sse_abs_pct.value();
  }
  const auto claims = claims_of(spec, cells, results);
  const auto claim = [&](const std::string& study, const std::string& controller) {
    const auto it = claims.find({study, controller});
    return it == claims.end() ? nullptr : &it->second;
  };
  const auto lines = testing::markdown_table_lines(readme_block("repro-table"));
  ASSERT_FALSE(lines.empty()) << "no table between <!-- repro-table --> and <!-- /repro-table -->";
  std::set<std::string> studies;
  for (std::size_t row = 1; row < lines.size(); ++row) {
    const std::vector<std::string>& cell = lines[row];
    ASSERT_EQ(cell.size(), 8u) << cell[0];
    const std::string& study = cell[0];
    studies.insert(study);
    ASSERT_EQ(sse.count({study, "dob"}), 1u) << study << " is not a study of the paper matrix";
    EXPECT_EQ(cell[1], two_decimals(sse[{study, "dob"}])) << study << " / dob";
    expect_claim(cell[2], cell[3], claim(study, "dob"), study + " / dob");
    EXPECT_EQ(cell[4], two_decimals(sse[{study, "bs"}])) << study << " / bs";
    expect_claim(cell[5], cell[6], claim(study, "bs"), study + " / bs");
    EXPECT_EQ(cell[7], two_decimals(sse[{study, "bs-hi"}])) << study << " / bs-hi";
  }
  std::set<std::string> scenarios;
  for (const auto& s : spec.scenarios) scenarios.insert(s.name);
  EXPECT_EQ(studies, scenarios) << "the table has a row for every study of the matrix, and no other";
}

}  // namespace
}  // namespace quadfault::matrix
