#pragma once
// The paper's trajectory controller (section 3.1): PI position loop (eq 13-16), backstepping
// velocity loop (eq 17, 21) and, when enabled, the disturbance observer (eq 19, 22).
// With use_observer = false it is plain backstepping, the paper's baseline.
#include <string>

#include "quadfault/core/backstepping_params.hpp"
#include "quadfault/core/controller.hpp"
#include "quadfault/core/disturbance_observer.hpp"

namespace quadfault::core {

class BacksteppingPositionController final : public PositionController {
 public:
  /// Throws InvalidParameter if either struct fails validate().
  BacksteppingPositionController(std::string name, const VehicleParams& nominal,
                                 const BacksteppingParams& params);

  [[nodiscard]] std::string_view name() const noexcept override { return name_; }
  void reset(const PositionMeasurement& initial) noexcept override;
  [[nodiscard]] bool step(const PositionMeasurement& meas, const Reference& ref, double dt_s,
                          AttitudeCommand& cmd) noexcept override;
  [[nodiscard]] Vec3 disturbance_estimate_W_mps2() const noexcept override;

  /// The velocity error z2 of the last step (eq 13), for tests of eq 30.
  [[nodiscard]] const Vec3& last_velocity_error_W_mps() const noexcept { return z2_W_mps_; }

 private:
  /// The law of step(). kAllAxesClosed: every axis's position loop is closed (position_loop =
  /// (1, 1, 1), the usual case), so the products by position_loop are skipped (by 1: the same bits).
  template <bool kAllAxesClosed>
  [[nodiscard]] bool step_law(const PositionMeasurement& meas, const Reference& ref, double dt_s,
                              AttitudeCommand& cmd) noexcept;

  std::string name_;
  VehicleParams nominal_;
  double inverse_mass_per_kg_;  ///< 1 / nominal_.mass_kg: a product instead of a division in the step
  BacksteppingParams params_;
  DisturbanceObserver observer_;
  Vec3 pos_error_integral_m_s_ = Vec3::Zero();  ///< int(z1) dt of eq 15 (m s)
  Vec3 z2_W_mps_ = Vec3::Zero();
};

}  // namespace quadfault::core
