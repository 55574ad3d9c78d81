#include "quadfault/faults/rotor_slow.hpp"

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"
#include "quadfault/faults/detail/rotor_selection.hpp"

namespace quadfault::faults {

void RotorSlowParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  validate_rotor_index(rotor_index);
  require_documented_fields(*this);
}

RotorSlow::RotorSlow(const RotorSlowParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void RotorSlow::apply(const plant::PerturbationContext& ctx, std::mt19937_64& /*rng*/,
                      plant::VehicleCondition& condition) noexcept {
  if (!params_.schedule.active(ctx.t_s)) return;
  condition.rotor_failures = true;
  for (std::size_t i = 0; i < condition.rotor_lag_factor.size(); ++i)
    if (selects_rotor(params_.rotor_index, i)) condition.rotor_lag_factor[i] *= params_.time_constant_factor;
}

}  // namespace quadfault::faults
