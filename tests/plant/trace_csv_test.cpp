// write_trace_csv: header, one row per sample, fixed locale-independent numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <clocale>
#include <cstdio>
#include <locale>
#include <sstream>

#include "quadfault/plant/trace_csv.hpp"

namespace quadfault::plant {
namespace {

FlightResult two_samples() {
  FlightResult r;
  TraceSample a;
  a.t_s = 0.0;
  a.pos_m = core::Vec3(0.1, -2.5, 1e-7);
  a.command.thrust_N = 5.36607;
  TraceSample b = a;
  b.t_s = 0.01;
  b.rotor_speed_rpm = core::Vec4(2784.75, 1.0, 8000.0, 3000.5);
  r.trace = {a, b};
  return r;
}

TEST(TraceCsv, HeaderAndRowsWithShortestRoundTripNumbers) {
  std::ostringstream out;
  write_trace_csv(out, two_samples());
  std::istringstream in(out.str());
  std::string header, row0, row1, extra;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header.substr(0, 27), "t_s,ref_x_m,ref_y_m,ref_z_m");
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 26);  // 27 columns
  EXPECT_EQ(std::count(row1.begin(), row1.end(), ','), 26);
  EXPECT_EQ(row0.substr(0, 21), "0,0,0,0,0.1,-2.5,1e-0");
  EXPECT_NE(row1.find(",2784.75,1,8000,3000.5,"), std::string::npos) << row1;
  EXPECT_EQ(row1.substr(row1.size() - 8), ",5.36607");
}

TEST(TraceCsv, ReadBackGivesTheSameDoublesAndBytes) {
  // Shortest round-trip text reads back to the identical double, so read(write(t)) == t exactly and
  // writing it again gives the same bytes.
  FlightResult r = two_samples();
  r.trace[1].dist_est_mps2 = core::Vec3(1.0 / 3.0, -2e-300, 7.25);
  r.trace[1].euler_rad = core::Vec3(0.1 + 0.2, -1e-17, 3.14159265358979);
  std::ostringstream first;
  write_trace_csv(first, r);
  std::istringstream in(first.str());
  const FlightResult back = read_trace_csv(in, "mem");
  ASSERT_EQ(back.trace.size(), 2u);
  EXPECT_EQ(back.trace[1].dist_est_mps2, r.trace[1].dist_est_mps2);
  EXPECT_EQ(back.trace[1].euler_rad, r.trace[1].euler_rad);
  EXPECT_EQ(back.trace[1].command.thrust_N, r.trace[1].command.thrust_N);
  EXPECT_DOUBLE_EQ(back.end_time_s, 0.01);
  std::ostringstream second;
  write_trace_csv(second, back);
  EXPECT_EQ(second.str(), first.str());
}

TEST(TraceCsv, ReadRejectsMalformedRowsNamingTheLine) {
  std::ostringstream out;
  write_trace_csv(out, two_samples());
  std::string text = out.str();
  text.replace(text.rfind(",5.36607"), 8, ",x");
  std::istringstream in(text);
  try {
    (void)read_trace_csv(in, "t.csv");
    FAIL() << "a malformed row was read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "t.csv:3: column 27: not a number or wrong column count");
  }
  std::istringstream not_a_trace("a,b\n1,2\n");
  EXPECT_THROW((void)read_trace_csv(not_a_trace, "x.csv"), std::runtime_error);
}

TEST(TraceCsv, IgnoresTheGlobalLocale) {
  // Under de_DE both the C locale (printf) and the C++ global locale (new streams) write 0.5 as
  // "0,5"; the trace must not change. scripts/setup.sh generates the locale.
  std::ostringstream plain;
  write_trace_csv(plain, two_samples());
  ASSERT_NE(std::setlocale(LC_ALL, "de_DE.UTF-8"), nullptr)
      << "the de_DE.UTF-8 locale is missing: run scripts/setup.sh (it generates it)";
  const std::locale previous = std::locale::global(std::locale("de_DE.UTF-8"));
  std::ostringstream probe;
  probe << 0.5;
  char printed[16];
  std::snprintf(printed, sizeof printed, "%.1f", 0.5);
  std::ostringstream german;
  write_trace_csv(german, two_samples());
  std::locale::global(previous);
  std::setlocale(LC_ALL, "C");
  EXPECT_EQ(probe.str(), "0,5");
  EXPECT_STREQ(printed, "0,5");
  EXPECT_EQ(plain.str(), german.str());
}

}  // namespace
}  // namespace quadfault::plant
