// The inline replacements of libm in the controller's hot steps (fast_trig.hpp, fixed_power.hpp)
// against libm itself, an independent implementation (glibc's correctly rounded-in-practice sin,
// cos and pow), over seeded sweeps and at the edges of their fast domains.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "quadfault/core/detail/fast_trig.hpp"
#include "quadfault/core/detail/fixed_power.hpp"
#include "quadfault/core/mixer.hpp"

namespace qc = quadfault::core;

namespace {

/// Largest |sin_cos(x) - (std::sin x, std::cos x)| over n seeded angles uniform in [-range, range].
double max_sin_cos_error(double range, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-range, range);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = angle(rng);
    const qc::SinCos sc = qc::sin_cos(x);
    worst = std::max({worst, std::abs(sc.sin - std::sin(x)), std::abs(sc.cos - std::cos(x))});
  }
  return worst;
}

/// Largest |FixedPower(a)(x) / std::pow(x, a) - 1| over n seeded x log-uniform in [2^lo, 2^hi].
double max_power_error(double a, double lo, double hi, int n, std::uint64_t seed) {
  const qc::FixedPower power(a);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> log2_x(lo, hi);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = std::exp2(log2_x(rng));
    worst = std::max(worst, std::abs(power(x) / std::pow(x, a) - 1.0));
  }
  return worst;
}

/// 20,000 seeded rotor speeds log-uniform in [2^-8, 2^14] RPM, then the domain's edges and the
/// fallbacks of fixed_power.hpp: 0, a negative, infinity, 2^-32, 2^32, 2^40, 1 and 8000.
std::vector<double> speeds_and_edges(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> log2_x(-8.0, 14.0);
  std::vector<double> xs = {0.0, -2.0, std::numeric_limits<double>::infinity(), std::ldexp(1.0, -32),
                            std::ldexp(1.0, 32), std::ldexp(1.0, 40), 1.0, 8000.0};
  for (int i = 0; i < 20000; ++i) xs.push_back(std::exp2(log2_x(rng)));
  return xs;
}

}  // namespace

TEST(FastTrig, SinCosMatchesLibmWithinTwoUlpOfOne) {
  // Tolerance 4e-16 absolute (two ulp of 1; the results lie in [-1, 1]). Measured: 2.2e-16 on
  // [-pi, pi] (headings), on [-50, 50] and on [-1e6, 1e6] (the end of the fast reduction).
  EXPECT_LE(max_sin_cos_error(std::numbers::pi, 200000, 1), 4e-16);
  EXPECT_LE(max_sin_cos_error(50.0, 100000, 2), 4e-16);
  EXPECT_LE(max_sin_cos_error(qc::kSinCosFastLimit_rad, 100000, 3), 4e-16);
}

TEST(FastTrig, SinCosAtQuadrantBoundariesAndZero) {
  // Each quadrant's boundary k pi/2 (k = -8..8) and 1e-9 either side: the quadrant selection swaps
  // and negates the kernels there, so a wrong sign or swap shows as an error of about 1.
  for (int k = -8; k <= 8; ++k)
    for (const double eps : {-1e-9, 0.0, 1e-9}) {
      const double x = k * (std::numbers::pi / 2.0) + eps;
      const qc::SinCos sc = qc::sin_cos(x);
      EXPECT_NEAR(sc.sin, std::sin(x), 4e-16) << "x = " << x;
      EXPECT_NEAR(sc.cos, std::cos(x), 4e-16) << "x = " << x;
    }
  // Small angles: sin x = x to the last bit (the kernel's r + r z p rounds to r).
  EXPECT_EQ(qc::sin_cos(1e-12).sin, 1e-12);
  EXPECT_EQ(qc::sin_cos(0.0).cos, 1.0);
}

