// controller_latency end to end: bad input is exit 2 before anything is measured (an output path the
// quadfault CLI would refuse, --steps outside 1 .. 10^8, a bad catalog or one whose recording flight
// crashes), a write that fails after the measurement is exit 3 and leaves no file, and the Markdown
// of a one-CPU run says what it measured. The runs are pinned to one CPU (the 2-core placements are
// skipped: a run of 100 steps per distribution takes well under a second).
#include <gtest/gtest.h>

#include <sched.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>

#include "report_files.hpp"
#include "tool_runner.hpp"

namespace {

namespace fs = std::filesystem;
using namespace quadfault::bench::testing;  // quoted, Result, run_command, ToolTest
using quadfault::reports::testing::read;

const fs::path kCatalog = fs::path(QUADFAULT_SOURCE_DIR) / "faults" / "catalog";

/// Pins the calling thread, and so the commands it starts, to its first allowed CPU while it lives.
class OneCpu {
 public:
  OneCpu() {
    sched_getaffinity(0, sizeof(saved_), &saved_);
    cpu_set_t one;
    CPU_ZERO(&one);
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &saved_)) {
        CPU_SET(c, &one);
        break;
      }
    sched_setaffinity(0, sizeof(one), &one);
  }
  ~OneCpu() { sched_setaffinity(0, sizeof(saved_), &saved_); }
  OneCpu(const OneCpu&) = delete;
  OneCpu& operator=(const OneCpu&) = delete;

 private:
  cpu_set_t saved_{};
};

/// controller_latency with args on one CPU; `prefix` is shell run before it (ulimit).
Result run_latency(const std::string& args, const std::string& prefix = "") {
  const OneCpu pinned;
  return run_command("bash -c " + quadfault::bench::testing::quoted(prefix + quoted(QUADFAULT_CONTROLLER_LATENCY) + " " + args + " 2>&1"));
}

using ControllerLatency = ToolTest;

// It wrote nothing and exited 0 for /dev/full or a path under a file, after the whole measurement.
TEST_F(ControllerLatency, OutputPathsAreCheckedBeforeAnythingIsMeasured) {
  std::ofstream(dir_ / "file") << "x";
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0644), 0);
  const std::string json = quoted(dir_ / "l.json"), md = quoted(dir_ / "l.md");
  const std::pair<std::string, std::string> cases[] = {
      {"--json " + quoted(dir_) + " --md " + md, "--json '" + dir_.string() + "': exists and is not a regular file"},
      // A FIFO, as /dev/full is a device (not named here: a run without the check, as root, replaced it).
      {"--json " + quoted(dir_ / "fifo") + " --md " + md, "--json '" + (dir_ / "fifo").string() + "': exists and is not a regular file"},
      {"--json " + json + " --md " + quoted(dir_ / "file" / "l.md"), "--md '" + (dir_ / "file" / "l.md").string() + "': Not a directory"},
      {"--json " + json + " --md " + json, "--md '" + (dir_ / "l.json").string() + "': is the --json file"},
      // Two spellings of one file that does not exist yet (the Markdown replaced the JSON).
      {"--json " + json + " --md " + quoted(dir_ / "." / "l.json"), "': is the --json file"},
  };
  for (const auto& [outputs, message] : cases) {
    const Result r = run_latency("--catalog " + quoted(kCatalog) + " --steps 100 " + outputs);
    EXPECT_EQ(r.exit_code, 2) << outputs << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << message << " in:\n" << r.output;
    EXPECT_EQ(r.output.find(" p50 "), std::string::npos) << "measured before refusing:\n" << r.output;  // a progress line
    EXPECT_FALSE(fs::exists(dir_ / "l.json") || fs::exists(dir_ / "l.md")) << outputs;
  }
  // A file of the catalog it reads is an input (a scenario was replaced by the JSON, exit 0).
  fs::create_directories(dir_ / "cat");
  fs::copy_file(kCatalog / "fig7a.yaml", dir_ / "cat" / "fig7a.yaml");
  const std::string scenario = read(dir_ / "cat" / "fig7a.yaml");
  const Result r = run_latency("--catalog " + quoted(dir_ / "cat") + " --steps 100 --json " +
                               quoted(dir_ / "cat" / "fig7a.yaml") + " --md " + md);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is the input " + (dir_ / "cat" / "fig7a.yaml").string()), std::string::npos) << r.output;
  EXPECT_EQ(read(dir_ / "cat" / "fig7a.yaml"), scenario);
}

