#include "quadfault/faults/uniform_wind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/detail/vector_checks.hpp"

namespace quadfault::faults {

void UniformWindParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_norm_at_most("wind_W_mps", wind_W_mps, kMaxWindSpeed_mps);
  require_documented_fields(*this);
  if (turbulence) {
    try {
      turbulence->validate();
    } catch (const InvalidParameter& e) {
      throw e.within("turbulence.");
    }
  }
}

UniformWind::UniformWind(const UniformWindParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
  if (params_.turbulence) turbulence_.emplace(*params_.turbulence);
}

core::Vec3 UniformWind::mean_wind_W_mps(double t_s) const noexcept {
  if (!params_.schedule.active(t_s)) return core::Vec3::Zero();
  if (params_.ramp_s <= 0.0) return params_.wind_W_mps;
  return std::clamp(params_.schedule.elapsed_s(t_s) / params_.ramp_s, 0.0, 1.0) * params_.wind_W_mps;
}

void UniformWind::apply(const plant::PerturbationContext& ctx, std::mt19937_64& rng,
                        plant::VehicleCondition& condition) noexcept {
  if (!params_.schedule.active(ctx.t_s)) return;
  const core::Vec3 mean_mps = mean_wind_W_mps(ctx.t_s);
  condition.wind_W_mps += mean_mps;
  if (turbulence_) condition.wind_W_mps += turbulence_->step(ctx.dt_s, mean_mps.norm(), rng);
}

}  // namespace quadfault::faults
