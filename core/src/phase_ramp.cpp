#include "quadfault/core/detail/phase_ramp.hpp"

namespace quadfault::core {

PhaseDerivatives PhaseRamp::at(double t_s) const noexcept {
  PhaseDerivatives th{0.0, 0.0, 0.0, 0.0, 0.0};
  const double since_s = t_s - start_s_;
  if (since_s <= 0.0) return th;
  const double w = rate_radps_;
  if (since_s >= ramp_s_) {
    // The ramp covers w * ramp_s * integral_0^1 h = w * ramp_s / 2 of phase.
    th[0] = w * (0.5 * ramp_s_ + (since_s - ramp_s_));
    th[1] = w;
    return th;
  }
  const double T = ramp_s_;
  const double s = since_s / T;
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  // H = integral h = 7 s^5 - 14 s^6 + 10 s^7 - 5/2 s^8; h; h' ; h''; h''' (in tau).
  const double H = s4 * s * (7.0 + s * (-14.0 + s * (10.0 - 2.5 * s)));
  const double h = s4 * (35.0 + s * (-84.0 + s * (70.0 - 20.0 * s)));
  const double dh = s3 * (140.0 + s * (-420.0 + s * (420.0 - 140.0 * s)));
  const double d2h = s2 * (420.0 + s * (-1680.0 + s * (2100.0 - 840.0 * s)));
  const double d3h = s * (840.0 + s * (-5040.0 + s * (8400.0 - 4200.0 * s)));
  th[0] = w * T * H;
  th[1] = w * h;
  th[2] = w * dh / T;
  th[3] = w * d2h / (T * T);
  th[4] = w * d3h / (T * T * T);
  return th;
}

void compose_curve(const CurveDerivatives& f, const PhaseDerivatives& th, Reference& r) noexcept {
  const double t1 = th[1], t2 = th[2], t3 = th[3], t4 = th[4];
  r.pos_W_m = f[0];
  r.vel_W_mps = f[1] * t1;
  r.acc_W_mps2 = f[2] * (t1 * t1) + f[1] * t2;
  r.jerk_W_mps3 = f[3] * (t1 * t1 * t1) + f[2] * (3.0 * t1 * t2) + f[1] * t3;
  r.snap_W_mps4 = f[4] * (t1 * t1 * t1 * t1) + f[3] * (6.0 * t1 * t1 * t2) +
                f[2] * (3.0 * t2 * t2 + 4.0 * t1 * t3) + f[1] * t4;
}

}  // namespace quadfault::core
