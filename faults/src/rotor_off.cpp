#include "quadfault/faults/rotor_off.hpp"

#include <limits>

#include "quadfault/faults/detail/rotor_selection.hpp"

namespace quadfault::faults {

void RotorOffParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  validate_rotor_index(rotor_index);
}

RotorOff::RotorOff(const RotorOffParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void RotorOff::apply(const plant::PerturbationContext& ctx, std::mt19937_64& /*rng*/,
                     plant::VehicleCondition& condition) noexcept {
  if (!params_.schedule.active(ctx.t_s)) return;
  condition.rotor_failures = true;
  for (std::size_t i = 0; i < condition.rotor_forced_speed_rpm.size(); ++i) {
    if (!selects_rotor(params_.rotor_index, i)) continue;
    condition.rotor_forced_speed_rpm[i] = 0.0;
    condition.rotor_forced_at_once[i] = condition.rotor_forced_at_once[i] || params_.at_once;
  }
}

}  // namespace quadfault::faults
