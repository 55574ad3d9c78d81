#pragma once
// Motion-capture dropout (markers occluded, the tracking system's stream stalls): no sample reaches
// the ground station from onset_s until end_s (or the end of the flight). The ground station keeps
// its last estimate, position and velocity, and says it is stale (MotionCapture::stale(); the
// trace's mocap_age_s grows through the window); after the window its velocity window starts again.
#include <string_view>

#include "quadfault/faults/schedule.hpp"
#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class MocapDropout;

struct MocapDropoutParams {
  static constexpr std::string_view kType = "mocap_dropout";
  static constexpr std::string_view kSummary = "no motion-capture sample reaches the ground station in the window; it holds its last estimate and says stale";
  static constexpr std::string_view kExample = "{type: mocap_dropout, onset_s: 2, end_s: 2.5}";
  using Perturbation = MocapDropout;  ///< what a flight makes of these parameters
  static constexpr SensorStream kStream = SensorStream::mocap;  ///< the motion-capture samples
  Schedule schedule;                  ///< the window without samples

  void validate(double duration_s) const { schedule.validate(duration_s); }
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
  }
};

class MocapDropout final : public plant::SensorPerturbation {
 public:
  explicit MocapDropout(const MocapDropoutParams& params);
  void perturb(double t_s, std::mt19937_64& rng, core::Vec3& pos_W_m, core::Vec3& euler_rad) noexcept override;
  bool drops_sample(double t_s) noexcept override { return params_.schedule.active(t_s); }

 private:
  MocapDropoutParams params_;
};

}  // namespace quadfault::faults
