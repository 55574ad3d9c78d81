#pragma once
// The disturbance observer of eq 19 with the saturation of eq 22.
//
// Reading (model.md section 4): w~ = lambda (x2 - v^), v^' = F0(x) + G0(x) u_applied + w~,
// v^(0) = x2(0). With lambda = 1 this is eq 19 with the velocity controller's input v, and it gives
// w~' = lambda (w - w~): a first-order low-pass estimate of the lumped disturbance w (eq 18).
// The saturation |w~| <= Mw (eq 22) acts on the observer state (anti-windup): when it clips,
// v^ is moved so that lambda (x2 - v^) equals the clipped estimate.
#include "quadfault/core/types.hpp"

namespace quadfault::core {

class DisturbanceObserver {
 public:
  DisturbanceObserver(double bandwidth_radps, double limit_mps2) noexcept
      : bandwidth_radps_(bandwidth_radps), inverse_bandwidth_s_(1.0 / bandwidth_radps), limit_mps2_(limit_mps2) {}

  /// v^(0) = x2(0): the estimate starts at zero.
  void reset(const Vec3& vel_W_mps) noexcept {
    vel_pred_W_mps_ = vel_W_mps;
    estimate_W_mps2_.setZero();
  }
  /// The estimate w~ for the current velocity x2, clipped to Mw (eq 22). Changes nothing: update()
  /// keeps it once the step has used it.
  [[nodiscard]] Vec3 estimate(const Vec3& vel_W_mps) const noexcept {
    return (bandwidth_radps_ * (vel_W_mps - vel_pred_W_mps_)).cwiseMax(-limit_mps2_).cwiseMin(limit_mps2_);
  }
  /// Keeps this step's estimate, moves v^ so that lambda (x2 - v^) equals it (anti-windup, eq 22),
  /// then integrates v^ over dt_s with the nominal acceleration of the input actually applied.
  void update(const Vec3& vel_W_mps, const Vec3& estimate_W_mps2, const Vec3& nominal_acc_W_mps2,
              double dt_s) noexcept {
    estimate_W_mps2_ = estimate_W_mps2;
    vel_pred_W_mps_ = vel_W_mps - inverse_bandwidth_s_ * estimate_W_mps2_;
    vel_pred_W_mps_ += dt_s * (nominal_acc_W_mps2 + estimate_W_mps2_);
  }
  [[nodiscard]] const Vec3& last_estimate_W_mps2() const noexcept { return estimate_W_mps2_; }

 private:
  double bandwidth_radps_;
  double inverse_bandwidth_s_;  ///< 1 / lambda: a product instead of a division in the hot step
  double limit_mps2_;
  Vec3 vel_pred_W_mps_ = Vec3::Zero();
  Vec3 estimate_W_mps2_ = Vec3::Zero();
};

}  // namespace quadfault::core
