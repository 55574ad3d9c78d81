#pragma once
// Second-order Butterworth low-pass, discretised by the bilinear transform with the cutoff
// pre-warped (so the discrete filter is exactly -3 dB at cutoff_hz):
//   K = tan(pi fc T),  H(z) = K^2 (1 + 2 z^-1 + z^-2) / ((K^2 + sqrt2 K + 1)
//                               + 2 (K^2 - 1) z^-1 + (K^2 - sqrt2 K + 1) z^-2).
// This is the filter both INDI (Smeur, de Croon, Chu 2016, section III.B: the same filter on the
// gyro derivative and on the actuator state so that both are delayed alike; Paparazzi's
// Butterworth2LowPass) and PX4 (LowPassFilter2p on the gyro derivative, IMU_DGYRO_CUTOFF) use.
#include <cmath>
#include <numbers>

#include "quadfault/core/types.hpp"

namespace quadfault::core::baselines {

/// Coefficients of H(z) above for one cutoff and sample period.
struct Butterworth2Coeffs {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0;  ///< numerator
  double a1 = 0.0, a2 = 0.0;            ///< denominator, a0 normalised to 1
  /// Requires 0 < cutoff_hz < 1 / (2 sample_s) (below Nyquist); the caller validates.
  [[nodiscard]] static Butterworth2Coeffs low_pass(double cutoff_hz, double sample_s) noexcept {
    const double k = std::tan(std::numbers::pi * cutoff_hz * sample_s);
    const double k2 = k * k;
    const double norm = 1.0 / (k2 + std::numbers::sqrt2 * k + 1.0);
    Butterworth2Coeffs c;
    c.b0 = k2 * norm;
    c.b1 = 2.0 * c.b0;
    c.b2 = c.b0;
    c.a1 = 2.0 * (k2 - 1.0) * norm;
    c.a2 = (k2 - std::numbers::sqrt2 * k + 1.0) * norm;
    return c;
  }
};

/// N channels of the filter (direct form II transposed), started at rest on a value.
template <int N>
class Butterworth2 {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  Butterworth2() = default;
  explicit Butterworth2(const Butterworth2Coeffs& c) : c_(c) {}
  /// The state that holds a constant input `value` forever (DC gain 1).
  void reset(const Vec& value) noexcept {
    out_ = value;
    s1_ = value * (1.0 - c_.b0);
    s2_ = value * (c_.b2 - c_.a2);
  }
  const Vec& update(const Vec& in) noexcept {
    out_ = c_.b0 * in + s1_;
    s1_ = c_.b1 * in - c_.a1 * out_ + s2_;
    s2_ = c_.b2 * in - c_.a2 * out_;
    return out_;
  }
  [[nodiscard]] const Vec& output() const noexcept { return out_; }

 private:
  Butterworth2Coeffs c_;
  Vec out_ = Vec::Zero();
  Vec s1_ = Vec::Zero();
  Vec s2_ = Vec::Zero();
};

}  // namespace quadfault::core::baselines
