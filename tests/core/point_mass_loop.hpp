#pragma once
// A test-only closed loop: the translational rigid body of eq 4 (full trigonometry, not the
// controller's small-angle eq 9) with an ideal attitude loop that holds the commanded angles,
// integrated at a fine step, and the position controller run with a zero-order hold.
#include <functional>
#include <vector>

#include "quadfault/core/controller.hpp"
#include "quadfault/core/reference_trajectory.hpp"
#include "quadfault/core/vehicle_params.hpp"

namespace quadfault::core::testing {

struct LoopSample {
  double t_s = 0.0;
  Vec3 pos_W_m = Vec3::Zero();
  Vec3 vel_W_mps = Vec3::Zero();
  Vec3 estimate_W_mps2 = Vec3::Zero();  ///< w~ used at this step
  Vec3 disturbance_W_mps2 = Vec3::Zero();  ///< the true w(t) applied during this step
};

struct PointMassLoop {
  VehicleParams vehicle;           ///< the true vehicle
  double control_dt_s = 0.02;      ///< position loop period (50 Hz, section 5.3.1)
  int substeps = 20;               ///< plant steps per control step
  std::function<Vec3(double)> disturbance = [](double) { return Vec3::Zero(); };  ///< w(t), m/s^2

  /// Flies from rest at start_W_m; one sample per control step, taken before the step.
  std::vector<LoopSample> run(PositionController& ctl, const ReferenceTrajectory& ref,
                              double duration_s, const Vec3& start_W_m) const;
};

}  // namespace quadfault::core::testing
