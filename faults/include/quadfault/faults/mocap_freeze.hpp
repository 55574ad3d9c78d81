#pragma once
// Motion-capture freeze (a tracking system that keeps sending its last solution): from onset_s to
// end_s every sample repeats the pose of the first sample in the window, so the ground station sees
// a vehicle at rest there (its least-squares velocity falls to zero within the velocity window)
// while the vehicle moves on. Unlike a dropout the samples keep coming: the ground station is not stale.
#include <string_view>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/schedule.hpp"
#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class MocapFreeze;

struct MocapFreezeParams {
  static constexpr std::string_view kType = "mocap_freeze";
  static constexpr std::string_view kSummary = "every motion-capture sample in the window repeats the first one";
  static constexpr std::string_view kExample = "{type: mocap_freeze, onset_s: 2, end_s: 2.5}";
  using Perturbation = MocapFreeze;  ///< what a flight makes of these parameters
  static constexpr SensorStream kStream = SensorStream::mocap;  ///< the motion-capture samples
  Schedule schedule;                 ///< the window of repeated samples

  void validate(double duration_s) const { schedule.validate(duration_s); }
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
  }
};

class MocapFreeze final : public plant::SensorPerturbation {
 public:
  explicit MocapFreeze(const MocapFreezeParams& params);
  void perturb(double t_s, std::mt19937_64& rng, core::Vec3& pos_W_m, core::Vec3& euler_rad) noexcept override;

 private:
  MocapFreezeParams params_;
  bool held_ = false;   ///< the frozen pose is set
  core::Vec3 pos_W_m_ = core::Vec3::Zero(), euler_rad_ = core::Vec3::Zero();
};

}  // namespace quadfault::faults
