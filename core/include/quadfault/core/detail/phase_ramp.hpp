#pragma once
// The phase theta(t) of a periodic reference (circle, Lissajous, figure-8) with a smooth ramp-in of its
// rate, and the chain rule that turns a curve f(theta) into the reference's derivatives up to snap.
// Internal (detail/): the periodic references' headers include it; users make references through
// them.
#include <array>

#include "quadfault/core/types.hpp"

namespace quadfault::core {

/// theta and its first four time derivatives at one instant.
using PhaseDerivatives = std::array<double, 5>;
/// A curve f(theta) and its first four derivatives in theta, world frame (m, m/rad, ...).
using CurveDerivatives = std::array<Vec3, 5>;

/// theta(t) = 0 before start_s; from start_s the rate rises from 0 to rate_radps over ramp_s as
/// theta' = rate * h(tau), tau = (t - start_s) / ramp_s, with the rest-to-rest septic
/// h(tau) = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7 (h(0) = 0, h(1) = 1, h', h'', h''' = 0 at both
/// ends), so theta'' (hence the acceleration) and theta''' (the jerk) are continuous; then constant.
/// rate_radps may be negative (the other direction); ramp_s must be > 0.
class PhaseRamp {
 public:
  PhaseRamp(double start_s, double ramp_s, double rate_radps) noexcept
      : start_s_(start_s), ramp_s_(ramp_s), rate_radps_(rate_radps) {}
  [[nodiscard]] PhaseDerivatives at(double t_s) const noexcept;
  [[nodiscard]] double rate_radps() const noexcept { return rate_radps_; }
  [[nodiscard]] double ramp_s() const noexcept { return ramp_s_; }

 private:
  double start_s_, ramp_s_, rate_radps_;
};

/// Faa di Bruno's formula to fourth order: the derivatives of p(t) = f(theta(t)).
///   p'    = f1 th1
///   p''   = f2 th1^2 + f1 th2
///   p'''  = f3 th1^3 + 3 f2 th1 th2 + f1 th3
///   p'''' = f4 th1^4 + 6 f3 th1^2 th2 + f2 (3 th2^2 + 4 th1 th3) + f1 th4
/// Fills pos, vel, acc, jerk and snap of r; leaves the rest of r alone.
void compose_curve(const CurveDerivatives& f, const PhaseDerivatives& th, Reference& r) noexcept;

}  // namespace quadfault::core
