#include "quadfault/faults/accel_bias.hpp"

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"

namespace quadfault::faults {

void AccelBiasParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_documented_fields(*this);
}

AccelBias::AccelBias(const AccelBiasParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void AccelBias::perturb_onboard(double t_s, std::mt19937_64& /*rng*/, core::AttitudeMeasurement& meas) noexcept {
  if (!params_.schedule.active(t_s)) return;
  meas.specific_force_B_mps2 += params_.bias_B_mps2 + params_.drift_B_mps3 * params_.schedule.elapsed_s(t_s);
}

}  // namespace quadfault::faults
