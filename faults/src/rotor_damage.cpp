#include "quadfault/faults/rotor_damage.hpp"

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"
#include "quadfault/faults/detail/rotor_selection.hpp"
#include "quadfault/faults/fields.hpp"

namespace quadfault::faults {

void RotorDamageParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  validate_rotor_index(rotor_index);
  require_documented_fields(*this);
}

RotorDamage::RotorDamage(const RotorDamageParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void RotorDamage::apply(const plant::PerturbationContext& ctx, std::mt19937_64& /*rng*/,
                        plant::VehicleCondition& condition) noexcept {
  if (!params_.schedule.active(ctx.t_s)) return;
  for (std::size_t i = 0; i < condition.rotor_efficiency.size(); ++i) {
    if (!selects_rotor(params_.rotor_index, i)) continue;
    condition.rotor_efficiency[i] *= 1.0 - params_.loss_fraction;
    condition.rotor_imbalance_N[i] += params_.imbalance_N;
  }
}

}  // namespace quadfault::faults
