#include "quadfault/faults/payload_step.hpp"

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/detail/vector_checks.hpp"

namespace quadfault::faults {

void PayloadStepParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_documented_fields(*this);
  require_norm_at_most("offset_B_m", offset_B_m, 1.0);
}

PayloadStep::PayloadStep(const PayloadStepParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void PayloadStep::apply(const plant::PerturbationContext& ctx, std::mt19937_64& /*rng*/,
                        plant::VehicleCondition& condition) noexcept {
  if (params_.schedule.active(ctx.t_s))
    condition.attach(plant::AttachedMass{params_.mass_kg, params_.offset_B_m});
}

}  // namespace quadfault::faults
