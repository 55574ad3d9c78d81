#pragma once
// Reference trajectories y_r(t) with the derivatives eq 15-16 need.
#include "quadfault/core/types.hpp"

namespace quadfault::core {

/// A reference the loops evaluate at any time; at() allocates nothing and never throws.
class ReferenceTrajectory {
 public:
  virtual ~ReferenceTrajectory() = default;
  [[nodiscard]] virtual Reference at(double t_s) const noexcept = 0;
};

/// Holds start_W_m until t_step_s, then jumps to target_W_m (the paper's step reference).
class StepReference final : public ReferenceTrajectory {
 public:
  StepReference(const Vec3& start_W_m, const Vec3& target_W_m, double t_step_s, double yaw_rad = 0.0)
      : start_W_m_(start_W_m), target_W_m_(target_W_m), t_step_s_(t_step_s), yaw_rad_(yaw_rad) {}
  [[nodiscard]] Reference at(double t_s) const noexcept override;

 private:
  Vec3 start_W_m_, target_W_m_;
  double t_step_s_, yaw_rad_;
};

/// Holds start_W_m until t_start_s, moves to target_W_m at constant speed_mps, then holds (Fig 14's ramp).
class RampReference final : public ReferenceTrajectory {
 public:
  RampReference(const Vec3& start_W_m, const Vec3& target_W_m, double t_start_s, double speed_mps,
                double yaw_rad = 0.0);
  [[nodiscard]] Reference at(double t_s) const noexcept override;

 private:
  Vec3 start_W_m_, direction_, target_W_m_;
  double t_start_s_, speed_mps_, duration_s_, yaw_rad_;
};

/// Holds start_W_m until t_start_s, then flies at constant velocity (Fig 8's speed control). The axes
/// with a non-zero velocity are speed-controlled (Reference::position_loop = 0 on them, from the
/// start): the paper's speed study closes only the velocity loop of eq 21 there, so a constant
/// disturbance leaves the speed error eq 30 predicts, w / c2, for plain backstepping.
class VelocityReference final : public ReferenceTrajectory {
 public:
  VelocityReference(const Vec3& start_W_m, const Vec3& vel_W_mps, double t_start_s, double yaw_rad = 0.0)
      : start_W_m_(start_W_m), vel_mps_(vel_W_mps), t_start_s_(t_start_s), yaw_rad_(yaw_rad) {}
  [[nodiscard]] Reference at(double t_s) const noexcept override;

 private:
  Vec3 start_W_m_, vel_mps_;
  double t_start_s_, yaw_rad_;
};

}  // namespace quadfault::core
