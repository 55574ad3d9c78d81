// bench_table end to end (bench/run.sh's Markdown report): bad input is exit 2 with the file, the entry
// and the field named and nothing written (it was exit 1, the project's "a gate failed", or CLI11's
// 105 and 106, with nlohmann's bare message), and an --out that is one of its inputs is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "report_files.hpp"
#include "tool_runner.hpp"

namespace {

namespace fs = std::filesystem;
using namespace quadfault::bench::testing;  // quoted, Result, run_command, ToolTest
using quadfault::reports::testing::read;

const fs::path kTargets = fs::path(QUADFAULT_SOURCE_DIR) / "bench" / "targets.json";

Result run_table(const std::string& args) { return run_command(quoted(QUADFAULT_BENCH_TABLE) + " " + args + " 2>&1"); }

/// One repetition of a benchmark as Google Benchmark writes it, with `fields` (JSON members) after
/// the name.
std::string entry(const std::string& name, const std::string& fields) {
  return R"({"name": ")" + name + R"(", "run_name": ")" + name + R"(", "run_type": "iteration", )" + fields + "}";
}

using BenchTable = ToolTest;

TEST_F(BenchTable, BadInputNamesTheFileEntryAndField) {
  const std::pair<std::string, std::string> cases[] = {
      {R"({"benchmarks": [)" + entry("BM_A", R"("real_time": "fast", "cpu_time": 1)") + "]}",
       "in.json: benchmarks[0]: field 'real_time' is not a number: \"fast\""},
      {R"({"benchmarks": [)" + entry("BM_A", R"("cpu_time": 1)") + "]}", "in.json: benchmarks[0]: field 'real_time' is missing"},
      // bench_compare refuses these too: a time of 0 or below is no benchmark's (it read "-5 ns ... yes").
      {R"({"benchmarks": [)" + entry("BM_A", R"("real_time": 1, "cpu_time": -5)") + "]}",
       "in.json: benchmarks[0]: field 'cpu_time' is not a positive time: -5"},
      {R"({"benchmarks": [)" + entry("BM_A", R"("real_time": 0, "cpu_time": 1)") + "]}",
       "in.json: benchmarks[0]: field 'real_time' is not a positive time: 0"},
      {R"({"benchmarks": [)" + entry("BM_A", R"("real_time": 1, "cpu_time": 1, "time_unit": "h")") + "]}",
       "in.json: benchmarks[0]: field 'time_unit' is not ns, us, ms or s: \"h\""},
      {R"({"benchmarks": [)" + entry("BM_A", R"("real_time": 1, "cpu_time": 1, "threads": "two")") + "]}",
       "in.json: benchmarks[0]: field 'threads' is not an integer: \"two\""},
      // Only a mean: nothing to take a median from (it was "map::at").
      {R"({"benchmarks": [{"name": "BM_A_mean", "run_name": "BM_A", "run_type": "aggregate", "aggregate_name": "mean",
           "real_time": 1, "cpu_time": 1}]})",
       "in.json: BM_A: no repetition and no \"median\" aggregate to take its median from"},
      {R"({"context": {}})", "in.json: no \"benchmarks\" array"},
      {R"({"context": {"num_cpus": "2"}, "benchmarks": []})", "in.json: context: field 'num_cpus' is not a number: \"2\""},
      {R"({"benchmarks": [)", "in.json: not JSON"},
  };
  const fs::path out = dir_ / "bench.md";
  for (const auto& [json, message] : cases) {
    std::ofstream(dir_ / "in.json") << json;
    const Result r = run_table("--targets " + quoted(kTargets) + " --out " + quoted(out) + " " + quoted(dir_ / "in.json"));
    EXPECT_EQ(r.exit_code, 2) << json << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << message << " in:\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << json;
  }
}

TEST_F(BenchTable, BadTargetsNameTheRowAndField) {
  std::ofstream(dir_ / "in.json") << R"({"benchmarks": [)" + entry("BM_A", R"("real_time": 1, "cpu_time": 1)") + "]}";
  const std::pair<std::string, std::string> cases[] = {
      {R"({"targets": [{"row": "a", "benchmark": "BM_A", "bound": "30"}]})", "targets.json: targets[0]: field 'bound' is not a number: \"30\""},
      {R"({"targets": [{"row": "a", "benchmark": "BM_A"}, {"benchmark": "BM_A"}]})", "targets.json: targets[1]: field 'row' is missing"},
      {R"({"targets": [{"row": "a", "benchmark": "BM_A", "op": "<"}]})", "targets.json: targets[0]: field 'op' is not <= or >=: \"<\""},
      {R"({"targets": [{"row": "a", "benchmark": "BM_A", "unit": "KiB"}]})",
       "targets.json: targets[0]: field 'unit' is not ns, us, ms or s (the value is a time): \"KiB\""},
      {R"({"rows": []})", "targets.json: no \"targets\" array"},
  };
  for (const auto& [json, message] : cases) {
    std::ofstream(dir_ / "targets.json") << json;
    const Result r = run_table("--targets " + quoted(dir_ / "targets.json") + " --out " + quoted(dir_ / "bench.md") + " " +
                               quoted(dir_ / "in.json"));
    EXPECT_EQ(r.exit_code, 2) << json << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << message << " in:\n" << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "bench.md")) << json;
  }
}

