#include "quadfault/core/reference_trajectory.hpp"

#include <algorithm>

namespace quadfault::core {

Reference StepReference::at(double t_s) const noexcept {
  Reference r;
  r.pos_W_m = t_s < t_step_s_ ? start_W_m_ : target_W_m_;
  r.yaw_rad = yaw_rad_;
  return r;
}

RampReference::RampReference(const Vec3& start_W_m, const Vec3& target_W_m, double t_start_s,
                             double speed_mps, double yaw_rad)
    : start_W_m_(start_W_m), direction_(Vec3::Zero()), target_W_m_(target_W_m), t_start_s_(t_start_s),
      speed_mps_(speed_mps), duration_s_(0.0), yaw_rad_(yaw_rad) {
  const double distance_m = (target_W_m - start_W_m).norm();
  if (distance_m > 0.0 && speed_mps > 0.0) {
    direction_ = (target_W_m - start_W_m) / distance_m;
    duration_s_ = distance_m / speed_mps;
  }
}

Reference RampReference::at(double t_s) const noexcept {
  Reference r;
  r.yaw_rad = yaw_rad_;
  const double tau_s = t_s - t_start_s_;
  if (tau_s <= 0.0) {
    r.pos_W_m = start_W_m_;
  } else if (tau_s >= duration_s_) {
    r.pos_W_m = target_W_m_;
  } else {
    r.pos_W_m = start_W_m_ + speed_mps_ * tau_s * direction_;
    r.vel_W_mps = speed_mps_ * direction_;
  }
  return r;
}

Reference VelocityReference::at(double t_s) const noexcept {
  Reference r;
  r.yaw_rad = yaw_rad_;
  const double tau_s = std::max(0.0, t_s - t_start_s_);
  r.pos_W_m = start_W_m_ + tau_s * vel_mps_;
  for (int i = 0; i < 3; ++i)
    if (vel_mps_[i] != 0.0) r.position_loop[i] = 0.0;
  if (t_s >= t_start_s_) r.vel_W_mps = vel_mps_;
  return r;
}

}  // namespace quadfault::core
