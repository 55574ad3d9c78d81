#pragma once
// The controller interface: the position loop (ground station, 50 Hz) and the attitude loop
// (on board, 500 Hz) are separate steps because they run at different rates (section 5.3.1).
#include <string_view>

#include "quadfault/core/types.hpp"

namespace quadfault::core {

/// Trajectory (position/velocity) controller. step() allocates nothing and never throws.
class PositionController {
 public:
  virtual ~PositionController() = default;
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  /// Clears integrators; an observer starts from the measured velocity (x2(0) of eq 19).
  virtual void reset(const PositionMeasurement& initial) noexcept = 0;
  /// One step of duration dt_s. Returns false, leaving cmd and the internal state unchanged,
  /// when an input is non-finite or dt_s is not positive.
  [[nodiscard]] virtual bool step(const PositionMeasurement& meas, const Reference& ref, double dt_s,
                                  AttitudeCommand& cmd) noexcept = 0;
  /// The disturbance estimate w~ (m/s^2, eq 19); zero for a controller without an observer.
  [[nodiscard]] virtual Vec3 disturbance_estimate_W_mps2() const noexcept = 0;
};

/// On-board attitude controller plus mixer. step() allocates nothing and never throws.
class AttitudeController {
 public:
  virtual ~AttitudeController() = default;
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  virtual void reset() noexcept = 0;
  /// One step of duration dt_s. Returns false, leaving out and the internal state unchanged, when
  /// an input is non-finite or dt_s is not positive.
  [[nodiscard]] virtual bool step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd,
                                  double dt_s, RotorSpeedCommand& out) noexcept = 0;
};

}  // namespace quadfault::core