TEST(FastTrig, SinCosWithoutTheReductionIsTheReductionsBits) {
  // Below kNoReductionLimit_rad (0.78 < pi/4) sin_cos skips the reduction, which there gives k = 0,
  // r = x and quadrant 0: the results must be the reduced path's bit for bit (the controllers'
  // matrices depend on it). Seeded angles over the shortcut's range, and its edges: +-0, the
  // smallest subnormal, the largest angle below the limit, the limit itself (the reduced path).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-qc::kNoReductionLimit_rad, qc::kNoReductionLimit_rad);
  std::vector<double> xs = {0.0, -0.0, std::numeric_limits<double>::denorm_min(), qc::kNoReductionLimit_rad,
                            std::nextafter(qc::kNoReductionLimit_rad, 0.0), -std::nextafter(qc::kNoReductionLimit_rad, 0.0)};
  for (int i = 0; i < 100000; ++i) xs.push_back(angle(rng));
  for (const double x : xs) {
    const qc::SinCos fast = qc::sin_cos(x), reduced = qc::fast_trig_detail::sin_cos_reduced(x);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(fast.sin), std::bit_cast<std::uint64_t>(reduced.sin)) << "x = " << x;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(fast.cos), std::bit_cast<std::uint64_t>(reduced.cos)) << "x = " << x;
  }
}

TEST(FastTrig, SinCosFallsBackToLibmOutsideItsDomain) {
  // Beyond kSinCosFastLimit_rad and for non-finite angles it is libm's result exactly.
  const double big = 3.0e7;
  EXPECT_EQ(qc::sin_cos(big).sin, std::sin(big));
  EXPECT_EQ(qc::sin_cos(-big).cos, std::cos(-big));
  EXPECT_TRUE(std::isnan(qc::sin_cos(std::numeric_limits<double>::infinity()).sin));
  EXPECT_TRUE(std::isnan(qc::sin_cos(std::nan("")).cos));
}

TEST(FastTrig, CosProductMatchesLibmInBothBranches) {
  // Tilts within pi/4 use the kernels alone, larger ones sin_cos: both within 4e-16 of
  // std::cos(a) * std::cos(b) (a product of two values within 2 ulp). Measured: 2.2e-16.
  std::mt19937_64 rng(4);
  for (const double range : {0.5, std::numbers::pi / 4.0, 3.0}) {
    std::uniform_real_distribution<double> angle(-range, range);
    double worst = 0.0;
    for (int i = 0; i < 100000; ++i) {
      const double a = angle(rng), b = angle(rng);
      worst = std::max(worst, std::abs(qc::cos_product(a, b) - std::cos(a) * std::cos(b)));
    }
    EXPECT_LE(worst, 4e-16) << "range " << range;
  }
}

TEST(FixedPower, MatchesStdPowWithinOneInTenToTheFifteen) {
  // The bound of fixed_power.hpp: relative error < 1e-15 for 0 < a <= 4 on the tables' range
  // [2^-32, 2^32). Measured: 4.4e-16 to 6.7e-16 (the worst for a = 0.8) for the exponents here:
  // the rotor curves' 1.37, 1.25 and their inverses, a square root, and the largest exponent served.
  for (const double a : {1.0 / 1.37, 1.37, 1.25, 1.0 / 1.25, 0.5, 4.0}) {
    EXPECT_LE(max_power_error(a, -32.0, 31.999, 100000, 5), 1e-15) << "a = " << a;
    // The rotors' working range, RPM and N per rotor (eq 34-35).
    EXPECT_LE(max_power_error(a, -8.0, 14.0, 100000, 6), 1e-15) << "a = " << a;
  }
}

TEST(FixedPower, ExactWhereTheSeriesVanishes) {
  // x a power of two is m = 1 in interval 0 with r = -1/129, not 0, so check interval centres
  // instead: x = 2^e m_j gives r = 0 and x^a = (2^e)^a m_j^a, two table entries.
  const qc::FixedPower power(1.37);
  const double x = 4.0 * (129.0 + 2.0 * 10.0) / 128.0;
  EXPECT_NEAR(power(x) / std::pow(x, 1.37), 1.0, 4e-16);
}

