#include "quadfault/faults/rotor_stuck.hpp"

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"
#include "quadfault/faults/detail/rotor_selection.hpp"

namespace quadfault::faults {

void RotorStuckParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  validate_rotor_index(rotor_index);
  require_documented_fields(*this);
}

RotorStuck::RotorStuck(const RotorStuckParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void RotorStuck::apply(const plant::PerturbationContext& ctx, std::mt19937_64& /*rng*/,
                       plant::VehicleCondition& condition) noexcept {
  if (!params_.schedule.active(ctx.t_s)) return;
  if (!latched_) {
    held_rpm_ = params_.speed_rpm > 0.0 ? core::Vec4::Constant(params_.speed_rpm) : ctx.rotor_speed_rpm;
    latched_ = true;
  }
  condition.rotor_failures = true;
  for (std::size_t i = 0; i < condition.rotor_forced_speed_rpm.size(); ++i)
    if (selects_rotor(params_.rotor_index, i))
      condition.rotor_forced_speed_rpm[i] = held_rpm_[static_cast<Eigen::Index>(i)];
}

}  // namespace quadfault::faults
