#pragma once
// On-board attitude-estimate bias (an AHRS that has converged to a wrong vertical or heading: an
// accelerometer bias, a magnetometer error, a misaligned IMU): from onset_s the attitude the
// on-board controller reads, quaternion and Euler angles alike, is the true one turned by the
// rotation vector error_W_rad in the world frame, R_est = Exp([e]x) R_WB. A constant world-frame
// error leaves the body rates unchanged (R_est' = R_est [omega]x), so the gyro is untouched. A law
// that holds the measured attitude at its command tilts the true vehicle by -e: Exp(-[e]x) R_des.
// Motion capture's attitude is not changed (that is attitude_bias).
#include <string_view>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/schedule.hpp"
#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class AttitudeEstimateBias;

struct AttitudeEstimateBiasParams {
  static constexpr std::string_view kType = "attitude_estimate_bias";
  static constexpr std::string_view kSummary =
      "the on-board attitude estimate is the true attitude turned by error_W_rad (rotation vector, world frame)";
  static constexpr std::string_view kExample = "{type: attitude_estimate_bias, onset_s: 2, error_W_rad: [0.05, 0, 0]}";
  using Perturbation = AttitudeEstimateBias;  ///< what a flight makes of these parameters
  static constexpr SensorStream kStream = SensorStream::onboard;  ///< the on-board measurement
  Schedule schedule;
  core::Vec3 error_W_rad = core::Vec3::Zero();

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.vector("error_W_rad", error_W_rad, Need::required,
             {"rad", Range::closed(-0.5, 0.5),
              "rotation vector of the estimate's error, world frame (x, y: tilt about world X, Y; z: heading)"});
  }
};

class AttitudeEstimateBias final : public plant::SensorPerturbation {
 public:
  explicit AttitudeEstimateBias(const AttitudeEstimateBiasParams& params);
  void perturb_onboard(double t_s, std::mt19937_64& rng, core::AttitudeMeasurement& meas) noexcept override;

 private:
  AttitudeEstimateBiasParams params_;
  Eigen::Quaterniond error_W_;  ///< Exp([e]x) as a unit quaternion
};

}  // namespace quadfault::faults