TEST_F(BenchTable, BadCommandLineIsExitTwo) {
  std::ofstream(dir_ / "in.json") << R"({"benchmarks": []})";
  const Result missing = run_table("--targets " + quoted(dir_ / "nowhere.json") + " --out " + quoted(dir_ / "x.md") + " " +
                                   quoted(dir_ / "in.json"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;  // CLI11's 105
  EXPECT_NE(missing.output.find("nowhere.json"), std::string::npos) << missing.output;
  const Result no_out = run_table("--targets " + quoted(kTargets) + " " + quoted(dir_ / "in.json"));
  EXPECT_EQ(no_out.exit_code, 2) << no_out.output;  // CLI11's 106
  EXPECT_NE(no_out.output.find("--out"), std::string::npos) << no_out.output;
}

// An --out that is one of the inputs, a benchmark JSON or the targets file (a slip such as
// --out bench/targets.json), replaced it with Markdown; refused, as bench_compare refuses it.
TEST_F(BenchTable, OutThatIsAnInputIsRefused) {
  std::ofstream(dir_ / "in.json") << R"({"benchmarks": [)" + entry("BM_A", R"("real_time": 1, "cpu_time": 1)") + "]}";
  fs::copy_file(kTargets, dir_ / "targets.json");
  for (const char* input : {"in.json", "targets.json"}) {
    const std::string before = read(dir_ / input);
    const Result r = run_table("--targets " + quoted(dir_ / "targets.json") + " --out " + quoted(dir_ / input) + " " +
                               quoted(dir_ / "in.json"));
    EXPECT_EQ(r.exit_code, 2) << input << "\n" << r.output;
    EXPECT_NE(r.output.find("is the input " + (dir_ / input).string() + "; refusing to overwrite an input"), std::string::npos)
        << r.output;
    EXPECT_EQ(read(dir_ / input), before) << input;
  }
}

// A symlink or a device at --out is refused, not replaced by a regular file (as root, --out
// /dev/stdout turned the link into a file), with the CLI's rule: here a symlink to a file of the
// user's, which keeps its bytes.
TEST_F(BenchTable, OutThatIsASymlinkIsRefused) {
  std::ofstream(dir_ / "in.json") << R"({"benchmarks": [)" + entry("BM_A", R"("real_time": 1, "cpu_time": 1)") + "]}";
  std::ofstream(dir_ / "mine.md") << "mine";
  fs::create_symlink(dir_ / "mine.md", dir_ / "link.md");
  const Result r = run_table("--targets " + quoted(kTargets) + " --out " + quoted(dir_ / "link.md") + " " +
                             quoted(dir_ / "in.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("exists and is not a regular file"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.md"));
  EXPECT_EQ(read(dir_ / "mine.md"), "mine");
}

// A name in two input files took the later file's values for both, silently; refused as bench_compare
// refuses it, naming the first file.
TEST_F(BenchTable, ANameInTwoInputFilesIsRefused) {
  for (const char* file : {"a.json", "b.json"})
    std::ofstream(dir_ / file) << R"({"benchmarks": [)" + entry("BM_A", R"("real_time": 1, "cpu_time": 1)") + "]}";
  const Result r = run_table("--targets " + quoted(kTargets) + " --out " + quoted(dir_ / "bench.md") + " " +
                             quoted(dir_ / "a.json") + " " + quoted(dir_ / "b.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("b.json: benchmarks[0]: benchmark 'BM_A' is also in " + (dir_ / "a.json").string()),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "bench.md"));
}

// A good run: its row in the table of medians, with a '|' in the name escaped (it split the row).
TEST_F(BenchTable, GoodRunIsWritten) {
  std::ofstream(dir_ / "in.json") << R"({"benchmarks": [)" + entry("BM_A|x", R"("real_time": 2, "cpu_time": 1.5)") + "]}";
  const fs::path out = dir_ / "bench.md";
  const Result r = run_table("--targets " + quoted(kTargets) + " --out " + quoted(out) + " " + quoted(dir_ / "in.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read(out);
  EXPECT_NE(md.find("| BM_A\\|x | 1 | 2 ns | 1.5 ns | - | 1 |  |\n"), std::string::npos) << md;
}

}  // namespace
