#pragma once
// Attitude-estimate bias of motion capture (a rigid body defined with a rotated marker frame): from
// onset_s every sample's Euler angles (phi, theta, psi) are off by bias_rad. The ground station's
// position loop reads the heading (and the baselines the tilt) from it; the on-board attitude loop
// keeps its own ideal AHRS (an error of that one is attitude_estimate_bias).
#include <string_view>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/schedule.hpp"
#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class AttitudeBias;

struct AttitudeBiasParams {
  static constexpr std::string_view kType = "attitude_bias";
  static constexpr std::string_view kSummary = "motion-capture Euler angles off by bias_rad";
  static constexpr std::string_view kExample = "{type: attitude_bias, onset_s: 1, bias_rad: [0, 0, 0.1]}";
  using Perturbation = AttitudeBias;  ///< what a flight makes of these parameters
  static constexpr SensorStream kStream = SensorStream::mocap;  ///< the motion-capture samples
  Schedule schedule;
  core::Vec3 bias_rad = core::Vec3::Zero();

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.vector("bias_rad", bias_rad, Need::required,
             {"rad", Range::closed(-0.5, 0.5), "offset of (roll, pitch, yaw) as motion capture reports them"});
  }
};

class AttitudeBias final : public plant::SensorPerturbation {
 public:
  explicit AttitudeBias(const AttitudeBiasParams& params);
  void perturb(double t_s, std::mt19937_64& rng, core::Vec3& pos_W_m, core::Vec3& euler_rad) noexcept override;

 private:
  AttitudeBiasParams params_;
};

}  // namespace quadfault::faults
