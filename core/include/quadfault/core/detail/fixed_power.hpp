#pragma once
// x^a for one exponent a fixed at construction, inline and about 3x faster than std::pow: the
// rotor curves of eq 34-35 and their inverse in the hot steps (mixer, plant rotors).
// Internal (detail/): the mixer and both plants' rotor models use it; users call those.
//
// Method: x = 2^e m with m in [1, 2); m = m_j (1 + r) with m_j the centre of one of 64 equal
// intervals of [1, 2), so |r| <= 1/129; then
//   x^a = (2^e)^a * m_j^a * (1 + r)^a,
// the first two factors from tables filled by std::pow at construction, the last from the binomial
// series to r^6. The series' remainder is below |binom(a, 7)| |r|^7 < 3e-17 for 0 < a <= 4 (a
// negative exponent's coefficients grow: -1.3 would give 4e-15), and each table entry and product
// adds at most half an ulp, so the relative error stays below 1e-15 (tests/core/fast_math_test.cpp
// measures at most 6.7e-16 against std::pow over seeded sweeps).
// Outside 2^kMinExponent <= x < 2^(kMaxExponent + 1), for non-finite or non-positive x and for
// exponents outside 0 < a <= 4 it returns std::pow(x, a).
// FixedPowerPair(a, b)(x) gives x^a and x^b (a rotor's thrust and torque curves at one speed) from
// one split of x into 2^e m_j (1 + r): the same two numbers as FixedPower(a)(x) and FixedPower(b)(x).
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace quadfault::core {

namespace fixed_power_detail {
inline constexpr int kIntervalBits = 6;
inline constexpr std::size_t kIntervals = std::size_t{1} << kIntervalBits;
/// m_j = 1 + (j + 1/2)/64 = (129 + 2j)/128, exact in binary.
constexpr double interval_centre(std::size_t j) noexcept {
  return (129.0 + 2.0 * static_cast<double>(j)) / 128.0;
}
inline constexpr std::array<double, kIntervals> kCentre = [] {
  std::array<double, kIntervals> centre{};
  for (std::size_t j = 0; j < kIntervals; ++j) centre[j] = interval_centre(j);
  return centre;
}();
inline constexpr std::array<double, kIntervals> kInverseCentre = [] {
  std::array<double, kIntervals> inv{};
  for (std::size_t j = 0; j < kIntervals; ++j) inv[j] = 1.0 / interval_centre(j);
  return inv;
}();
inline constexpr int kMinExponent = -32;  ///< smallest binary exponent e served by the tables
inline constexpr int kMaxExponent = 31;   ///< largest binary exponent e served by the tables
inline constexpr std::size_t kExponentCount = static_cast<std::size_t>(kMaxExponent - kMinExponent + 1);

/// x = 2^e m_j (1 + r): the tables' row e - kMinExponent and interval j, r and r^2.
struct Split {
  std::size_t exponent_row = 0, interval = 0;
  double r = 0.0, r2 = 0.0;
};

/// x split for the tables; false where they do not serve it (see the header comment).
[[nodiscard]] inline bool split_of(double x, Split& out) noexcept {
  constexpr std::uint64_t kMantissaMask = (std::uint64_t{1} << 52) - 1;
  constexpr std::uint64_t kOneBits = std::uint64_t{1023} << 52;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  // The biased exponent field; a sign bit set (negative x) makes it > 2047 and fails the check.
  const std::uint64_t biased = bits >> 52;
  const std::uint64_t index = biased - static_cast<std::uint64_t>(1023 + kMinExponent);
  if (index >= kExponentCount) return false;
  const std::size_t j = static_cast<std::size_t>((bits >> (52 - kIntervalBits)) & (kIntervals - 1));
  const double m = std::bit_cast<double>((bits & kMantissaMask) | kOneBits);
  // r = m / m_j - 1 = (m - m_j) / m_j; m - m_j is exact (Sterbenz).
  out.exponent_row = static_cast<std::size_t>(index);
  out.interval = j;
  out.r = (m - kCentre[j]) * kInverseCentre[j];
  out.r2 = out.r * out.r;
  return true;
}

/// (1 + r)^a = 1 + c1 r + ... + c6 r^6 by Estrin's scheme, c = binom(a, n) (c[0] unused). T is
/// double, or Eigen::Array2d for two exponents at once (the same operations in each lane).
template <class T>
[[nodiscard]] inline T binomial_series(const std::array<T, 7>& c, const T& r, const T& r2) noexcept {
  return (1.0 + c[1] * r) + r2 * ((c[2] + c[3] * r) + r2 * (c[4] + c[5] * r + c[6] * r2));
}
}  // namespace fixed_power_detail

class FixedPower {
 public:
  static constexpr int kMinExponent = fixed_power_detail::kMinExponent;
  static constexpr int kMaxExponent = fixed_power_detail::kMaxExponent;
  static constexpr double kMaxExponentServed = 4.0;  ///< the series bound above holds for 0 < a <= this

  explicit FixedPower(double exponent) noexcept : exponent_(exponent) {
    fast_ = exponent > 0.0 && exponent <= kMaxExponentServed;
    for (int e = kMinExponent; e <= kMaxExponent; ++e)
      power_of_two_[static_cast<std::size_t>(e - kMinExponent)] = std::pow(std::ldexp(1.0, e), exponent);
    for (std::size_t j = 0; j < kIntervals; ++j)
      centre_power_[j] = std::pow(fixed_power_detail::interval_centre(j), exponent);
    // Binomial coefficients binom(a, n) = binom(a, n - 1) (a - n + 1) / n.
    double c = 1.0;
    for (std::size_t n = 1; n < series_.size(); ++n) {
      c *= (exponent - static_cast<double>(n - 1)) / static_cast<double>(n);
      series_[n] = c;
    }
  }

  [[nodiscard]] double exponent() const noexcept { return exponent_; }

  /// x^a; see the header comment for the method, the domain and the accuracy.
  [[nodiscard]] double operator()(double x) const noexcept {
    fixed_power_detail::Split split;
    if (!fast_ || !fixed_power_detail::split_of(x, split)) [[unlikely]]
      return pow_libm(x, exponent_);
    return power(split);
  }

 private:
  friend class FixedPowerPair;
  static constexpr std::size_t kIntervals = fixed_power_detail::kIntervals;
  static constexpr std::size_t kExponentCount = fixed_power_detail::kExponentCount;

  /// x^a = (2^e)^a m_j^a (1 + r)^a.
  [[nodiscard]] double power(const fixed_power_detail::Split& x) const noexcept {
    const double series = fixed_power_detail::binomial_series(series_, x.r, x.r2);
    return power_of_two_[x.exponent_row] * centre_power_[x.interval] * series;
  }

  /// The libm fallback, out of line and cold so that the hot path keeps its registers.
  [[gnu::cold, gnu::noinline]] static double pow_libm(double x, double a) noexcept { return std::pow(x, a); }

  double exponent_;
  bool fast_ = false;
  std::array<double, kExponentCount> power_of_two_{};
  std::array<double, kIntervals> centre_power_{};
  std::array<double, 7> series_{};  ///< binom(a, n), n = 0..6 (index 0 unused: the series starts with 1)
};

/// x^a and x^b for two exponents fixed at construction: {FixedPower(a)(x), FixedPower(b)(x)} bit for
/// bit (each lane runs FixedPower's operations on FixedPower's table entries), one split of x, the
/// two tables interleaved so that each lookup is one load and the two series one Array2d.
class FixedPowerPair {
 public:
  FixedPowerPair(double first_exponent, double second_exponent) noexcept
      : first_(first_exponent), second_(second_exponent) {
    for (std::size_t i = 0; i < power_of_two_.size(); ++i)
      power_of_two_[i] = Eigen::Array2d(first_.power_of_two_[i], second_.power_of_two_[i]);
    for (std::size_t j = 0; j < centre_power_.size(); ++j)
      centre_power_[j] = Eigen::Array2d(first_.centre_power_[j], second_.centre_power_[j]);
    for (std::size_t n = 0; n < series_.size(); ++n) series_[n] = Eigen::Array2d(first_.series_[n], second_.series_[n]);
  }

  /// (x^a, x^b); outside FixedPower's domain (or for an exponent it does not serve) std::pow's.
  [[nodiscard]] Eigen::Array2d operator()(double x) const noexcept {
    fixed_power_detail::Split split;
    if (!(first_.fast_ && second_.fast_) || !fixed_power_detail::split_of(x, split)) [[unlikely]]
      return Eigen::Array2d(first_(x), second_(x));
    const Eigen::Array2d r = Eigen::Array2d::Constant(split.r), r2 = Eigen::Array2d::Constant(split.r2);
    const Eigen::Array2d series = fixed_power_detail::binomial_series(series_, r, r2);
    return power_of_two_[split.exponent_row] * centre_power_[split.interval] * series;
  }

 private:
  FixedPower first_, second_;
  std::array<Eigen::Array2d, fixed_power_detail::kExponentCount> power_of_two_;
  std::array<Eigen::Array2d, fixed_power_detail::kIntervals> centre_power_;
  std::array<Eigen::Array2d, 7> series_;
};

}  // namespace quadfault::core
