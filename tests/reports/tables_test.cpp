// The generic table writers, the number format, the atomic file writer and the claim verdicts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "quadfault/reports/atomic_file.hpp"
#include "quadfault/reports/claims.hpp"
#include "quadfault/reports/detail/number_format.hpp"
#include "quadfault/reports/table.hpp"

namespace quadfault::reports {
namespace {

using faults::MetricSpec;

TEST(Table, MarkdownEscapesPipesAndRightAlignsNumbers) {
  Table t;
  t.header = {"name", "value"};
  t.add_row({"a|b", "1.50"});
  t.add_row({"line\nbreak", "-2"});
  EXPECT_EQ(to_markdown(t),
            "| name | value |\n"
            "| --- | ---: |\n"
            "| a\\|b | 1.50 |\n"
            "| line break | -2 |\n");
  EXPECT_THROW(t.add_row({"only one"}), std::invalid_argument);
}

TEST(Table, CsvQuotesOnlyWhatNeedsIt) {
  Table t;
  t.header = {"a", "b"};
  t.add_row({"plain", "with, comma"});
  t.add_row({"say \"hi\"", ""});
  EXPECT_EQ(to_csv(t), "a,b\nplain,\"with, comma\"\n\"say \"\"hi\"\"\",\n");
}

TEST(NumberFormat, FixedDecimalsWithoutNegativeZero) {
  EXPECT_EQ(format_fixed(1.5, 2), "1.50");
  EXPECT_EQ(format_fixed(-0.0004, 2), "0.00");
  EXPECT_EQ(format_fixed(-0.006, 2), "-0.01");
  EXPECT_EQ(format_fixed(2.0 / 3.0, 6), "0.666667");
  EXPECT_EQ(round_for_machines(2.0 / 3.0), 0.666667);
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("quadfault_atomic_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(AtomicFile, CreatesDirectoriesOverwritesAndLeavesNoTemporary) {
  const std::filesystem::path path = dir_ / "a" / "b.txt";
  write_file_atomically(path, "first");
  write_file_atomically(path, "second, longer");
  std::ifstream in(path);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()), "second, longer");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_ / "a")) ++entries;
  EXPECT_EQ(entries, 1u);
}

TEST_F(AtomicFile, FailureNamesThePath) {
  write_file_atomically(dir_ / "file", "x");
  try {
    write_file_atomically(dir_ / "file" / "below.txt", "y");  // parent is a regular file
    FAIL() << "writing below a regular file must fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("below.txt"), std::string::npos) << e.what();
  }
}

FlightMetrics with_sse_and_recovery(std::optional<double> sse_pct, std::optional<double> recovery_s) {
  FlightMetrics m;
  m.sse_abs_pct = sse_pct ? Metric::of(*sse_pct) : Metric::missing(MetricStatus::flight_aborted);
  m.recovery_time_s = recovery_s ? Metric::of(*recovery_s) : Metric::missing(MetricStatus::never_settled);
  return m;
}

TEST(JudgeClaim, BandAndRecoveryBounds) {
  MetricSpec spec;  // 2 % band
  spec.fault_onset_s = 5.0;  // a timed claim counts from the disturbance
  const PaperClaim inside{"dob", "SSE 2 %", 2.0, true, std::nullopt, ""};
  const PaperClaim inside_within{"dob", "SSE 2 % within 3 s", 2.0, true, 3.0, ""};
  const PaperClaim outside{"bs", "SSE 10 %", 10.0, false, std::nullopt, ""};
  EXPECT_EQ(judge_claim(inside, with_sse_and_recovery(1.99, 1.0), spec).verdict, Verdict::reproduced);
  EXPECT_EQ(judge_claim(inside, with_sse_and_recovery(2.01, 1.0), spec).verdict, Verdict::not_reproduced);
  EXPECT_EQ(judge_claim(inside_within, with_sse_and_recovery(0.5, 2.9), spec).verdict, Verdict::reproduced);
  EXPECT_EQ(judge_claim(inside_within, with_sse_and_recovery(0.5, 3.1), spec).verdict, Verdict::not_reproduced);
  EXPECT_EQ(judge_claim(inside_within, with_sse_and_recovery(0.5, std::nullopt), spec).verdict, Verdict::not_reproduced);
  EXPECT_EQ(judge_claim(outside, with_sse_and_recovery(7.0, std::nullopt), spec).verdict, Verdict::reproduced);
  EXPECT_EQ(judge_claim(outside, with_sse_and_recovery(1.0, 1.0), spec).verdict, Verdict::not_reproduced);
  const ClaimVerdict aborted = judge_claim(outside, with_sse_and_recovery(std::nullopt, std::nullopt), spec);
  EXPECT_EQ(aborted.verdict, Verdict::not_reproduced);
  EXPECT_NE(aborted.reason.find("flight_aborted"), std::string::npos) << aborted.reason;
}

TEST(JudgeClaim, WithoutADisturbanceTheTimeCountsFromTheStep) {
  // No fault onset (fig12: the damaged rotor flies from the start): "within 2.5 s" is the settling
  // time, whatever the recovery metric holds.
  const MetricSpec spec;
  const PaperClaim within{"dob", "SSE 2 % within 2.5 s", 2.0, true, 2.5, ""};
  FlightMetrics m = with_sse_and_recovery(1.0, 0.1);
  m.settling_time_s = Metric::of(7.42);
  const ClaimVerdict late = judge_claim(within, m, spec);
  EXPECT_EQ(late.verdict, Verdict::not_reproduced);
  EXPECT_EQ(late.reason, "SSE 1.00 % <= 2.00 % band, but settling 7.42 s > 2.50 s");
  m.settling_time_s = Metric::of(2.4);
  EXPECT_EQ(judge_claim(within, m, spec).verdict, Verdict::reproduced);
  m.settling_time_s = Metric::missing(MetricStatus::never_settled);
  EXPECT_EQ(judge_claim(within, m, spec).verdict, Verdict::not_reproduced);
}

TEST(JudgeClaim, LessVibrationComparesWithTheNamedController) {
  // Fig 14: DOB inside the band and "less vibration" than BS: reproduced only when its vibration
  // metric is below BS's; not_run without a BS flight; a position study compares vibration_m.
  const MetricSpec spec;
  PaperClaim claim{"dob", "SSE 2 %, less vibration", 2.0, true, std::nullopt, ""};
  claim.less_vibration_than = "bs";
  FlightMetrics dob = with_sse_and_recovery(0.5, 1.0), bs = with_sse_and_recovery(5.0, std::nullopt);
  dob.vibration_m = Metric::of(0.0096);
  bs.vibration_m = Metric::of(0.0084);
  const ClaimVerdict more = judge_claim(claim, dob, spec, &bs);
  EXPECT_EQ(more.verdict, Verdict::not_reproduced);
  EXPECT_EQ(more.reason, "SSE 0.50 % <= 2.00 % band, but vibration 0.0096 m >= bs's 0.0084 m");
  bs.vibration_m = Metric::of(0.0100);
  EXPECT_EQ(judge_claim(claim, dob, spec, &bs).verdict, Verdict::reproduced);
  EXPECT_EQ(judge_claim(claim, dob, spec).verdict, Verdict::not_run);
  // The band part still decides first: outside the band is not reproduced whatever the vibration.
  dob.sse_abs_pct = Metric::of(3.0);
  EXPECT_EQ(judge_claim(claim, dob, spec, &bs).verdict, Verdict::not_reproduced);
}

}  // namespace
}  // namespace quadfault::reports