// --steps 0 crashed (SIGSEGV: the percentiles of no sample), -1 wrapped to 2^64 - 1 (exit 3,
// "vector::reserve"); the bound is 10^8 (12 bytes a step in the 2-core placement: 1.2 GB).
TEST_F(ControllerLatency, StepsOutsideOneToTenToTheEightAreBadInput) {
  for (const char* steps : {"0", "-1", "100000001", "18446744073709551615", "1e3", "many"}) {
    const Result r = run_latency("--catalog " + quoted(kCatalog) + " --json " + quoted(dir_ / "l.json") + " --md " +
                                 quoted(dir_ / "l.md") + " --steps " + steps);
    EXPECT_EQ(r.exit_code, 2) << steps << "\n" << r.output;
    EXPECT_NE(r.output.find(std::string("--steps: Value ") + steps + " not in range 1 to 100000000"), std::string::npos)
        << steps << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "l.json")) << steps;
  }
}

// A missing catalog was exit 3 ("key '': value ''"), a catalog whose recording flight crashes
// (faults/failures' battery sag) exit 3 as an internal error.
TEST_F(ControllerLatency, BadOrCrashingCatalogIsBadInput) {
  const std::string outputs = " --json " + quoted(dir_ / "l.json") + " --md " + quoted(dir_ / "l.md") + " --steps 100";
  const Result missing = run_latency("--catalog " + quoted(dir_ / "nowhere") + outputs);
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find((dir_ / "nowhere").string() + ": catalog directory does not exist"), std::string::npos)
      << missing.output;
  EXPECT_EQ(missing.output.find("key ''"), std::string::npos) << missing.output;

  fs::create_directories(dir_ / "cat");
  fs::copy_file(fs::path(QUADFAULT_SOURCE_DIR) / "faults" / "failures" / "battery-sag-hover.yaml", dir_ / "cat" / "sag.yaml");
  const Result crash = run_latency("--catalog " + quoted(dir_ / "cat") + outputs);
  EXPECT_EQ(crash.exit_code, 2) << crash.output;
  EXPECT_NE(crash.output.find((dir_ / "cat" / "sag.yaml").string() +
                              ": scenario battery-sag-hover: its recording flight (dob on the reference plant) did not "
                              "complete: crashed at t = "),
            std::string::npos)
      << crash.output;
  EXPECT_FALSE(fs::exists(dir_ / "l.json") || fs::exists(dir_ / "l.md"));
}

// The paths pass the checks; the write after the measurement fails (a file-size limit of 0 bytes,
// SIGXFSZ ignored so that write(2) returns EFBIG): exit 3 with a message, and no file, whole or
// partial, is left (it exited 0 without checking the stream).
TEST_F(ControllerLatency, FailedWriteIsExitThreeAndLeavesNothing) {
  fs::create_directories(dir_ / "out");
  const Result r = run_latency("--catalog " + quoted(kCatalog) + " --json " + quoted(dir_ / "out" / "l.json") + " --md " +
                                   quoted(dir_ / "out" / "l.md") + " --steps 100",
                               "trap '' XFSZ; ulimit -f 0; ");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("controller_latency: internal error: " + (dir_ / "out" / "l.json").string() +
                          ": cannot be written: cannot write '" + (dir_ / "out" / "l.json").string() + ".tmp-"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::is_empty(dir_ / "out"));
}

// On one CPU the header said "(2 cores: N per core)" although no 2-core row was measured; the max
// was rounded to whole ns (a max of 210 below a p99.9 of 210.4): it has the percentiles' one decimal.
TEST_F(ControllerLatency, OneCpuRunSaysWhatItMeasured) {
  const Result r = run_latency("--catalog " + quoted(kCatalog) + " --json " + quoted(dir_ / "l.json") + " --md " +
                               quoted(dir_ / "l.md") + " --steps 100");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read(dir_ / "l.md");
  EXPECT_NE(md.find("100 steps per distribution (one CPU allowed: the 2-core placements were skipped)"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("2 cores"), std::string::npos) << md;
  EXPECT_TRUE(std::regex_search(md, std::regex("p99 [0-9]+\\.[0-9] ns, max [0-9]+\\.[0-9] ns"))) << md;
  // Every row of the table: p50 .. p99.9 and max with one decimal, then the failed steps.
  const std::regex row("^\\| [a-z0-9-]+ \\| [a-z]+ \\| 1 core \\|( [0-9]+\\.[0-9] \\|){5} [0-9]+ \\|$");
  int rows = 0;
  std::istringstream lines(md);
  for (std::string line; std::getline(lines, line);)
    if (line.starts_with("| ") && !line.starts_with("| controller")) {
      EXPECT_TRUE(std::regex_match(line, row)) << line;
      ++rows;
    }
  EXPECT_GT(rows, 0) << md;
  EXPECT_NE(read(dir_ / "l.json").find("\"steps_per_distribution\": 100,"), std::string::npos);
}

}  // namespace
