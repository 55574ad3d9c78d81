#pragma once
// Gains of the trajectory controller (eq 15, 21, 22; values of eq 39).
#include "quadfault/core/nominal_model.hpp"

namespace quadfault::core {

struct BacksteppingParams {
  double c1p_per_s = 2.0;                  ///< c1p of eq 15 (1/s)
  double c1i_per_s2 = 0.05;                ///< c1i of eq 15 (1/s^2); 0.5 in the paper's high-integral BS
  double c2_per_s = 5.0;                   ///< c2 of eq 21 (1/s)
  bool use_observer = true;                ///< false: plain backstepping, w~ = 0 in eq 21
  double observer_bandwidth_radps = 1.0;   ///< lambda in w~' = lambda (w - w~) (our reading of eq 19)
  double observer_limit_mps2 = 5.0;        ///< Mw of eq 22, per axis (m/s^2)
  InputLimits limits;                      ///< tilt and thrust limits of the inversion
  void validate() const;
  /// The numeric gains (use_observer picks the law, it is not a gain; limits visit themselves).
  template <class V>
  void visit(V& v) {
    v.number("c1p_per_s", c1p_per_s, Need::optional, {"1/s", Range::positive(), "c1p of eq 15: proportional gain of the position loop"});
    v.number("c1i_per_s2", c1i_per_s2, Need::optional, {"1/s^2", Range::non_negative(), "c1i of eq 15: integral gain of the position loop"});
    v.number("c2_per_s", c2_per_s, Need::optional, {"1/s", Range::positive(), "c2 of eq 21: velocity error gain"});
    v.number("observer_bandwidth_radps", observer_bandwidth_radps, Need::optional, {"rad/s", Range::positive(), "lambda of the disturbance observer (eq 19)"});
    v.number("observer_limit_mps2", observer_limit_mps2, Need::optional, {"m/s^2", Range::positive(), "Mw of eq 22: per-axis saturation of the estimate"});
  }
};

}  // namespace quadfault::core
