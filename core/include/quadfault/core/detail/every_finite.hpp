#pragma once
// One finiteness test for many numbers, for the controllers' hot steps.
// Internal (detail/): backstepping_position.cpp and attitude_backstepping.cpp use it.
//
// x - x is 0 for a finite x and NaN for an infinite or NaN one, and a NaN survives every sum: the
// sum of the differences is 0 exactly when every number is finite. One comparison and one branch
// for all of them, instead of one of each per number (Eigen's allFinite()).
#include "quadfault/core/types.hpp"

namespace quadfault::core {

namespace every_finite_detail {
[[nodiscard]] inline double nan_probe(double x) noexcept { return x - x; }
[[nodiscard]] inline double nan_probe(const Vec3& v) noexcept { return (v - v).sum(); }
}  // namespace every_finite_detail

/// True when every value (doubles or Vec3s) is finite.
template <class... Values>
[[nodiscard]] inline bool every_finite(const Values&... values) noexcept {
  return (every_finite_detail::nan_probe(values) + ...) == 0.0;
}

}  // namespace quadfault::core
