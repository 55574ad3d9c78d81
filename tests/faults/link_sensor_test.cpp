// Delay jitter (bounds, mean, spread, loss) and motion-capture noise (spread), and their seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/delay_jitter.hpp"
#include "quadfault/faults/sensor_noise.hpp"

namespace quadfault::faults {
namespace {

std::vector<double> jitter_samples(const DelayJitterParams& params, std::uint64_t seed, int n) {
  DelayJitter jitter(params);
  std::mt19937_64 rng(seed);
  std::vector<double> out;
  for (int k = 0; k < n; ++k) out.push_back(jitter.extra_delay_s(0.02 * k, rng));
  return out;
}

struct Moments {
  double mean, std;
};
Moments moments(const std::vector<double>& x) {
  double sum = 0.0, sum2 = 0.0;
  for (double v : x) {
    sum += v;
    sum2 += v * v;
  }
  const double n = static_cast<double>(x.size());
  return {sum / n, std::sqrt(sum2 / n - (sum / n) * (sum / n))};
}

TEST(DelayJitter, StaysWithinBoundsWithTheConfiguredMeanAndBetaSpread) {
  // max 0.03 s, mean 0.01 s: p = 1/3, Beta(2/3, 4/3), whose standard deviation is
  // sqrt(a b / ((a + b)^2 (a + b + 1))) = sqrt((8/9) / 12) = 0.27217, times 0.03 = 0.0081650 s.
  // 100000 samples: the mean's standard error is 2.6e-5 s (tolerance 1e-4 s), the spread's about
  // 0.3 % (tolerance 2 %). Measured: mean 0.0099889 s, standard deviation 0.0081482 s.
  const std::vector<double> x = jitter_samples({Schedule{0.0, std::nullopt}, 0.01, 0.03, 0.0}, 1, 100000);
  EXPECT_GE(*std::min_element(x.begin(), x.end()), 0.0);
  EXPECT_LE(*std::max_element(x.begin(), x.end()), 0.03);
  const Moments m = moments(x);
  EXPECT_NEAR(m.mean, 0.01, 1e-4);
  EXPECT_NEAR(m.std, 0.0081650, 0.02 * 0.0081650);
}

TEST(DelayJitter, MidpointMeanIsUniform) {
  // mean = max / 2 gives Beta(1, 1): uniform on [0, 0.02], standard deviation 0.02 / sqrt(12) =
  // 0.0057735 s (measured 0.0057676 s, mean 0.0100024 s).
  const Moments m = moments(jitter_samples({Schedule{0.0, std::nullopt}, 0.01, 0.02, 0.0}, 2, 100000));
  EXPECT_NEAR(m.mean, 0.01, 1e-4);
  EXPECT_NEAR(m.std, 0.02 / std::sqrt(12.0), 0.02 * 0.02 / std::sqrt(12.0));
}

TEST(DelayJitter, LosesTheConfiguredFractionOfPacketsOnlyWhileScheduled) {
  // p = 0.1 over 100000 packets: standard error 0.00095, tolerance 0.004 (measured 0.09968).
  DelayJitter jitter({Schedule{1.0, 2.0}, 0.01, 0.02, 0.1});
  std::mt19937_64 rng(3);
  int lost = 0;
  constexpr int kPackets = 100000;
  for (int k = 0; k < kPackets; ++k) lost += jitter.lost(1.5, rng) ? 1 : 0;
  EXPECT_NEAR(lost / static_cast<double>(kPackets), 0.1, 0.004);
  EXPECT_FALSE(jitter.lost(0.5, rng));
  EXPECT_EQ(jitter.extra_delay_s(2.0, rng), 0.0);
}

TEST(DelayJitter, SameSeedSameSequenceDifferentSeedDifferent) {
  const DelayJitterParams p{Schedule{0.0, std::nullopt}, 0.01, 0.02, 0.0};
  EXPECT_EQ(jitter_samples(p, 9, 200), jitter_samples(p, 9, 200));
  EXPECT_NE(jitter_samples(p, 9, 200), jitter_samples(p, 10, 200));
}

TEST(DelayJitter, RejectsAMeanOutsideTheBound) {
  EXPECT_THROW(DelayJitter({Schedule{}, 0.03, 0.02, 0.0}), InvalidParameter);
  EXPECT_THROW(DelayJitter({Schedule{}, 0.0, 0.02, 0.0}), InvalidParameter);
  EXPECT_THROW(DelayJitter({Schedule{}, 0.01, 0.02, 1.0}), InvalidParameter);
}

std::vector<double> noise_samples(std::uint64_t seed, int n) {
  SensorNoise noise({Schedule{0.0, std::nullopt}, 0.002, 0.01});
  std::mt19937_64 rng(seed);
  std::vector<double> out;
  for (int k = 0; k < n; ++k) {
    core::Vec3 pos(1.0, 2.0, 3.0), euler = core::Vec3::Zero();
    noise.perturb(0.005 * k, rng, pos, euler);
    out.push_back(pos.x() - 1.0);
    out.push_back(euler.z());
  }
  return out;
}

TEST(SensorNoise, HasTheConfiguredSpread) {
  // 50000 samples of each: the sample sigma's relative standard error is 1 / sqrt(2 n) = 0.3 %;
  // tolerance 2 % (measured 0.0019990 m and 0.0099727 rad).
  const std::vector<double> x = noise_samples(4, 50000);
  std::vector<double> pos, att;
  for (std::size_t i = 0; i < x.size(); i += 2) {
    pos.push_back(x[i]);
    att.push_back(x[i + 1]);
  }
  EXPECT_NEAR(moments(pos).std, 0.002, 0.02 * 0.002);
  EXPECT_NEAR(moments(att).std, 0.01, 0.02 * 0.01);
  EXPECT_NEAR(moments(pos).mean, 0.0, 4e-5);
}

TEST(SensorNoise, SameSeedSameSequenceDifferentSeedDifferent) {
  EXPECT_EQ(noise_samples(4, 100), noise_samples(4, 100));
  EXPECT_NE(noise_samples(4, 100), noise_samples(5, 100));
}

TEST(SensorNoise, GyroAndAccelerometerHaveTheConfiguredBiasAndSpread) {
  // Seeded run of 50000 attitude steps on a vehicle at rest (true gyro 0, accelerometer (0, 0, g)):
  // gyro - truth has mean = bias (standard error 0.01 / sqrt(50000) = 4.5e-5 rad/s, tolerance
  // 2e-4) and sigma 0.01 rad/s; accelerometer - truth mean 0 and sigma 0.05 m/s^2 (the sample
  // sigma's relative standard error 0.3 %, tolerance 2 %).
  SensorNoiseParams p{Schedule{0.0, std::nullopt}, 0.0, 0.0};
  p.gyro_std_radps = 0.01;
  p.gyro_bias_B_radps = core::Vec3(0.02, -0.01, 0.005);
  p.accel_std_mps2 = 0.05;
  SensorNoise noise(p);
  std::mt19937_64 rng(6);
  std::vector<double> gyro[3], accel[3];
  for (int k = 0; k < 50000; ++k) {
    core::AttitudeMeasurement m;
    m.specific_force_B_mps2 = core::Vec3(0.0, 0.0, 9.81);
    noise.perturb_onboard(0.002 * k, rng, m);
    for (int i = 0; i < 3; ++i) {
      gyro[i].push_back(m.gyro_B_radps[i]);
      accel[i].push_back(m.specific_force_B_mps2[i] - (i == 2 ? 9.81 : 0.0));
    }
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(moments(gyro[i]).mean, p.gyro_bias_B_radps[i], 2e-4) << i;
    EXPECT_NEAR(moments(gyro[i]).std, 0.01, 0.02 * 0.01) << i;
    EXPECT_NEAR(moments(accel[i]).mean, 0.0, 1e-3) << i;
    EXPECT_NEAR(moments(accel[i]).std, 0.05, 0.02 * 0.05) << i;
  }
}

TEST(SensorNoise, ImuErrorsOnlyWhileScheduledAndNoneWithoutTheFields) {
  SensorNoiseParams p{Schedule{1.0, 2.0}, 0.0, 0.0};
  p.gyro_std_radps = 0.01;
  p.gyro_bias_B_radps = core::Vec3(0.1, 0.0, 0.0);
  SensorNoise noise(p);
  std::mt19937_64 rng(1), untouched(1);
  core::AttitudeMeasurement m;
  m.specific_force_B_mps2 = core::Vec3(0.0, 0.0, 9.81);
  noise.perturb_onboard(0.5, rng, m);
  EXPECT_EQ(m.gyro_B_radps, core::Vec3::Zero());
  EXPECT_EQ(rng, untouched);  // nothing drawn outside the schedule
  noise.perturb_onboard(1.5, rng, m);
  EXPECT_NEAR(m.gyro_B_radps.x(), 0.1, 0.06);  // bias + one 0.01 draw (6 sigma)
  EXPECT_EQ(m.specific_force_B_mps2, core::Vec3(0.0, 0.0, 9.81));  // no accelerometer noise configured
  // A file without the on-board fields (the catalog's): the IMU is untouched and nothing drawn.
  SensorNoise mocap_only({Schedule{0.0, std::nullopt}, 0.002, 0.01});
  core::AttitudeMeasurement m2;
  m2.specific_force_B_mps2 = core::Vec3(0.0, 0.0, 9.81);
  std::mt19937_64 rng2(3), same(3);
  mocap_only.perturb_onboard(0.5, rng2, m2);
  EXPECT_EQ(m2.gyro_B_radps, core::Vec3::Zero());
  EXPECT_EQ(m2.specific_force_B_mps2, core::Vec3(0.0, 0.0, 9.81));
  EXPECT_EQ(rng2, same);
}

TEST(SensorNoise, RejectsOutOfRangeImuFields) {
  SensorNoiseParams p{Schedule{0.0, std::nullopt}, 0.0, 0.0};
  p.gyro_std_radps = -0.1;
  EXPECT_THROW(SensorNoise{p}, InvalidParameter);
  p.gyro_std_radps = 0.0;
  p.gyro_bias_B_radps.y() = 2.0;
  EXPECT_THROW(SensorNoise{p}, InvalidParameter);
  p.gyro_bias_B_radps.y() = 0.0;
  p.accel_std_mps2 = std::nan("");
  EXPECT_THROW(SensorNoise{p}, InvalidParameter);
}

}  // namespace
}  // namespace quadfault::faults
