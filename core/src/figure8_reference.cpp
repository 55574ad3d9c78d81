#include "quadfault/core/figure8_reference.hpp"

#include <cmath>
#include <numbers>

#include "quadfault/core/validation.hpp"

namespace quadfault::core {

LissajousParams figure8_params(const Figure8Params& p) {
  require_positive("Figure8Params", "amplitude_m", p.amplitude_m);
  require_positive("Figure8Params", "peak_speed_mps", p.peak_speed_mps);
  LissajousParams l;
  l.centre_W_m = p.centre_W_m;
  l.amplitude_m = Vec3(p.amplitude_m, 0.5 * p.amplitude_m, 0.0);
  l.harmonic = Vec3(1.0, 2.0, 0.0);
  l.phase_rad = Vec3::Zero();
  const double rate_radps = p.peak_speed_mps / (std::numbers::sqrt2 * p.amplitude_m);
  l.period_s = 2.0 * std::numbers::pi / rate_radps;
  l.start_s = p.start_s;
  l.ramp_s = p.ramp_s;
  l.yaw_rad = p.yaw_rad;
  return l;
}

}  // namespace quadfault::core
