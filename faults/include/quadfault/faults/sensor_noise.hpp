#pragma once
// Motion-capture noise: seeded zero-mean Gaussian noise on each measured position and attitude
// component, added per sample while scheduled (Vicon at 200 Hz, section 5.3.1).
#include <string_view>

#include "quadfault/faults/schedule.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class SensorNoise;

struct SensorNoiseParams {
  static constexpr std::string_view kType = "sensor_noise";
  static constexpr std::string_view kSummary = "Gaussian noise on the motion-capture position and attitude";
  static constexpr std::string_view kExample = "{type: sensor_noise, onset_s: 0, position_std_m: 0.0003, attitude_std_rad: 0.002}";
  using Perturbation = SensorNoise;  ///< what a flight makes of these parameters
  Schedule schedule;
  double position_std_m = 0.0;    ///< per-axis standard deviation of position, [0, 1] m
  double attitude_std_rad = 0.0;  ///< per-angle standard deviation of (phi, theta, psi), [0, 0.5] rad

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.number("position_std_m", position_std_m, Need::optional);
    v.number("attitude_std_rad", attitude_std_rad, Need::optional);
  }
};

class SensorNoise final : public plant::SensorPerturbation {
 public:
  explicit SensorNoise(const SensorNoiseParams& params);
  void perturb(double t_s, std::mt19937_64& rng, core::Vec3& pos_m,
               core::Vec3& euler_rad) noexcept override;

 private:
  SensorNoiseParams params_;
};

}  // namespace quadfault::faults
