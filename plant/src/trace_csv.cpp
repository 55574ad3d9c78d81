#include "quadfault/plant/trace_csv.hpp"

#include <fmt/format.h>

#include <iterator>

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

}  // namespace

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
