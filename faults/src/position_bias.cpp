#include "quadfault/faults/position_bias.hpp"

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"

namespace quadfault::faults {

void PositionBiasParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_documented_fields(*this);
}

PositionBias::PositionBias(const PositionBiasParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void PositionBias::perturb(double t_s, std::mt19937_64& /*rng*/, core::Vec3& pos_W_m, core::Vec3& /*euler_rad*/) noexcept {
  if (!params_.schedule.active(t_s)) return;
  pos_W_m += params_.bias_W_m + params_.drift_W_mps * params_.schedule.elapsed_s(t_s);
}

}  // namespace quadfault::faults
