#include "quadfault/faults/attitude_bias.hpp"

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"

namespace quadfault::faults {

void AttitudeBiasParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_documented_fields(*this);
}

AttitudeBias::AttitudeBias(const AttitudeBiasParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void AttitudeBias::perturb(double t_s, std::mt19937_64& /*rng*/, core::Vec3& /*pos_W_m*/, core::Vec3& euler_rad) noexcept {
  if (params_.schedule.active(t_s)) euler_rad += params_.bias_rad;
}

}  // namespace quadfault::faults
