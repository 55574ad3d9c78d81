#pragma once
// The paper's on-board attitude controller (section 3.2, eq 23-24) feeding the mixer (eq 25):
//   z_a1 = q - q_d, alpha_a1 = -ka z_a1, z_a2 = q' - alpha_a1, u_a = -kr z_a2,
// with u_a = (U2, U3, U4) in the mixer's scaled units (model.md section 5 reading).
#include <string>

#include "quadfault/core/controller.hpp"
#include "quadfault/core/mixer.hpp"

namespace quadfault::core {

struct AttitudeParams {
  double ka_per_s = 10.0;   ///< ka of eq 24 (1/s), value of eq 38
  double kr_s_per_rad = 12.0;  ///< kr of eq 24 (scaled input per rad/s, so s/rad), value of eq 38
  MixerParams mixer;        ///< eq 25, 37
  void validate() const;
  /// ka and kr (the mixer's gains are visited by the mixer).
  template <class V>
  void visit(V& v) {
    v.number("ka_per_s", ka_per_s, Need::optional, {"1/s", Range::positive(), "ka of eq 24: attitude error to desired angular rate"});
    v.number("kr_s_per_rad", kr_s_per_rad, Need::optional, {"s/rad", Range::positive(), "kr of eq 24: angular rate error to scaled torque input"});
  }
};

class AttitudeBacksteppingController final : public AttitudeController {
 public:
  /// Throws InvalidParameter if params fail validate().
  explicit AttitudeBacksteppingController(const AttitudeParams& params);
  [[nodiscard]] std::string_view name() const noexcept override { return "attitude-backstepping"; }
  void reset() noexcept override {}
  [[nodiscard]] bool step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                          RotorSpeedCommand& out) noexcept override;
  /// Eq 23-24 alone: the scaled torque inputs (U2, U3, U4).
  [[nodiscard]] Vec3 torque_inputs(const AttitudeMeasurement& meas,
                                   const AttitudeCommand& cmd) const noexcept;

 private:
  AttitudeParams params_;
  Mixer mixer_;
};

}  // namespace quadfault::core
