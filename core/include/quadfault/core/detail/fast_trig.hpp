#pragma once
// sin and cos of one angle together, inline and branch-free, and cos(a) cos(b), for the
// controller's hot step (the trigonometry of eq 9-12: sin psi, cos psi, cos phi cos theta).
// Internal (detail/): backstepping_position.cpp and attitude_kinematics.cpp use it; users call the laws.
//
// Method (fdlibm's, Sun Microsystems 1993): Cody-Waite reduction x = k pi/2 + r, |r| <= pi/4, with
// pi/2 split in three parts of 33 bits so that k * part is exact for |k| < 2^20; the minimax
// kernels of fdlibm's __kernel_sin/__kernel_cos on r; the quadrant k mod 4 swaps and negates the
// kernels with bit operations (no branch for a heading that jumps between quadrants). sin_cos and
// cos_product evaluate their two kernels as one packed polynomial (Eigen::Array2d: one SSE2
// instruction per step for both lanes), with the scalar kernels' operations in the same order, so
// their results are bit for bit those of sin_kernel and cos_kernel.
// Accuracy: within 2 ulp of the exact value for |x| <= kSinCosFastLimit_rad (tests/core/
// fast_math_test.cpp checks 4e-16 absolute against std::sin/std::cos); beyond that limit and for
// non-finite x it returns std::sin(x), std::cos(x).
#include <Eigen/Core>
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

namespace fast_trig_detail {
/// fdlibm's minimax coefficients S1..S6 of __kernel_sin and C1..C6 of __kernel_cos.
inline constexpr double kSin[6] = {-1.66666666666666324348e-01, 8.33333333332248946124e-03,
                                   -1.98412698298579493134e-04, 2.75573137070700676789e-06,
                                   -2.50507602534068634195e-08, 1.58969099521155010221e-10};
inline constexpr double kCos[6] = {4.16666666666666019037e-02,  -1.38888888888741095749e-03,
                                   2.48015872894767294178e-05,  -2.75573143513906633035e-07,
                                   2.08757232129817482790e-09,  -1.13596475577881948265e-11};

/// Estrin's scheme of the kernels' polynomial, c0 + z c1 + ... + z^5 c5 =
/// (c0 + z c1) + z^2 ((c2 + z c3) + z^2 (c4 + z c5)), for a double z or an Eigen array of lanes
/// (then each lane with the coefficients of its own kernel).
template <typename T, typename C>
[[nodiscard]] inline T estrin5(const T& z, const C& c0, const C& c1, const C& c2, const C& c3, const C& c4,
                               const C& c5) noexcept {
  const T z2 = z * z;
  return (c0 + z * c1) + z2 * ((c2 + z * c3) + z2 * (c4 + z * c5));
}

using Pair = Eigen::Array2d;
/// Lane 0 kernel a's coefficient i, lane 1 kernel b's.
[[nodiscard]] inline Pair lanes(const double (&a)[6], const double (&b)[6], int i) noexcept {
  return Pair(a[i], b[i]);
}
}  // namespace fast_trig_detail

/// fdlibm __kernel_sin for |r| <= pi/4: sin r = r + r z (S1 + z S2 + ... + z^5 S6), z = r^2.
[[nodiscard]] inline double sin_kernel(double r) noexcept {
  using namespace fast_trig_detail;
  const double z = r * r;
  return r + r * z * estrin5(z, kSin[0], kSin[1], kSin[2], kSin[3], kSin[4], kSin[5]);
}

/// fdlibm __kernel_cos for |r| <= pi/4: cos r = 1 - z/2 + z^2 (C1 + z C2 + ... + z^5 C6), z = r^2.
[[nodiscard]] inline double cos_kernel(double r) noexcept {
  using namespace fast_trig_detail;
  const double z = r * r;
  return (1.0 - 0.5 * z) + (z * z) * estrin5(z, kCos[0], kCos[1], kCos[2], kCos[3], kCos[4], kCos[5]);
}

namespace fast_trig_detail {
/// sin_kernel(r) and cos_kernel(r) with one packed polynomial: lane 0 sin's, lane 1 cos's.
[[nodiscard]] inline Pair sin_cos_kernels(double r) noexcept {
  const double z = r * r;
  const Pair poly = estrin5(Pair(z, z), lanes(kSin, kCos, 0), lanes(kSin, kCos, 1), lanes(kSin, kCos, 2),
                            lanes(kSin, kCos, 3), lanes(kSin, kCos, 4), lanes(kSin, kCos, 5));
  return Pair(r + r * z * poly[0], (1.0 - 0.5 * z) + (z * z) * poly[1]);
}

/// cos_kernel(a) and cos_kernel(b) with one packed polynomial.
[[nodiscard]] inline Pair cos_kernels(double a, double b) noexcept {
  const Pair z = Pair(a, b).square();
  const Pair poly = estrin5(z, lanes(kCos, kCos, 0), lanes(kCos, kCos, 1), lanes(kCos, kCos, 2),
                            lanes(kCos, kCos, 3), lanes(kCos, kCos, 4), lanes(kCos, kCos, 5));
  return (1.0 - 0.5 * z) + z.square() * poly;
}
}  // namespace fast_trig_detail

/// The libm fallback of sin_cos, out of line and cold so that the hot path keeps its registers.
[[gnu::cold, gnu::noinline]] inline SinCos sin_cos_libm(double x) noexcept { return {std::sin(x), std::cos(x)}; }

namespace fast_trig_detail {
/// sin(x) and cos(x) through the reduction, for any x (the libm fallback included).
[[nodiscard]] inline SinCos sin_cos_reduced(double x) noexcept {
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

  const Pair kernels = sin_cos_kernels(r);
  const double sin_r = kernels[0];
  const double cos_r = kernels[1];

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
}  // namespace fast_trig_detail

/// |x| below which sin_cos skips the reduction: there it gives k = 0 and r = x exactly (quadrant 0),
/// so the kernels of x alone are the same bits (a level flight's heading, half-angles of a tilt).
inline constexpr double kNoReductionLimit_rad = 0.78;

/// sin(x) and cos(x); see the header comment for the method and the accuracy.
[[nodiscard]] inline SinCos sin_cos(double x) noexcept {
  if (std::abs(x) < kNoReductionLimit_rad) {
    const fast_trig_detail::Pair kernels = fast_trig_detail::sin_cos_kernels(x);
    return {kernels[0], kernels[1]};
  }
  return fast_trig_detail::sin_cos_reduced(x);
}

/// cos(a) cos(b), the cos(phi) cos(theta) of eq 9: the kernels alone while both angles are within
/// pi/4 (flight near hover: the tilt limit defaults to 0.5 rad), sin_cos otherwise.
[[nodiscard]] inline double cos_product(double a, double b) noexcept {
  constexpr double kQuarterPi = 7.85398163397448278999e-01;
  if (std::abs(a) <= kQuarterPi && std::abs(b) <= kQuarterPi) {
    const fast_trig_detail::Pair cos_ab = fast_trig_detail::cos_kernels(a, b);
    return cos_ab[0] * cos_ab[1];
  }
  return sin_cos(a).cos * sin_cos(b).cos;
}

}  // namespace quadfault::core
