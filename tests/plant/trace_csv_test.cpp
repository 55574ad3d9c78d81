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
  a.pos_W_m = core::Vec3(0.1, -2.5, 1e-7);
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
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 27);  // 28 columns
  EXPECT_EQ(std::count(row1.begin(), row1.end(), ','), 27);
  EXPECT_EQ(row0.substr(0, 21), "0,0,0,0,0.1,-2.5,1e-0");
  EXPECT_NE(row1.find(",2784.75,1,8000,3000.5,"), std::string::npos) << row1;
  EXPECT_EQ(row1.substr(row1.size() - 10), ",5.36607,0");  // cmd_thrust_N, mocap_age_s
}

TEST(TraceCsv, ReadBackGivesTheSameDoublesAndBytes) {
  // Shortest round-trip text reads back to the identical double, so read(write(t)) == t exactly and
  // writing it again gives the same bytes.
  FlightResult r = two_samples();
  r.trace[1].dist_est_W_mps2 = core::Vec3(1.0 / 3.0, -2e-300, 7.25);
  r.trace[1].euler_rad = core::Vec3(0.1 + 0.2, -1e-17, 3.14159265358979);
  std::ostringstream first;
  write_trace_csv(first, r);
  std::istringstream in(first.str());
  const FlightResult back = read_trace_csv(in, "mem");
  ASSERT_EQ(back.trace.size(), 2u);
  EXPECT_EQ(back.trace[1].dist_est_W_mps2, r.trace[1].dist_est_W_mps2);
  EXPECT_EQ(back.trace[1].euler_rad, r.trace[1].euler_rad);
  EXPECT_EQ(back.trace[1].command.thrust_N, r.trace[1].command.thrust_N);
  EXPECT_DOUBLE_EQ(back.end_time_s, 0.01);
  std::ostringstream second;
  write_trace_csv(second, back);
  EXPECT_EQ(second.str(), first.str());
}

/// The message read_trace_csv throws for text (fails the test when it reads).
std::string read_error(const std::string& text) {
  std::istringstream in(text);
  try {
    (void)read_trace_csv(in, "t.csv");
  } catch (const TraceCsvError& e) {
    return e.what();
  }
  ADD_FAILURE() << "read a malformed trace:\n" << text;
  return "";
}

TEST(TraceCsv, ReadRejectsEveryMalformedFileNamingLineFieldAndValue) {
  // Issue 11: a garbled or truncated trace names the file, the line, the field and the value.
  std::ostringstream out;
  write_trace_csv(out, two_samples());
  const std::string text = out.str();  // header (line 1), t = 0 (line 2), t = 0.01 (line 3)
  const std::string header = text.substr(0, text.find('\n') + 1);
  const std::string row2 = text.substr(header.size(), text.find('\n', header.size()) + 1 - header.size());
  std::string garbled = text;
  garbled.replace(garbled.rfind(",5.36607"), 8, ",x");
  EXPECT_EQ(read_error(garbled), "t.csv:3: field 'cmd_thrust_N' (column 27): value 'x': not a number");
  std::string in_the_middle = text;
  in_the_middle.replace(in_the_middle.rfind(",2784.75,"), 9, ",2784.75e,");
  EXPECT_EQ(read_error(in_the_middle), "t.csv:3: field 'rotor1_rpm' (column 14): value '2784.75e': not a number");
  // Cut inside the last row: what is left may read as numbers, but the row has no line end.
  EXPECT_EQ(read_error(text.substr(0, text.size() - 4)),
            "t.csv:3: value '" + text.substr(header.size() + row2.size(), text.size() - 4 - header.size() - row2.size()) +
                "': the row has no line end (a truncated file?)");
  EXPECT_EQ(read_error(header + "0.5,1,2\n"), "t.csv:2: field 'ref_z_m' (column 4): value '': missing: the row has 3 of the 28 fields");
  EXPECT_EQ(read_error(header + row2.substr(0, row2.size() - 1) + ",7,8\n"),
            "t.csv:2: value ',7,8': more than the 28 fields of a trace row");
  EXPECT_EQ(read_error(header + row2 + row2), "t.csv:3: field 't_s' (column 1): value '0': must be after the previous row's 0");
  EXPECT_EQ(read_error(header + "nan" + row2.substr(1)), "t.csv:2: field 't_s' (column 1): value 'nan': must be finite");
  EXPECT_EQ(read_error(header + "\n"), "t.csv:2: field 't_s' (column 1): value '': not a number");
  EXPECT_EQ(read_error("a,b\n1,2\n"), "t.csv:1: value 'a,b': not a quadfault trace (the header differs from write_trace_csv's)");
  EXPECT_EQ(read_error(header.substr(0, header.size() - 1)).substr(0, 9), "t.csv:1: ");  // a header cut short
  // A long garbled value is echoed capped (core::shown), not in full.
  const std::string huge(100000, '7');
  const std::string message = read_error(header + "0," + huge + "x\n");
  EXPECT_LT(message.size(), 400u) << message.substr(0, 400);
  EXPECT_NE(message.find("field 'ref_x_m' (column 2): value '777"), std::string::npos) << message.substr(0, 400);
  EXPECT_NE(message.find("(100001 bytes in all)"), std::string::npos) << message.substr(0, 400);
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
