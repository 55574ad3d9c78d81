#pragma once
// The figure-8 as RotorPy and safe-control-gym fly it: Gerono's lemniscate in the horizontal plane,
//   x = c_x + a sin(theta),  y = c_y + a sin(theta) cos(theta) = c_y + (a / 2) sin(2 theta),
// (safe-control-gym benchmark_env.py `figure8`; RotorPy lissajous_traj.py at a:b = 1:2), i.e. the
// Lissajous curve with harmonics (1, 2, 0) and amplitudes (a, a/2, 0). Its speed
// a theta' sqrt(cos^2 theta + cos^2 2 theta) peaks at the crossing (theta = 0): sqrt(2) a theta'.
#include "quadfault/core/lissajous_reference.hpp"

namespace quadfault::core {

struct Figure8Params {
  Vec3 centre_W_m = Vec3(0.0, 0.0, 1.0);   ///< the crossing; the flight starts there
  double amplitude_m = 1.0;              ///< a: half the length of the figure along x, > 0
  double peak_speed_mps = 1.0;           ///< speed at the crossing once ramped in, > 0
  double start_s = 0.0;
  double ramp_s = 2.0;
  double yaw_rad = 0.0;
};

/// The Lissajous parameters of this figure-8: period 2 pi / theta' with theta' = v_peak / (sqrt 2 a).
[[nodiscard]] LissajousParams figure8_params(const Figure8Params& p);

}  // namespace quadfault::core
