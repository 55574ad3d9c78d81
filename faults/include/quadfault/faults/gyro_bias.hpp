#pragma once
// On-board gyro bias (PX4 `failure gyro`, a MEMS rate sensor's turn-on bias and its thermal drift):
// from onset_s every gyro sample the attitude controller reads is off by
// bias_B_radps + drift_B_radps2 (t - onset_s), body frame: a step, a ramp, or both. The ideal AHRS
// does not integrate the gyro, so the attitude reading stays true; the Euler rates (q' = W gyro)
// carry the bias. A law that drives the measured rate to zero holds the vehicle turning at -bias,
// which its attitude term stops at an offset (dob/bs: -bias / ka, se3: -bias kOmega / kR,
// pid: -bias / MC_ROLL_P), so at a tilt it drifts sideways until the position loop leans it back.
// A gyro noise burst is sensor_noise with gyro_std_radps and an end_s.
#include <string_view>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/schedule.hpp"
#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class GyroBias;

struct GyroBiasParams {
  static constexpr std::string_view kType = "gyro_bias";
  static constexpr std::string_view kSummary =
      "on-board gyro off by bias_B_radps + drift_B_radps2 (t - onset), body frame";
  static constexpr std::string_view kExample = "{type: gyro_bias, onset_s: 2, bias_B_radps: [0.05, 0, 0]}";
  using Perturbation = GyroBias;  ///< what a flight makes of these parameters
  static constexpr SensorStream kStream = SensorStream::onboard;  ///< the on-board measurement
  Schedule schedule;
  core::Vec3 bias_B_radps = core::Vec3::Zero();
  core::Vec3 drift_B_radps2 = core::Vec3::Zero();

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.vector("bias_B_radps", bias_B_radps, Need::optional,
             {"rad/s", Range::closed(-1.0, 1.0), "gyro offset from onset, body frame (x, y, z)"});
    v.vector("drift_B_radps2", drift_B_radps2, Need::optional,
             {"rad/s^2", Range::closed(-0.1, 0.1), "rate at which the gyro offset grows after onset, body frame"});
  }
};

class GyroBias final : public plant::SensorPerturbation {
 public:
  explicit GyroBias(const GyroBiasParams& params);
  void perturb_onboard(double t_s, std::mt19937_64& rng, core::AttitudeMeasurement& meas) noexcept override;

 private:
  GyroBiasParams params_;
};

}  // namespace quadfault::faults
