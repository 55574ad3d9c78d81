#pragma once
// A circle flown at constant speed after a smooth ramp-in of the angular rate (phase_ramp.hpp), so that
// the acceleration and jerk are continuous from the hold at the start point. Before start_s the
// reference holds the start point centre + radius (cos phase u + sin phase v).
#include "quadfault/core/detail/phase_ramp.hpp"
#include "quadfault/core/reference_trajectory.hpp"

namespace quadfault::core {

/// The plane of the circle, spanned by (u, v) with u, v world axes; positive direction turns u to v
/// (counter-clockwise seen from +Z for xy).
enum class CirclePlane { xy, xz, yz };

struct CircleParams {
  Vec3 centre_W_m = Vec3(0.0, 0.0, 1.0);
  double radius_m = 1.0;                 ///< > 0
  CirclePlane plane = CirclePlane::xy;
  double speed_mps = 1.0;                ///< cruise speed along the circle, > 0 (period = 2 pi r / v)
  int direction = 1;                     ///< +1 u towards v, -1 the other way
  double phase_rad = 0.0;                ///< angle of the start point from u
  double start_s = 0.0;                  ///< the rate ramp begins here
  double ramp_s = 2.0;                   ///< duration of the rate ramp-in, > 0
  double yaw_rad = 0.0;                  ///< constant heading
  /// Throws InvalidParameter naming the field (radius, speed, ramp <= 0, direction not +-1, non-finite).
  void validate() const;
};

class CircleReference final : public ReferenceTrajectory {
 public:
  explicit CircleReference(const CircleParams& p);  ///< validates p
  [[nodiscard]] Reference at(double t_s) const noexcept override;

 private:
  CircleParams p_;
  Vec3 u_, v_;
  PhaseRamp phase_;
};

}  // namespace quadfault::core
