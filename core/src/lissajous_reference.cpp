#include "quadfault/core/lissajous_reference.hpp"

#include <cmath>
#include <numbers>

#include "quadfault/core/validation.hpp"

namespace quadfault::core {

void LissajousParams::validate() const {
  for (int i = 0; i < 3; ++i) {
    require_finite("LissajousParams", "centre_W_m", centre_W_m[i]);
    require_non_negative("LissajousParams", "amplitude_m", amplitude_m[i]);
    require_finite("LissajousParams", "harmonic", harmonic[i]);
    require_finite("LissajousParams", "phase_rad", phase_rad[i]);
  }
  if (!(amplitude_m.maxCoeff() > 0.0))
    fail_parameter("LissajousParams", "amplitude_m", amplitude_m.maxCoeff(), "needs one axis > 0");
  require_positive("LissajousParams", "period_s", period_s);
  require_finite("LissajousParams", "start_s", start_s);
  require_positive("LissajousParams", "ramp_s", ramp_s);
  require_finite("LissajousParams", "yaw_rad", yaw_rad);
}

LissajousReference::LissajousReference(const LissajousParams& p)
    : p_((p.validate(), p)), phase_(p.start_s, p.ramp_s, 2.0 * std::numbers::pi / p.period_s) {}

Reference LissajousReference::at(double t_s) const noexcept {
  const PhaseDerivatives th = phase_.at(t_s);
  CurveDerivatives f;
  for (int i = 0; i < 3; ++i) {
    // d^n/dtheta^n of A sin(n theta + phi): A k^n sin(k theta + phi + n pi/2).
    const double k = p_.harmonic[i], A = p_.amplitude_m[i];
    const double s = std::sin(k * th[0] + p_.phase_rad[i]), c = std::cos(k * th[0] + p_.phase_rad[i]);
    f[0][i] = p_.centre_W_m[i] + A * s;
    f[1][i] = A * k * c;
    f[2][i] = -A * k * k * s;
    f[3][i] = -A * k * k * k * c;
    f[4][i] = A * k * k * k * k * s;
  }
  Reference r;
  compose_curve(f, th, r);
  r.yaw_rad = p_.yaw_rad;
  return r;
}

}  // namespace quadfault::core
