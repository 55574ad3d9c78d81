#include "quadfault/faults/thrust_ceiling.hpp"

#include <algorithm>
#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"
#include "quadfault/faults/detail/rotor_selection.hpp"

namespace quadfault::faults {

void ThrustCeilingParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  validate_rotor_index(rotor_index);
  require_documented_fields(*this);
}

ThrustCeiling::ThrustCeiling(const ThrustCeilingParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void ThrustCeiling::apply(const plant::PerturbationContext& ctx, std::mt19937_64& /*rng*/,
                          plant::VehicleCondition& condition) noexcept {
  if (!params_.schedule.active(ctx.t_s)) return;
  condition.rotor_failures = true;
  const double ceiling_rpm = params_.ceiling_rpm(ctx.t_s);
  for (std::size_t i = 0; i < condition.rotor_max_speed_rpm.size(); ++i)
    if (selects_rotor(params_.rotor_index, i))
      condition.rotor_max_speed_rpm[i] = std::min(condition.rotor_max_speed_rpm[i], ceiling_rpm);
}

}  // namespace quadfault::faults
