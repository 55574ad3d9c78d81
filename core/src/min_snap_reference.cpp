#include "quadfault/core/min_snap_reference.hpp"

#include <algorithm>

#include <Eigen/LU>

#include "quadfault/core/fields.hpp"
#include "quadfault/core/validation.hpp"

namespace quadfault::core {

namespace {

constexpr int kCoeffs = 8;
/// How far a solved segment's end may be from its waypoint (a good solve: about 1e-12 m).
constexpr double kWaypointTolerance_m = 1e-6;

/// d^n/ds^n of s^j at s: j!/(j-n)! s^(j-n) (0 for j < n).
double power_derivative(int j, int n, double s) {
  if (j < n) return 0.0;
  double factor = 1.0;
  for (int i = 0; i < n; ++i) factor *= j - i;
  double power = 1.0;
  for (int i = 0; i < j - n; ++i) power *= s;
  return factor * power;
}

}  // namespace

void MinSnapParams::validate() const {
  if (waypoints_W_m.size() < 2)
    fail_parameter("MinSnapParams", "waypoints_W_m", static_cast<double>(waypoints_W_m.size()),
                   "needs at least 2 waypoints");
  for (std::size_t k = 0; k < waypoints_W_m.size(); ++k) {
    for (int i = 0; i < 3; ++i) require_finite("MinSnapParams", "waypoints_W_m", waypoints_W_m[k][i]);
    if (k > 0 && waypoints_W_m[k] == waypoints_W_m[k - 1])
      fail_parameter("MinSnapParams", "waypoints_W_m", static_cast<double>(k),
                     "waypoint repeats the one before it (a segment of zero length)");
  }
  require_positive("MinSnapParams", "average_speed_mps", average_speed_mps);
  require_finite("MinSnapParams", "start_s", start_s);
  require_finite("MinSnapParams", "yaw_rad", yaw_rad);
}

MinSnapReference::MinSnapReference(const MinSnapParams& p) : yaw_rad_(p.yaw_rad) {
  p.validate();
  first_m_ = p.waypoints_W_m.front();
  last_m_ = p.waypoints_W_m.back();
  const int N = static_cast<int>(p.waypoints_W_m.size()) - 1;
  std::vector<double> T(static_cast<std::size_t>(N));
  knot_s_.push_back(p.start_s);
  for (int k = 0; k < N; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    T[uk] = (p.waypoints_W_m[uk + 1] - p.waypoints_W_m[uk]).norm() / p.average_speed_mps;
    knot_s_.push_back(knot_s_.back() + T[uk]);
  }
  const int n = kCoeffs * N;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 3);
  int row = 0;
  const auto col = [](int segment, int j) { return kCoeffs * segment + j; };
  for (int k = 0; k < N; ++k) {  // through both waypoints of each segment
    const auto uk = static_cast<std::size_t>(k);
    A(row, col(k, 0)) = 1.0;
    b.row(row++) = p.waypoints_W_m[uk].transpose();
    for (int j = 0; j < kCoeffs; ++j) A(row, col(k, j)) = 1.0;
    b.row(row++) = p.waypoints_W_m[uk + 1].transpose();
  }
  for (int d = 1; d <= 3; ++d) {  // at rest at both ends: velocity, acceleration, jerk zero
    A(row++, col(0, d)) = power_derivative(d, d, 0.0);
    for (int j = 0; j < kCoeffs; ++j) A(row, col(N - 1, j)) = power_derivative(j, d, 1.0);
    ++row;
  }
  // Interior knots: d^d/dt^d = (1/T^d) d^d/ds^d continuous for d = 1..6; the row is scaled by T_k^d.
  for (int k = 0; k + 1 < N; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    double ratio = 1.0;
    for (int d = 1; d <= 6; ++d) {
      ratio *= T[uk] / T[uk + 1];
      for (int j = 0; j < kCoeffs; ++j) A(row, col(k, j)) = power_derivative(j, d, 1.0);
      A(row, col(k + 1, d)) = -ratio * power_derivative(d, d, 0.0);
      ++row;
    }
  }
  const Eigen::MatrixXd c = A.fullPivLu().solve(b);
  segments_.resize(static_cast<std::size_t>(N));
  for (int k = 0; k < N; ++k) segments_[static_cast<std::size_t>(k)] = c.middleRows(col(k, 0), kCoeffs);
  // Each segment must start and end at its waypoints (s = 0: the first coefficient row; s = 1: their
  // sum). The continuity rows carry (T_k / T_k+1)^d up to d = 6: segments of very different
  // durations make the system lose rank, and the LU solve then returns zeros without an error.
  for (int k = 0; k < N; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    const double miss_m = std::max((segments_[uk].row(0).transpose() - p.waypoints_W_m[uk]).norm(),
                                   (segments_[uk].colwise().sum().transpose() - p.waypoints_W_m[uk + 1]).norm());
    if (!(miss_m <= kWaypointTolerance_m))
      fail_parameter("MinSnapParams", "waypoints_W_m", static_cast<double>(k + 1),
                     "the solve misses the segment to this waypoint by " + number_text(miss_m) +
                         " m: segments of very different durations (this one lasts " + number_text(T[uk]) + " s)");
  }
}

Reference MinSnapReference::at(double t_s) const noexcept {
  Reference r;
  r.yaw_rad = yaw_rad_;
  if (t_s <= knot_s_.front()) {
    r.pos_W_m = first_m_;
    return r;
  }
  if (t_s >= knot_s_.back()) {
    r.pos_W_m = last_m_;
    return r;
  }
  const auto k = static_cast<std::size_t>(
      std::upper_bound(knot_s_.begin(), knot_s_.end(), t_s) - knot_s_.begin() - 1);
  const double T = knot_s_[k + 1] - knot_s_[k];
  const double s = (t_s - knot_s_[k]) / T;
  const Coefficients& c = segments_[k];
  Vec3* out[5] = {&r.pos_W_m, &r.vel_W_mps, &r.acc_W_mps2, &r.jerk_W_mps3, &r.snap_W_mps4};
  double scale = 1.0;
  for (int d = 0; d <= 4; ++d) {
    Vec3 v = Vec3::Zero();
    for (int j = d; j < kCoeffs; ++j) v += power_derivative(j, d, s) * c.row(j).transpose();
    *out[d] = v * scale;
    scale /= T;
  }
  return r;
}

}  // namespace quadfault::core
