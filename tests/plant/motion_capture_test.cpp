// MotionCapture's velocity estimate and noise.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "quadfault/plant/detail/motion_capture.hpp"

namespace quadfault::plant {
namespace {

const std::vector<std::unique_ptr<SensorPerturbation>> kNone;

TEST(MotionCapture, ConstantVelocityIsEstimatedExactly) {
  // x(t) = x0 + v t sampled at 200 Hz: the least-squares slope of any window is v (tolerance 1e-9).
  for (int window : {2, 3, 5}) {
    MotionCapture mocap(0.005, window, 0.0, 0.0);
    std::mt19937_64 rng(1);
    const core::Vec3 v(0.3, -1.2, 2.0), x0(1.0, 2.0, 3.0);
    for (int k = 0; k < 10; ++k) mocap.sample(k * 0.005, x0 + v * (k * 0.005), core::Vec3::Zero(), rng, kNone);
    EXPECT_LT((mocap.measurement().vel_W_mps - v).norm(), 1e-9) << "window " << window;
  }
}

TEST(MotionCapture, CentralDifferenceLagsHalfTheWindowUnderAcceleration) {
  // x = a t^2 / 2: the N = 3 slope at sample k is a (t_k - h), i.e. the velocity one sample ago.
  MotionCapture mocap(0.005, 3, 0.0, 0.0);
  std::mt19937_64 rng(1);
  const double a = 2.0;
  for (int k = 0; k <= 20; ++k) {
    const double t = k * 0.005;
    mocap.sample(t, core::Vec3(0.0, 0.0, 0.5 * a * t * t), core::Vec3::Zero(), rng, kNone);
  }
  EXPECT_NEAR(mocap.measurement().vel_W_mps.z(), a * (0.1 - 0.005), 1e-9);
}

TEST(MotionCapture, NoiseHasTheConfiguredSpread) {
  // 20000 samples of 1 mm noise: the sample standard deviation is within 3 % of 1 mm (its standard
  // error is 1 / sqrt(2 * 20000) = 0.5 %).
  MotionCapture mocap(0.005, 3, 1e-3, 0.0);
  std::mt19937_64 rng(7);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    mocap.sample(k * 0.005, core::Vec3::Zero(), core::Vec3::Zero(), rng, kNone);
    const double e = mocap.measurement().pos_W_m.x();
    sum += e;
    sum_sq += e * e;
  }
  const double std_m = std::sqrt(sum_sq / n - (sum / n) * (sum / n));
  EXPECT_NEAR(std_m, 1e-3, 3e-5);
  EXPECT_EQ(mocap.measurement().euler_rad, core::Vec3::Zero());
}

TEST(MotionCapture, WindowOutOfRangeIsASetupError) {
  EXPECT_THROW(MotionCapture(0.005, 1, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(MotionCapture(0.005, kMaxVelocityWindow + 1, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace quadfault::plant
