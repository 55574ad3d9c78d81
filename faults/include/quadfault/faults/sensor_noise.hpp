#pragma once
// Sensor noise, seeded, while scheduled: zero-mean Gaussian noise on each motion-capture position
// and attitude component per sample (Vicon at 200 Hz, section 5.3.1), and on board, per
// attitude-controller step (500 Hz), Gaussian noise on each gyro and accelerometer axis plus a
// constant gyro bias (body frame). The on-board fields are optional and default to 0, so a file
// without them means what it meant before (and draws nothing from the IMU stream).
#include <string_view>

#include "quadfault/faults/schedule.hpp"
#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class SensorNoise;

struct SensorNoiseParams {
  static constexpr std::string_view kType = "sensor_noise";
  static constexpr std::string_view kSummary =
      "Gaussian noise on the motion-capture position and attitude; on board, gyro noise and bias, accelerometer noise";
  static constexpr std::string_view kExample =
      "{type: sensor_noise, onset_s: 0, position_std_m: 0.0003, attitude_std_rad: 0.002, gyro_std_radps: 0.01}";
  using Perturbation = SensorNoise;  ///< what a flight makes of these parameters
  static constexpr SensorStream kStream = SensorStream::both;  ///< both streams
  Schedule schedule;
  double position_std_m = 0.0;    ///< per-axis standard deviation of position, [0, 1] m
  double attitude_std_rad = 0.0;  ///< per-angle standard deviation of (phi, theta, psi), [0, 0.5] rad
  double gyro_std_radps = 0.0;    ///< per-axis standard deviation of the gyro, per sample
  core::Vec3 gyro_bias_B_radps = core::Vec3::Zero();  ///< constant gyro bias, body frame
  double accel_std_mps2 = 0.0;    ///< per-axis standard deviation of the accelerometer, per sample

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.number("position_std_m", position_std_m, Need::optional, {"m", Range::closed(0, 1), "motion-capture position noise, standard deviation per axis"});
    v.number("attitude_std_rad", attitude_std_rad, Need::optional, {"rad", Range::closed(0, 0.5), "motion-capture attitude noise, standard deviation per angle"});
    v.number("gyro_std_radps", gyro_std_radps, Need::optional,
             {"rad/s", Range::closed(0, 1), "gyro white noise, standard deviation per axis and attitude step"});
    v.vector("gyro_bias_B_radps", gyro_bias_B_radps, Need::optional,
             {"rad/s", Range::closed(-1, 1), "constant gyro bias, body frame (x, y, z)"});
    v.number("accel_std_mps2", accel_std_mps2, Need::optional,
             {"m/s^2", Range::closed(0, 20), "accelerometer white noise, standard deviation per axis and attitude step"});
  }
};

class SensorNoise final : public plant::SensorPerturbation {
 public:
  explicit SensorNoise(const SensorNoiseParams& params);
  void perturb(double t_s, std::mt19937_64& rng, core::Vec3& pos_W_m,
               core::Vec3& euler_rad) noexcept override;
  void perturb_onboard(double t_s, std::mt19937_64& rng, core::AttitudeMeasurement& meas) noexcept override;

 private:
  SensorNoiseParams params_;
};

}  // namespace quadfault::faults
