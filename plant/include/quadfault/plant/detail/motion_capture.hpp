#pragma once
// Motion capture and the ground station's state estimate (section 5.3.1): pose sampled at
// mocap_hz with optional noise; velocity estimated from the pose samples.
// Internal (detail/): the flight's data (plant/src/flight_data.hpp).
#include <array>
#include <memory>
#include <random>
#include <span>

#include "quadfault/core/types.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::plant {

inline constexpr int kMaxVelocityWindow = 16;

/// Velocity estimator: the slope of the least-squares line through the last N position samples
/// (N = window, uniformly spaced by the sample period h):
///   v = sum_k (k - kbar) x_k / (h sum_k (k - kbar)^2),
/// exact for motion at constant velocity, a lag of (N - 1) h / 2 otherwise, and it divides white
/// position noise by h sqrt(N (N^2 - 1) / 12). N = 2 is the backward difference; the default N = 3
/// is the central difference (x_k - x_{k-2}) / 2h, 5 ms of lag at 200 Hz. Until N samples exist it
/// uses those it has (zero velocity from a single sample). After a dropout the window starts again
/// from the first new sample (the gap would break the uniform spacing) and the velocity held from
/// before the gap is kept until two new samples exist.
class MotionCapture {
 public:
  /// Throws std::invalid_argument when window is outside [2, kMaxVelocityWindow] or period_s <= 0.
  MotionCapture(double period_s, int window, double pos_noise_std_m, double att_noise_std_rad);

  void reset() noexcept;
  /// One sample of the true pose at t_s: adds Gaussian noise (if any), then every perturbation,
  /// then updates the estimate. Allocates nothing.
  void sample(double t_s, const core::Vec3& pos_W_m, const core::Vec3& euler_rad, std::mt19937_64& rng,
              std::span<const std::unique_ptr<SensorPerturbation>> perturbations) noexcept;
  /// The ground station's latest estimate.
  [[nodiscard]] const core::PositionMeasurement& measurement() const noexcept { return meas_; }
  /// Whether the last sample due was dropped (SensorPerturbation::drops_sample): the ground station
  /// then holds its last estimate, and says so here.
  [[nodiscard]] bool stale() const noexcept { return stale_; }
  /// Age (s) at now_s of the sample the estimate was made from (0 right after a sample).
  [[nodiscard]] double age_s(double now_s) const noexcept { return now_s - last_sample_s_; }

 private:
  double period_s_;
  int window_;
  double pos_noise_std_m_;
  double att_noise_std_rad_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<core::Vec3, kMaxVelocityWindow> history_{};  ///< ring of the last window_ positions
  int count_ = 0;
  int next_ = 0;
  core::PositionMeasurement meas_;
  bool stale_ = false;        ///< the last sample due was dropped
  bool gap_ = false;          ///< samples were dropped since the window was last filled
  double last_sample_s_ = 0.0;
};

}  // namespace quadfault::plant
