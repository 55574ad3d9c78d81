#pragma once
// Minimum-snap piecewise polynomials through waypoints (Mellinger and Kumar, ICRA 2011; RotorPy
// minsnap.py): one degree-7 polynomial per segment and axis, at rest (velocity, acceleration, jerk
// zero) at the first and last waypoint, through every waypoint exactly.
//
// Minimising the integral of |snap|^2 over such splines gives (Euler-Lagrange: p^(8) = 0 on each
// segment; integration by parts at a knot where only the position is fixed) continuity of the
// derivatives 1..6 at every interior waypoint. Those conditions plus the waypoints and the rest
// conditions are 8 per segment: a square linear system, solved once with Eigen (one LU, three
// right-hand sides). Segment k lasts |w_k+1 - w_k| / average_speed (time allocation from an average
// speed, as RotorPy's v_avg). Two waypoints give the closed-form rest-to-rest polynomial
// w0 + (w1 - w0) (35 s^4 - 84 s^5 + 70 s^6 - 20 s^7), s the normalised time.
#include <vector>

#include <Eigen/Core>

#include "quadfault/core/reference_trajectory.hpp"

namespace quadfault::core {

struct MinSnapParams {
  std::vector<Vec3> waypoints_W_m;       ///< >= 2, consecutive ones distinct, finite
  double average_speed_mps = 1.0;      ///< > 0
  double start_s = 0.0;                ///< leaves the first waypoint here; holds it before
  double yaw_rad = 0.0;
  void validate() const;               ///< throws InvalidParameter naming the field
};

class MinSnapReference final : public ReferenceTrajectory {
 public:
  explicit MinSnapReference(const MinSnapParams& p);  ///< validates p, solves the system
  [[nodiscard]] Reference at(double t_s) const noexcept override;
  /// Time of waypoint k (start_s for k = 0).
  [[nodiscard]] double waypoint_time_s(std::size_t k) const noexcept { return knot_s_[k]; }
  [[nodiscard]] double end_s() const noexcept { return knot_s_.back(); }

 private:
  using Coefficients = Eigen::Matrix<double, 8, 3>;  ///< row j: coefficient of s^j, s in [0, 1]
  std::vector<double> knot_s_;                      ///< segment boundaries, size N + 1
  std::vector<Coefficients> segments_;              ///< size N
  Vec3 first_m_, last_m_;                           ///< held before the start and after the end
  double yaw_rad_;
};

}  // namespace quadfault::core
