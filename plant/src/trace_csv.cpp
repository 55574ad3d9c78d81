#include "quadfault/plant/trace_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <string_view>

#include "quadfault/core/detail/shown_text.hpp"

namespace quadfault::plant {
namespace {

constexpr const char* kHeader =
    "t_s,ref_x_m,ref_y_m,ref_z_m,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_rad,pitch_rad,yaw_rad,"
    "rotor1_rpm,rotor2_rpm,rotor3_rpm,rotor4_rpm,west_x_mps2,west_y_mps2,west_z_mps2,"
    "w_x_mps2,w_y_mps2,w_z_mps2,cmd_roll_rad,cmd_pitch_rad,cmd_yaw_rad,cmd_thrust_N,mocap_age_s\n";

template <class Vector>
void append(fmt::memory_buffer& buf, const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) fmt::format_to(std::back_inserter(buf), ",{}", v[i]);
}

constexpr int kColumns = 28;

/// The name of column c (0-based) in kHeader.
std::string column_name(int c) {
  const std::string_view header(kHeader, std::char_traits<char>::length(kHeader) - 1);  // without '\n'
  std::size_t begin = 0;
  for (int i = 0; i < c; ++i) begin = header.find(',', begin) + 1;
  return std::string(header.substr(begin, header.find(',', begin) - begin));
}

/// Parses one CSV row into its kColumns numbers.
std::array<double, kColumns> parse_row(const std::string& line, const std::string& source, int line_no) {
  std::array<double, kColumns> v{};
  const char* p = line.data();
  const char* const end = line.data() + line.size();
  for (int c = 0; c < kColumns; ++c) {
    if (c > 0 && p == end)
      throw TraceCsvError(source, line_no, column_name(c), c + 1, "",
                          fmt::format("missing: the row has {} of the {} fields", c, kColumns));
    const char* const field_end = std::find(p, end, ',');
    const auto [next, ec] = std::from_chars(p, field_end, v[static_cast<std::size_t>(c)]);
    if (ec != std::errc() || next != field_end)
      throw TraceCsvError(source, line_no, column_name(c), c + 1, std::string(p, field_end), "not a number");
    if (c == kColumns - 1 && field_end != end)
      throw TraceCsvError(source, line_no, "", 0, std::string(field_end, end),
                          fmt::format("more than the {} fields of a trace row", kColumns));
    p = field_end == end ? end : field_end + 1;
  }
  return v;
}

std::string located(const std::string& source, int line, const std::string& field, int column,
                    const std::string& value, const std::string& reason) {
  const std::string where = fmt::format("{}:{}", core::shown(source), line);
  if (field.empty()) return fmt::format("{}: value '{}': {}", where, core::shown(value), reason);
  return fmt::format("{}: field '{}' (column {}): value '{}': {}", where, field, column, core::shown(value), reason);
}

}  // namespace

TraceCsvError::TraceCsvError(const std::string& source, int line, std::string field, int column,
                             const std::string& value, const std::string& reason)
    : std::runtime_error(located(source, line, field, column, value, reason)), line_(line), field_(std::move(field)) {}

FlightResult read_trace_csv(std::istream& in, const std::string& source) {
  FlightResult result;
  std::string line;
  if (!std::getline(in, line) || in.eof() || line + "\n" != kHeader)
    throw TraceCsvError(source, 1, "", 0, line, "not a quadfault trace (the header differs from write_trace_csv's)");
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    // write_trace_csv ends every row with '\n': a last row without one was cut short.
    if (in.eof()) throw TraceCsvError(source, line_no, "", 0, line, "the row has no line end (a truncated file?)");
    const auto v = parse_row(line, source, line_no);
    if (!std::isfinite(v[0]))
      throw TraceCsvError(source, line_no, column_name(0), 1, fmt::format("{}", v[0]), "must be finite");
    if (!result.trace.empty() && !(v[0] > result.trace.back().t_s))
      throw TraceCsvError(source, line_no, column_name(0), 1, fmt::format("{}", v[0]),
                          fmt::format("must be after the previous row's {}", result.trace.back().t_s));
    TraceSample s;
    s.t_s = v[0];
    s.ref_pos_W_m = core::Vec3(v[1], v[2], v[3]);
    s.pos_W_m = core::Vec3(v[4], v[5], v[6]);
    s.vel_W_mps = core::Vec3(v[7], v[8], v[9]);
    s.euler_rad = core::Vec3(v[10], v[11], v[12]);
    s.rotor_speed_rpm = core::Vec4(v[13], v[14], v[15], v[16]);
    s.dist_est_W_mps2 = core::Vec3(v[17], v[18], v[19]);
    s.dist_true_W_mps2 = core::Vec3(v[20], v[21], v[22]);
    s.command = CommandSample{v[23], v[24], v[25], v[26]};
    s.mocap_age_s = v[27];
    result.trace.push_back(s);
  }
  result.end_time_s = result.trace.empty() ? 0.0 : result.trace.back().t_s;
  return result;
}

void write_trace_csv(std::ostream& out, const FlightResult& result) {
  fmt::memory_buffer buf;
  buf.append(std::string_view(kHeader));
  for (const TraceSample& s : result.trace) {
    fmt::format_to(std::back_inserter(buf), "{}", s.t_s);
    append(buf, s.ref_pos_W_m);
    append(buf, s.pos_W_m);
    append(buf, s.vel_W_mps);
    append(buf, s.euler_rad);
    append(buf, s.rotor_speed_rpm);
    append(buf, s.dist_est_W_mps2);
    append(buf, s.dist_true_W_mps2);
    fmt::format_to(std::back_inserter(buf), ",{},{},{},{},{}\n", s.command.roll_rad, s.command.pitch_rad,
                   s.command.yaw_rad, s.command.thrust_N, s.mocap_age_s);
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

}  // namespace quadfault::plant
