#include "quadfault/core/circle_reference.hpp"

#include <cmath>

#include "quadfault/core/validation.hpp"

namespace quadfault::core {

namespace {
Vec3 axis(int i) { return Vec3::Unit(i); }
}  // namespace

void CircleParams::validate() const {
  for (int i = 0; i < 3; ++i) require_finite("CircleParams", "centre_W_m", centre_W_m[i]);
  require_positive("CircleParams", "radius_m", radius_m);
  require_positive("CircleParams", "speed_mps", speed_mps);
  if (direction != 1 && direction != -1)
    fail_parameter("CircleParams", "direction", direction, "must be +1 or -1");
  require_finite("CircleParams", "phase_rad", phase_rad);
  require_finite("CircleParams", "start_s", start_s);
  require_positive("CircleParams", "ramp_s", ramp_s);
  require_finite("CircleParams", "yaw_rad", yaw_rad);
}

CircleReference::CircleReference(const CircleParams& p)
    : p_((p.validate(), p)),
      u_(axis(p.plane == CirclePlane::yz ? 1 : 0)),
      v_(axis(p.plane == CirclePlane::xy ? 1 : 2)),
      phase_(p.start_s, p.ramp_s, p.direction * p.speed_mps / p.radius_m) {}

Reference CircleReference::at(double t_s) const noexcept {
  const PhaseDerivatives th = phase_.at(t_s);
  const double angle = p_.phase_rad + th[0];
  const double c = p_.radius_m * std::cos(angle), s = p_.radius_m * std::sin(angle);
  // d^n/dtheta^n of r (cos, sin): (c, s), (-s, c), (-c, -s), (s, -c), (c, s).
  const CurveDerivatives f{p_.centre_W_m + c * u_ + s * v_, -s * u_ + c * v_, -c * u_ - s * v_,
                           s * u_ - c * v_, c * u_ + s * v_};
  Reference r;
  compose_curve(f, th, r);
  r.yaw_rad = p_.yaw_rad;
  return r;
}

}  // namespace quadfault::core
