#pragma once
// A Lissajous curve y_r,i = centre_i + amplitude_i sin(harmonic_i theta + phase_i), i = x, y, z, whose
// base phase theta rises smoothly to 2 pi / period_s (phase_ramp.hpp). RotorPy's lissajous_traj.py
// writes the same family with per-axis frequencies; the figure-8 (figure8_reference.hpp) is the member
// with harmonics (1, 2) and amplitudes (a, a/2). Before start_s it holds its theta = 0 point.
#include "quadfault/core/detail/phase_ramp.hpp"
#include "quadfault/core/reference_trajectory.hpp"

namespace quadfault::core {

struct LissajousParams {
  Vec3 centre_W_m = Vec3(0.0, 0.0, 1.0);
  Vec3 amplitude_m = Vec3(1.0, 1.0, 0.0);   ///< per axis, >= 0, not all zero
  Vec3 harmonic = Vec3(1.0, 2.0, 0.0);      ///< per-axis multiple of the base phase, finite
  Vec3 phase_rad = Vec3::Zero();            ///< per-axis phase offset
  double period_s = 10.0;                   ///< of the base phase, > 0
  double start_s = 0.0;
  double ramp_s = 2.0;                      ///< duration of the rate ramp-in, > 0
  double yaw_rad = 0.0;
  void validate() const;  ///< throws InvalidParameter naming the field
};

class LissajousReference final : public ReferenceTrajectory {
 public:
  explicit LissajousReference(const LissajousParams& p);  ///< validates p
  [[nodiscard]] Reference at(double t_s) const noexcept override;

 private:
  LissajousParams p_;
  PhaseRamp phase_;
};

}  // namespace quadfault::core
