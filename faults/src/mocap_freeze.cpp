#include "quadfault/faults/mocap_freeze.hpp"

#include <limits>

namespace quadfault::faults {

MocapFreeze::MocapFreeze(const MocapFreezeParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void MocapFreeze::perturb(double t_s, std::mt19937_64& /*rng*/, core::Vec3& pos_W_m, core::Vec3& euler_rad) noexcept {
  if (!params_.schedule.active(t_s)) return;
  if (!held_) {
    pos_W_m_ = pos_W_m;
    euler_rad_ = euler_rad;
    held_ = true;
  }
  pos_W_m = pos_W_m_;
  euler_rad = euler_rad_;
}

}  // namespace quadfault::faults
