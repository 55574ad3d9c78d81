#pragma once
// Motion-capture position bias (a shifted calibration, a drifting reference frame): from onset_s
// every sample's position is off by bias_W_m + drift_W_mps (t - onset_s), world frame: a step, a ramp,
// or both. The controller regulates the measured position, so the vehicle settles off its
// reference by the opposite amount.
#include <string_view>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/schedule.hpp"
#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class PositionBias;

struct PositionBiasParams {
  static constexpr std::string_view kType = "position_bias";
  static constexpr std::string_view kSummary = "motion-capture position off by bias_W_m + drift_W_mps (t - onset), world frame";
  static constexpr std::string_view kExample = "{type: position_bias, onset_s: 4, bias_W_m: [0.05, 0, 0], drift_W_mps: [0, 0.01, 0]}";
  using Perturbation = PositionBias;  ///< what a flight makes of these parameters
  static constexpr SensorStream kStream = SensorStream::mocap;  ///< the motion-capture samples
  Schedule schedule;
  core::Vec3 bias_W_m = core::Vec3::Zero();
  core::Vec3 drift_W_mps = core::Vec3::Zero();

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.vector("bias_W_m", bias_W_m, Need::optional, {"m", Range::closed(-10.0, 10.0), "position offset from onset, world frame"});
    v.vector("drift_W_mps", drift_W_mps, Need::optional,
             {"m/s", Range::closed(-1.0, 1.0), "rate at which the offset grows after onset, world frame"});
  }
};

class PositionBias final : public plant::SensorPerturbation {
 public:
  explicit PositionBias(const PositionBiasParams& params);
  void perturb(double t_s, std::mt19937_64& rng, core::Vec3& pos_W_m, core::Vec3& euler_rad) noexcept override;

 private:
  PositionBiasParams params_;
};

}  // namespace quadfault::faults
