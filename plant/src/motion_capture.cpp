#include "quadfault/plant/detail/motion_capture.hpp"

#include <stdexcept>
#include <string>

namespace quadfault::plant {

MotionCapture::MotionCapture(double period_s, int window, double pos_noise_std_m,
                             double att_noise_std_rad)
    : period_s_(period_s),
      window_(window),
      pos_noise_std_m_(pos_noise_std_m),
      att_noise_std_rad_(att_noise_std_rad) {
  if (!(period_s > 0.0))
    throw std::invalid_argument("MotionCapture: period_s = " + std::to_string(period_s) + ", must be > 0");
  if (window < 2 || window > kMaxVelocityWindow)
    throw std::invalid_argument("SensorParams.velocity_window_samples = " + std::to_string(window) +
                                ", must be in [2, " + std::to_string(kMaxVelocityWindow) + "]");
}

void MotionCapture::reset() noexcept {
  normal_.reset();
  count_ = 0;
  next_ = 0;
  meas_ = core::PositionMeasurement{};
  stale_ = gap_ = false;
  last_sample_s_ = 0.0;
}

void MotionCapture::sample(double t_s, const core::Vec3& pos_W_m, const core::Vec3& euler_rad,
                           std::mt19937_64& rng,
                           std::span<const std::unique_ptr<SensorPerturbation>> perturbations) noexcept {
  bool dropped = false;
  for (const auto& perturbation : perturbations) dropped = perturbation->drops_sample(t_s) || dropped;
  if (dropped) {
    stale_ = gap_ = true;
    return;
  }
  stale_ = false;
  last_sample_s_ = t_s;
  const bool restarted = gap_;
  if (gap_) {
    gap_ = false;
    count_ = next_ = 0;
  }
  core::Vec3 pos = pos_W_m;
  core::Vec3 euler = euler_rad;
  if (pos_noise_std_m_ > 0.0)
    for (int i = 0; i < 3; ++i) pos[i] += pos_noise_std_m_ * normal_(rng);
  if (att_noise_std_rad_ > 0.0)
    for (int i = 0; i < 3; ++i) euler[i] += att_noise_std_rad_ * normal_(rng);
  for (const auto& perturbation : perturbations) perturbation->perturb(t_s, rng, pos, euler);

  history_[static_cast<std::size_t>(next_)] = pos;
  next_ = (next_ + 1) % window_;
  if (count_ < window_) ++count_;

  // Least-squares slope over the last count_ samples, oldest first (k = 0 .. n-1); right after a
  // gap one sample holds the velocity from before it.
  core::Vec3 vel = restarted && count_ < 2 ? meas_.vel_W_mps : core::Vec3::Zero();
  if (count_ >= 2) {
    const double kbar = 0.5 * (count_ - 1);
    double denominator = 0.0;
    for (int k = 0; k < count_; ++k) {
      const int slot = (next_ - count_ + k + window_) % window_;
      const double weight = k - kbar;
      vel += weight * history_[static_cast<std::size_t>(slot)];
      denominator += weight * weight;
    }
    vel /= period_s_ * denominator;
  }
  meas_.pos_W_m = pos;
  meas_.vel_W_mps = vel;
  meas_.euler_rad = euler;
}

}  // namespace quadfault::plant
