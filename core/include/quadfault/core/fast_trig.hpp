#pragma once
// sin and cos of one angle together, inline and branch-free, and cos(a) cos(b), for the
// controller's hot step (the trigonometry of eq 9-12: sin psi, cos psi, cos phi cos theta).
//
// Method (fdlibm's, Sun Microsystems 1993): Cody-Waite reduction x = k pi/2 + r, |r| <= pi/4, with
// pi/2 split in three parts of 33 bits so that k * part is exact for |k| < 2^20; the minimax
// kernels of fdlibm's __kernel_sin/__kernel_cos on r; the quadrant k mod 4 swaps and negates the
// kernels with bit operations (no branch for a heading that jumps between quadrants).
// Accuracy: within 2 ulp of the exact value for |x| <= kSinCosFastLimit_rad (tests/core/
// fast_math_test.cpp checks 4e-16 absolute against std::sin/std::cos); beyond that limit and for
// non-finite x it returns std::sin(x), std::cos(x).
#include <bit>
#include <cmath>
#include <cstdint>

namespace quadfault::core {

struct SinCos {
  double sin = 0.0;
  double cos = 1.0;
};

/// |x| up to which sin_cos reduces x itself (|k| < 2^20 keeps k * pio2_part exact).
inline constexpr double kSinCosFastLimit_rad = 1.0e6;

/// fdlibm __kernel_sin for |r| <= pi/4: sin r = r + r z (S1 + z S2 + ... + z^5 S6), z = r^2
/// (Estrin's scheme).
[[nodiscard]] inline double sin_kernel(double r) noexcept {
  const double z = r * r;
  const double z2 = z * z;
  const double poly = (-1.66666666666666324348e-01 + z * 8.33333333332248946124e-03) +
                      z2 * ((-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06) +
                            z2 * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10));
  return r + r * z * poly;
}

/// fdlibm __kernel_cos for |r| <= pi/4: cos r = 1 - z/2 + z^2 (C1 + z C2 + ... + z^5 C6), z = r^2.
[[nodiscard]] inline double cos_kernel(double r) noexcept {
  const double z = r * r;
  const double z2 = z * z;
  const double poly = (4.16666666666666019037e-02 + z * -1.38888888888741095749e-03) +
                      z2 * ((2.48015872894767294178e-05 + z * -2.75573143513906633035e-07) +
                            z2 * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
  return (1.0 - 0.5 * z) + z2 * poly;
}

/// The libm fallback of sin_cos, out of line and cold so that the hot path keeps its registers.
[[gnu::cold, gnu::noinline]] inline SinCos sin_cos_libm(double x) noexcept { return {std::sin(x), std::cos(x)}; }

/// sin(x) and cos(x); see the header comment for the method and the accuracy.
[[nodiscard]] inline SinCos sin_cos(double x) noexcept {
  if (!(std::abs(x) <= kSinCosFastLimit_rad)) [[unlikely]]
    return sin_cos_libm(x);
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Part1 = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double kPio2Part2 = 6.07710050630396597660e-11;   // next 33 bits
  constexpr double kPio2Part3 = 2.02226624879595063154e-21;   // pi/2 - part1 - part2
  // Round to the nearest integer by adding 1.5 * 2^52 (round-to-nearest mode, |x 2/pi| < 2^51):
  // the low bits of the sum's pattern are then k in two's complement, so they give k mod 4.
  constexpr double kRoundShift = 0x1.8p52;
  const double shifted = x * kTwoOverPi + kRoundShift;
  const double k = shifted - kRoundShift;
  const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted) & 3U;
  const double r = ((x - k * kPio2Part1) - k * kPio2Part2) - k * kPio2Part3;

  const double sin_r = sin_kernel(r);
  const double cos_r = cos_kernel(r);

  // Quadrant q: sin x = (s, c, -s, -c)[q], cos x = (c, -s, -c, s)[q] with s = sin r, c = cos r.
  const std::uint64_t swap_mask = std::uint64_t{0} - (quadrant & 1U);
  const std::uint64_t s_bits = std::bit_cast<std::uint64_t>(sin_r);
  const std::uint64_t c_bits = std::bit_cast<std::uint64_t>(cos_r);
  const std::uint64_t sin_bits = (s_bits & ~swap_mask) | (c_bits & swap_mask);
  const std::uint64_t cos_bits = (c_bits & ~swap_mask) | (s_bits & swap_mask);
  const std::uint64_t sin_sign = (quadrant & 2U) << 62;
  const std::uint64_t cos_sign = ((quadrant + 1U) & 2U) << 62;
  return {std::bit_cast<double>(sin_bits ^ sin_sign), std::bit_cast<double>(cos_bits ^ cos_sign)};
}

/// cos(a) cos(b), the cos(phi) cos(theta) of eq 9: the kernels alone while both angles are within
/// pi/4 (flight near hover: the tilt limit defaults to 0.5 rad), sin_cos otherwise.
[[nodiscard]] inline double cos_product(double a, double b) noexcept {
  constexpr double kQuarterPi = 7.85398163397448278999e-01;
  if (std::abs(a) <= kQuarterPi && std::abs(b) <= kQuarterPi) return cos_kernel(a) * cos_kernel(b);
  return sin_cos(a).cos * sin_cos(b).cos;
}

}  // namespace quadfault::core