TEST(FixedPower, FallsBackToStdPowOutsideItsDomain) {
  // Zero, negatives, non-finite values, x outside [2^-32, 2^32) and exponents outside 0 < a <= 4
  // are std::pow's results exactly.
  const qc::FixedPower power(1.0 / 1.37);
  EXPECT_EQ(power(0.0), 0.0);
  EXPECT_TRUE(std::isnan(power(-2.0)));
  EXPECT_EQ(power(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
  EXPECT_EQ(power(std::ldexp(1.0, 40)), std::pow(std::ldexp(1.0, 40), 1.0 / 1.37));
  EXPECT_EQ(power(std::ldexp(1.0, -40)), std::pow(std::ldexp(1.0, -40), 1.0 / 1.37));
  EXPECT_EQ(power(std::numeric_limits<double>::denorm_min()),
            std::pow(std::numeric_limits<double>::denorm_min(), 1.0 / 1.37));
  const qc::FixedPower steep(5.0);
  EXPECT_EQ(steep(3.7), std::pow(3.7, 5.0));
  const qc::FixedPower zero(0.0);
  EXPECT_EQ(zero(3.7), 1.0);
  const qc::FixedPower negative(-1.3);
  EXPECT_EQ(negative(3.7), std::pow(3.7, -1.3));
}

TEST(FixedPowerPair, IsBothFixedPowersBitForBitAndWithinOneInTenToTheFifteenOfStdPow) {
  // FixedPowerPair(a, b)(x) claims {FixedPower(a)(x), FixedPower(b)(x)} exactly (the same operations
  // in each lane), so equality is exact; against std::pow (independent) the bound of
  // fixed_power.hpp, 1e-15 (measured 4.4e-16 for eq 34-35's 1.37 and 1.25 over the rotors' range):
  // seeded speeds, the domain's edges and the fallbacks (0, a negative, infinity, outside
  // [2^-32, 2^32), an exponent not served).
  const qc::FixedPower thrust(1.37), torque(1.25), steep(5.0);
  const qc::FixedPowerPair rotor(1.37, 1.25), with_steep(5.0, 1.37);
  const std::vector<double> xs = speeds_and_edges(9);
  double worst = 0.0;
  for (const double x : xs) {
    const Eigen::Array2d fm = rotor(x), st = with_steep(x);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(fm[0]), std::bit_cast<std::uint64_t>(thrust(x))) << "x = " << x;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(fm[1]), std::bit_cast<std::uint64_t>(torque(x))) << "x = " << x;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(st[0]), std::bit_cast<std::uint64_t>(steep(x))) << "x = " << x;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(st[1]), std::bit_cast<std::uint64_t>(thrust(x))) << "x = " << x;
    if (x > 0.0 && std::isfinite(x))
      worst = std::max({worst, std::abs(fm[0] / std::pow(x, 1.37) - 1.0), std::abs(fm[1] / std::pow(x, 1.25) - 1.0)});
  }
  EXPECT_LE(worst, 1e-15);
}

TEST(Mixer, ScaledThrustMatchesTheInverseOfEq34) {
  // kT U1 = (thrust / 4 / kF)^(1/eF) (inverse of eq 34) with std::pow, over thrusts from 10 mN to
  // 30 N: relative 1e-15 (FixedPower's bound; the extra product by kF^(-1/eF) / kT adds an ulp).
  // Measured: 6.7e-16.
  const qc::MixerParams p;
  const qc::Mixer mixer{p};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> thrust_N(0.01, 30.0);
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double f = thrust_N(rng);
    const double exact = std::pow(0.25 * f / p.rotor.thrust_coeff, 1.0 / p.rotor.thrust_exponent) / p.thrust_gain_rpm;
    worst = std::max(worst, std::abs(mixer.scaled_thrust(f) / exact - 1.0));
  }
  EXPECT_LE(worst, 1e-15);
  EXPECT_EQ(mixer.scaled_thrust(-1.0), 0.0);
}
