#include "quadfault/faults/gyro_bias.hpp"

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"

namespace quadfault::faults {

void GyroBiasParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_documented_fields(*this);
}

GyroBias::GyroBias(const GyroBiasParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void GyroBias::perturb_onboard(double t_s, std::mt19937_64& /*rng*/, core::AttitudeMeasurement& meas) noexcept {
  if (!params_.schedule.active(t_s)) return;
  meas.gyro_B_radps += params_.bias_B_radps + params_.drift_B_radps2 * params_.schedule.elapsed_s(t_s);
}

}  // namespace quadfault::faults
