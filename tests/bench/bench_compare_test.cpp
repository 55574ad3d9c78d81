// bench_compare end to end (bench/run.sh --compare): its table on two synthetic runs whose verdicts
// and changes against the reference benchmarks are derived by hand, and its errors on bad input
// (exit 2, the file, entry and field named, no output written).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "report_files.hpp"
#include "tool_runner.hpp"

namespace {

namespace fs = std::filesystem;
using quadfault::bench::testing::quoted;
using quadfault::bench::testing::Result;
using quadfault::bench::testing::run_command;

const fs::path kData = fs::path(QUADFAULT_TEST_DATA_DIR) / "bench_compare";
const std::string kRuns = "--baseline " + quoted(kData / "baseline") + " --current " + quoted(kData / "current");

Result run_compare(const std::string& args) { return run_command(quoted(QUADFAULT_BENCH_COMPARE) + " " + args + " 2>&1"); }

using BenchCompare = quadfault::bench::testing::ToolTest;

TEST_F(BenchCompare, TableOfTwoRuns) {
  // tests/data/bench_compare: five repetitions of each benchmark per run (cpu_time, ns):
  //   BM_Moved 10..14 -> 20..24: medians 12 -> 22 (+83.3 %), all five above: U = 0, p = 2/252 = 0.0079;
  //   BM_Faster the reverse (-45.5 %); BM_Same 1,3,5,7,9 -> 2,4,6,8,10: U = 10, p = 174/252 = 0.6905;
  //   BM_Micro the same five times in us in both: 1200 ns, all tied pairwise, p = 1;
  //   BM_Once one repetition each; BM_OnlyInBaseline is not in the current run (not compared);
  //   the matrix benchmark on real time (its cpu_time is 1 ms in both): 102 -> 202 ms (+98.0 %).
  // The aggregate rows (BM_Moved_median) and the errored repetition (1000 ns) are not repetitions.
  // The reference benchmarks, one in each file (the default --reference ^BM_(Std|BareWorld)):
  // BM_StdSinCosThreeAngles 100 -> 110 ns and BM_BareWorldStep 200 -> 220 ns, both +10 %: each change
  // against them is (1 + change) / 1.1 - 1: BM_Moved 22/12/1.1 = 1.6667, BM_Faster 12/22/1.1 = 0.4959,
  // BM_Same 1.2/1.1, BM_Micro 1/1.1, BM_Once (4/3)/1.1 = 1.2121, the matrix (202/102)/1.1 = 1.8004.
  const fs::path out = dir_ / "compare.md";
  const Result r = run_compare(kRuns + " --out " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string rows[] = {
      "2 in both runs, changes +10.0 % to +10.0 %, median +10.0 %.",
      "(1 + change) / 1.1000 - 1.\n",
      "| BM_StdSinCosThreeAngles | 100 ns | 110 ns | +10.0 % | 5 vs 5 | 0.0079 | slower | +0.0 % |\n",
      "| BM_Moved | 12 ns | 22 ns | +83.3 % | 5 vs 5 | 0.0079 | slower | +66.7 % |\n",
      "| BM_Faster | 22 ns | 12 ns | -45.5 % | 5 vs 5 | 0.0079 | faster | -50.4 % |\n",
      "| BM_Same | 5 ns | 6 ns | +20.0 % | 5 vs 5 | 0.6905 | within noise | +9.1 % |\n",
      "| BM_Micro | 1200 ns | 1200 ns | +0.0 % | 5 vs 5 | 1.0000 | within noise | -9.1 % |\n",
      "| BM_Once | 3 ns | 4 ns | +33.3 % | 1 vs 1 | 1.0000 | too few repetitions to tell | +21.2 % |\n",
      "| BM_Matrix/workers:2/iterations:1 | 1.02e+08 ns | 2.02e+08 ns | +98.0 % | 5 vs 5 | 0.0079 | slower | +80.0 % |\n",
      "| BM_BareWorldStep | 200 ns | 220 ns | +10.0 % | 5 vs 5 | 0.0079 | slower | +0.0 % |\n",
      "\n5 of 8 benchmarks moved beyond the noise. 1 of the 8 had too few repetitions to tell (no result of theirs "
      "could reach p < 0.05). The machine's own speed moved by +10.0 %: see the last column.\n",
  };
  for (const std::string& row : rows) EXPECT_NE(r.output.find(row), std::string::npos) << row << "in:\n" << r.output;
  // Not compared, but said: a benchmark renamed or removed does not just drop out.
  EXPECT_NE(r.output.find("\nOnly in the baseline (not compared): BM_OnlyInBaseline.\n"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("| BM_OnlyInBaseline"), std::string::npos);
  EXPECT_EQ(r.output.find("BM_Moved_median"), std::string::npos);
  EXPECT_EQ(quadfault::reports::testing::read(out), r.output);
}

TEST_F(BenchCompare, WithoutReferenceBenchmarksTheDriftIsUnknown) {
  const Result r = run_compare(kRuns + " --reference '^BM_None$'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("No reference benchmark (a name matching `^BM_None$`) is in both runs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| BM_Moved | 12 ns | 22 ns | +83.3 % | 5 vs 5 | 0.0079 | slower | - |\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\n5 of 8 benchmarks moved beyond the noise. 1 of the 8 had too few"), std::string::npos) << r.output;
}

TEST_F(BenchCompare, BadReferencePatternIsBadInput) {
  const fs::path out = dir_ / "compare.md";
  const Result r = run_compare(kRuns + " --reference '(' --out " + quoted(out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--reference '(' is not a regular expression"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BenchCompare, MalformedJsonNamesTheFileLineAndColumn) {
  // tests/data/bench_compare/malformed: a stray comma at line 3, column 40.
  const fs::path out = dir_ / "compare.md";
  const Result r = run_compare("--baseline " + quoted(kData / "malformed") + " --current " + quoted(kData / "current") +
                               " --out " + quoted(out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("malformed/controller_bench.json: not JSON"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 3, column 40"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BenchCompare, BadEntryNamesTheEntryFieldAndValue) {
  const fs::path& dir = dir_;
  std::ofstream(dir / "plant_bench.json")
      << R"({"benchmarks": [{"run_name": "BM_A", "run_type": "iteration", "cpu_time": 1.0},
                          {"run_name": "BM_A", "run_type": "iteration", "cpu_time": "fast"}]})";
  const fs::path out = dir / "compare.md";
  const Result r = run_compare("--baseline " + quoted(dir) + " --current " + quoted(kData / "current") + " --out " + quoted(out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("plant_bench.json: benchmarks[1]: field 'cpu_time' is not a number: \"fast\""), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));

  std::ofstream(dir / "plant_bench.json")
      << R"({"benchmarks": [{"run_name": "BM_A", "run_type": "iteration", "cpu_time": 1.0, "time_unit": "fortnight"}]})";
  const Result unit = run_compare("--baseline " + quoted(dir) + " --current " + quoted(kData / "current"));
  EXPECT_EQ(unit.exit_code, 2) << unit.output;
  EXPECT_NE(unit.output.find("benchmarks[0]: field 'time_unit' is not ns, us, ms or s: \"fortnight\""), std::string::npos)
      << unit.output;
}

TEST_F(BenchCompare, ZeroTimesAndBadFieldTypesAreBadInput) {
  // A time of 0 would make a change of inf %; a run_type that is not a string is named as a field.
  const std::pair<const char*, const char*> cases[] = {
      {R"({"benchmarks": [{"run_name": "BM_A", "cpu_time": 0.0}]})", "benchmarks[0]: field 'cpu_time' is not a positive time: 0.0"},
      {R"({"benchmarks": [{"run_name": "BM_A", "cpu_time": -3}]})", "benchmarks[0]: field 'cpu_time' is not a positive time: -3"},
      {R"({"benchmarks": [{"run_name": "BM_A", "run_type": 7, "cpu_time": 1.0}]})", "benchmarks[0]: field 'run_type' is not a string: 7"},
      {R"({"benchmarks": [{"run_name": "BM_A", "error_occurred": "no", "cpu_time": 1.0}]})",
       "benchmarks[0]: field 'error_occurred' is not true or false: \"no\""},
      {R"({"benchmarks": [{"cpu_time": 1.0}]})", "benchmarks[0]: field 'run_name' is missing"},
      {R"({"runs": []})", "plant_bench.json: no \"benchmarks\" array"},
  };
  for (const auto& [json, message] : cases) {
    std::ofstream(dir_ / "plant_bench.json") << json;
    const Result r = run_compare("--baseline " + quoted(dir_) + " --current " + quoted(kData / "current"));
    EXPECT_EQ(r.exit_code, 2) << json << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << message << " in:\n" << r.output;
  }
}

// Runs that cannot be compared, or read, are bad input: no benchmark in both (it said "0 of 0
// moved", exit 0), a time that overflows in ns (it was "inf ns ... faster"), a name far longer than
// a benchmark's (30,000 bytes overflowed std::regex's stack: SIGSEGV), a FIFO named like a run (it
// blocked the read), and an --out that is one of the inputs (it replaced the baseline, exit 0).
TEST_F(BenchCompare, RunsThatCannotBeComparedOrReadAreBadInput) {
  const auto bad = [&](const std::string& json, const std::string& message) {
    fs::create_directories(dir_ / "bad");
    std::ofstream(dir_ / "bad" / "plant_bench.json") << json;
    const Result r = run_compare("--baseline " + quoted(dir_ / "bad") + " --current " + quoted(kData / "current"));
    EXPECT_EQ(r.exit_code, 2) << json.substr(0, 80) << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << message << " in:\n" << r.output;
  };
  bad(R"({"benchmarks": [{"run_name": "BM_Nowhere", "cpu_time": 1.0}]})", "no benchmark is in both runs");
  bad(R"({"benchmarks": []})", "no benchmark is in both runs");
  bad(R"({"benchmarks": [{"run_name": "BM_A", "cpu_time": 1e308, "time_unit": "s"}]})",
      "benchmarks[0]: field 'cpu_time' overflows in nanoseconds: 1e+308");
  bad(R"({"benchmarks": [{"run_name": "BM_Std)" + std::string(30000, 'x') + R"(", "cpu_time": 1.0}]})",
      "benchmarks[0]: field 'run_name' is 30006 bytes long, longer than a benchmark name (at most 1000)");
  fs::remove(dir_ / "bad" / "plant_bench.json");
  ASSERT_EQ(::mkfifo((dir_ / "bad" / "plant_bench.json").c_str(), 0644), 0);
  const Result fifo = run_compare("--baseline " + quoted(dir_ / "bad") + " --current " + quoted(kData / "current"));
  EXPECT_EQ(fifo.exit_code, 2) << fifo.output;
  EXPECT_NE(fifo.output.find((dir_ / "bad" / "plant_bench.json").string() + ": is not a regular file"), std::string::npos)
      << fifo.output;

  fs::copy(kData / "baseline", dir_ / "baseline", fs::copy_options::recursive);
  const fs::path input = *fs::directory_iterator(dir_ / "baseline");
  const std::string before = quadfault::reports::testing::read(input);
  const Result self = run_compare("--baseline " + quoted(dir_ / "baseline") + " --current " + quoted(kData / "current") +
                                  " --out " + quoted(input));
  EXPECT_EQ(self.exit_code, 2) << self.output;
  EXPECT_NE(self.output.find("refusing to overwrite an input"), std::string::npos) << self.output;
  EXPECT_EQ(quadfault::reports::testing::read(input), before);
  const Result empty = run_compare(kRuns + " --out ''");
  EXPECT_EQ(empty.exit_code, 2) << empty.output;
  EXPECT_NE(empty.output.find("--out: empty path"), std::string::npos) << empty.output;
}

// bench/run.sh refuses a baseline that is this run's own output folder, before it creates anything,
// and takes a sibling whose name only starts the same (REPORT2 against REPORT: it refused it).
TEST_F(BenchCompare, RunShRefusesItsOwnOutputFolderButNotASibling) {
  const std::string run_sh = quoted(fs::path(QUADFAULT_SOURCE_DIR) / "bench" / "run.sh");
  fs::create_directories(dir_ / "r" / "bench");
  const auto run_sh_with = [&](const fs::path& report) {
    return run_command("bash " + run_sh + " " + quoted(dir_ / "no-build") + " " + quoted(report) + " --compare " +
                       quoted(dir_ / "r") + " 2>&1");
  };
  const Result own = run_sh_with(dir_ / "r");
  EXPECT_EQ(own.exit_code, 2) << own.output;
  EXPECT_NE(own.output.find("is this run's own output folder"), std::string::npos) << own.output;
  const Result sibling = run_sh_with(dir_ / "r2");  // gets past the check, then finds no build
  EXPECT_EQ(sibling.output.find("own output folder"), std::string::npos) << sibling.output;
}

TEST_F(BenchCompare, AlphaOutsideZeroToOneIsBadInput) {
  for (const char* alpha : {"0", "1", "-0.1", "nan"}) {
    const Result r = run_compare(kRuns + " --alpha " + alpha + " --out " + quoted(dir_ / "compare.md"));
    EXPECT_EQ(r.exit_code, 2) << alpha << "\n" << r.output;
    EXPECT_NE(r.output.find("must be in (0, 1)"), std::string::npos) << alpha << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "compare.md"));
  }
}

// --out is checked as the quadfault CLI checks its outputs (cli::check_output_file): a path under a
// regular file cannot be created, and nothing is written.
TEST_F(BenchCompare, UnwritableOutIsBadInputAndLeavesNothing) {
  std::ofstream(dir_ / "a-file") << "mine";
  const fs::path out = dir_ / "a-file" / "compare.md";
  const Result r = run_compare(kRuns + " --out " + quoted(out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bench_compare: --out '" + out.string() + "': "), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "a-file"));
}

TEST_F(BenchCompare, FolderWithoutRunsAndMissingFolderAreBadInput) {
  const fs::path& empty = dir_;
  const Result none = run_compare("--baseline " + quoted(empty) + " --current " + quoted(kData / "current"));
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find(empty.string() + ": no *_bench.json"), std::string::npos) << none.output;

  const Result missing = run_compare("--baseline " + quoted(empty / "nowhere") + " --current " + quoted(kData / "current"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("nowhere"), std::string::npos) << missing.output;
}

/// One file of a run: the repetitions (cpu_time, ns unless unit says) of each named benchmark.
void write_run(const fs::path& file, const std::vector<std::pair<std::string, std::vector<double>>>& benchmarks,
               const std::string& unit = "ns") {
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out << "{\"benchmarks\": [";
  const char* comma = "";
  for (const auto& [name, times] : benchmarks)
    for (const double t : times) {
      out << comma << "{\"run_name\": \"" << name << "\", \"run_type\": \"iteration\", \"cpu_time\": " << t
          << ", \"time_unit\": \"" << unit << "\"}";
      comma = ",\n";
    }
  out << "]}";
}

// With n1 and n2 repetitions the exact test's p is at least 2 / C(n1 + n2, n1) (bench/mann_whitney.hpp
// smallest_p), however far apart the samples: a 3x slowdown at 2 vs 2 read "within noise". Each pair
// below is entirely apart (U = 0), so p is that smallest value:
//   BM_Two    10, 11 -> 30, 33:          medians 10.5 -> 31.5 (+200.0 %), p = 2 / C(4, 2) = 0.3333;
//   BM_Three  10, 11, 12 -> 20, 22, 24:  11 -> 22 (+100.0 %),            p = 2 / C(6, 3) = 0.1000;
//   BM_ThreeFour 10..12 -> 20..23:       11 -> 21.5 (+95.5 %),           p = 2 / C(7, 3) = 0.0571;
//   BM_Four   10..13 -> 20..23:          11.5 -> 21.5 (+87.0 %),         p = 2 / C(8, 4) = 0.0286.
// At alpha = 0.05 only 4 vs 4 can tell (0.0571 >= 0.05 for 3 vs 4: too few); at alpha = 0.15, 3 vs 3
// (smallest p 0.1) can, and says "slower", while 2 vs 2 (1/3) still cannot.
TEST_F(BenchCompare, TooFewRepetitionsToReachAlphaAreNotCalledNoise) {
  write_run(dir_ / "old" / "c_bench.json",
            {{"BM_Two", {10, 11}}, {"BM_Three", {10, 11, 12}}, {"BM_ThreeFour", {10, 11, 12}}, {"BM_Four", {10, 11, 12, 13}}});
  write_run(dir_ / "new" / "c_bench.json",
            {{"BM_Two", {30, 33}}, {"BM_Three", {20, 22, 24}}, {"BM_ThreeFour", {20, 21, 22, 23}}, {"BM_Four", {20, 21, 22, 23}}});
  const std::string runs = "--baseline " + quoted(dir_ / "old") + " --current " + quoted(dir_ / "new");
  const Result r = run_compare(runs);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* row : {"| BM_Two | 10.5 ns | 31.5 ns | +200.0 % | 2 vs 2 | 0.3333 | too few repetitions to tell | - |\n",
                          "| BM_Three | 11 ns | 22 ns | +100.0 % | 3 vs 3 | 0.1000 | too few repetitions to tell | - |\n",
                          "| BM_ThreeFour | 11 ns | 21.5 ns | +95.5 % | 3 vs 4 | 0.0571 | too few repetitions to tell | - |\n",
                          "| BM_Four | 11.5 ns | 21.5 ns | +87.0 % | 4 vs 4 | 0.0286 | slower | - |\n",
                          "\n1 of 4 benchmarks moved beyond the noise. 3 of the 4 had too few repetitions to tell (no "
                          "result of theirs could reach p < 0.05).\n"})
    EXPECT_NE(r.output.find(row), std::string::npos) << row << "in:\n" << r.output;
  EXPECT_EQ(r.output.find("within noise |"), std::string::npos) << r.output;

  const Result wide = run_compare(runs + " --alpha 0.15");
  ASSERT_EQ(wide.exit_code, 0) << wide.output;
  EXPECT_NE(wide.output.find("| BM_Three | 11 ns | 22 ns | +100.0 % | 3 vs 3 | 0.1000 | slower | - |\n"), std::string::npos)
      << wide.output;
  EXPECT_NE(wide.output.find("| BM_Two | 10.5 ns | 31.5 ns | +200.0 % | 2 vs 2 | 0.3333 | too few repetitions to tell |"),
            std::string::npos)
      << wide.output;
  EXPECT_NE(wide.output.find("\n3 of 4 benchmarks moved beyond the noise. 1 of the 4 had too few"), std::string::npos)
      << wide.output;
}

// One run's files that share a benchmark name: their repetitions were pooled ("6 vs 3", a median
// between the two sets); refused, naming both files.
TEST_F(BenchCompare, SameNameInTwoFilesOfOneRunIsRefused) {
  write_run(dir_ / "old" / "a_bench.json", {{"BM_A", {10, 11, 12}}});
  write_run(dir_ / "old" / "b_bench.json", {{"BM_A", {1000, 1100, 1200}}});
  write_run(dir_ / "new" / "a_bench.json", {{"BM_A", {10, 11, 12}}});
  const Result r = run_compare("--baseline " + quoted(dir_ / "old") + " --current " + quoted(dir_ / "new"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir_ / "old" / "b_bench.json").string() + ": benchmarks[0]: benchmark 'BM_A' is also in " +
                          (dir_ / "old" / "a_bench.json").string()),
            std::string::npos)
      << r.output;
}

// --benchmark_report_aggregates_only writes no repetitions: it said "no benchmark is in both runs".
TEST_F(BenchCompare, AggregatesOnlyIsSaid) {
  fs::create_directories(dir_ / "old");
  std::ofstream(dir_ / "old" / "c_bench.json")
      << R"({"benchmarks": [{"run_name": "BM_A", "run_type": "aggregate", "aggregate_name": "median", "cpu_time": 10}]})";
  const Result r = run_compare("--baseline " + quoted(dir_ / "old") + " --current " + quoted(kData / "current"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("c_bench.json: no per-repetition entries, only aggregates (run with --benchmark_repetitions "
                          "and without --benchmark_report_aggregates_only)"),
            std::string::npos)
      << r.output;
}

// A '|' in a name is escaped (it split the row into an extra column); a change beyond x 100 is a
// factor: medians 2e-300 ns -> 2e290 s = 2e299 ns, a ratio of 1e599 (it read "+inf %"), and
// 2 -> 300 ns, x 150 (+14900.0 %). Three repetitions each: p = 0.1, too few to tell.
TEST_F(BenchCompare, PipesInNamesAndHugeChangesReadRight) {
  write_run(dir_ / "old" / "a_bench.json", {{"BM_A|x", {1, 2, 3}}});
  write_run(dir_ / "old" / "b_bench.json", {{"BM_Tiny", {1e-300, 2e-300, 3e-300}}});
  write_run(dir_ / "new" / "a_bench.json", {{"BM_A|x", {200, 300, 400}}});
  write_run(dir_ / "new" / "b_bench.json", {{"BM_Tiny", {1e290, 2e290, 3e290}}}, "s");
  const Result r = run_compare("--baseline " + quoted(dir_ / "old") + " --current " + quoted(dir_ / "new"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| BM_A\\|x | 2 ns | 300 ns | x 150 | 3 vs 3 |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| BM_Tiny | 2e-300 ns | 2e+299 ns | x 1e+599 | 3 vs 3 |"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("inf"), std::string::npos) << r.output;
}

}  // namespace
