#include "quadfault/faults/payload_step.hpp"

#include <limits>

#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/detail/vector_checks.hpp"

namespace quadfault::faults {

void PayloadStepParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_finite("mass_kg", mass_kg);
  if (!(mass_kg > 0.0 && mass_kg <= 5.0))
    throw InvalidParameter("mass_kg", number_text(mass_kg), "must be in (0, 5] kg");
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
