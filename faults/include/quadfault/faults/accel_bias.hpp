#pragma once
// On-board accelerometer bias (PX4 `failure accel`): from onset_s every specific-force sample the
// attitude controller reads is off by bias_B_mps2 + drift_B_mps3 (t - onset_s), body frame. The
// ideal AHRS does not use the accelerometer, so the attitude reading stays true: only a law that
// reads specific_force_B_mps2 sees it (none of the registered laws does yet; an AHRS tilt error
// from an accelerometer bias is attitude_estimate_bias).
#include <string_view>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/schedule.hpp"
#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class AccelBias;

struct AccelBiasParams {
  static constexpr std::string_view kType = "accel_bias";
  static constexpr std::string_view kSummary =
      "on-board accelerometer off by bias_B_mps2 + drift_B_mps3 (t - onset), body frame";
  static constexpr std::string_view kExample = "{type: accel_bias, onset_s: 2, bias_B_mps2: [0.5, 0, 0]}";
  using Perturbation = AccelBias;  ///< what a flight makes of these parameters
  static constexpr SensorStream kStream = SensorStream::onboard;  ///< the on-board measurement
  Schedule schedule;
  core::Vec3 bias_B_mps2 = core::Vec3::Zero();
  core::Vec3 drift_B_mps3 = core::Vec3::Zero();

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.vector("bias_B_mps2", bias_B_mps2, Need::optional,
             {"m/s^2", Range::closed(-10.0, 10.0), "specific-force offset from onset, body frame (x, y, z)"});
    v.vector("drift_B_mps3", drift_B_mps3, Need::optional,
             {"m/s^3", Range::closed(-1.0, 1.0), "rate at which the offset grows after onset, body frame"});
  }
};

class AccelBias final : public plant::SensorPerturbation {
 public:
  explicit AccelBias(const AccelBiasParams& params);
  void perturb_onboard(double t_s, std::mt19937_64& rng, core::AttitudeMeasurement& meas) noexcept override;

 private:
  AccelBiasParams params_;
};

}  // namespace quadfault::faults
