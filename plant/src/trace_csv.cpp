#include "quadfault/plant/trace_csv.hpp"

#include <fmt/format.h>

#include <array>

#include <charconv>
#include <iterator>
#include <stdexcept>

namespace quadfault::plant {
namespace {

constexpr const char* kHeader =
    "t_s,ref_x_m,ref_y_m,ref_z_m,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_rad,pitch_rad,yaw_rad,"
    "rotor1_rpm,rotor2_rpm,rotor3_rpm,rotor4_rpm,west_x_mps2,west_y_mps2,west_z_mps2,"
    "w_x_mps2,w_y_mps2,w_z_mps2,cmd_roll_rad,cmd_pitch_rad,cmd_yaw_rad,cmd_thrust_N\n";

template <class Vector>
void append(fmt::memory_buffer& buf, const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) fmt::format_to(std::back_inserter(buf), ",{}", v[i]);
}

constexpr int kColumns = 27;

/// Parses one CSV row into its 27 numbers.
std::array<double, kColumns> parse_row(const std::string& line, const std::string& source, int line_no) {
  std::array<double, kColumns> v{};
  const char* p = line.data();
  const char* end = line.data() + line.size();
  for (int c = 0; c < kColumns; ++c) {
    const auto [next, ec] = std::from_chars(p, end, v[static_cast<std::size_t>(c)]);
    const bool last = c == kColumns - 1;
    if (ec != std::errc() || (last ? next != end : (next == end || *next != ',')))
      throw std::runtime_error(fmt::format("{}:{}: column {}: not a number or wrong column count", source, line_no, c + 1));
    p = next + 1;
  }
  return v;
}

}  // namespace

FlightResult read_trace_csv(std::istream& in, const std::string& source) {
  FlightResult result;
  std::string line;
  if (!std::getline(in, line) || line + "\n" != kHeader)
    throw std::runtime_error(source + ":1: not a quadfault trace (header differs)");
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    const auto v = parse_row(line, source, line_no);
    TraceSample s;
    s.t_s = v[0];
    s.ref_pos_m = core::Vec3(v[1], v[2], v[3]);
    s.pos_m = core::Vec3(v[4], v[5], v[6]);
    s.vel_mps = core::Vec3(v[7], v[8], v[9]);
    s.euler_rad = core::Vec3(v[10], v[11], v[12]);
    s.rotor_speed_rpm = core::Vec4(v[13], v[14], v[15], v[16]);
    s.dist_est_mps2 = core::Vec3(v[17], v[18], v[19]);
    s.dist_true_mps2 = core::Vec3(v[20], v[21], v[22]);
    s.command = core::AttitudeCommand{v[23], v[24], v[25], v[26]};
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
    append(buf, s.ref_pos_m);
    append(buf, s.pos_m);
    append(buf, s.vel_mps);
    append(buf, s.euler_rad);
    append(buf, s.rotor_speed_rpm);
    append(buf, s.dist_est_mps2);
    append(buf, s.dist_true_mps2);
    fmt::format_to(std::back_inserter(buf), ",{},{},{},{}\n", s.command.roll_rad, s.command.pitch_rad,
                   s.command.yaw_rad, s.command.thrust_N);
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

}  // namespace quadfault::plant
