#pragma once
// Hover: a fixed point and heading, every derivative zero.
#include "quadfault/core/reference_trajectory.hpp"

namespace quadfault::core {

class HoverReference final : public ReferenceTrajectory {
 public:
  explicit HoverReference(const Vec3& position_W_m, double yaw_rad = 0.0) noexcept
      : position_W_m_(position_W_m), yaw_rad_(yaw_rad) {}
  [[nodiscard]] Reference at(double t_s) const noexcept override;

 private:
  Vec3 position_W_m_;
  double yaw_rad_;
};

}  // namespace quadfault::core
