#include "quadfault/faults/fan_wind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "quadfault/faults/detail/field_checks.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/detail/vector_checks.hpp"

namespace quadfault::faults {

namespace {
double quadratic(const FanWindParams& p, double x_m) {
  return (p.c2_per_ms * x_m + p.c1_per_s) * x_m + p.c0_mps;
}
}  // namespace

void FanWindParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_finite("position_W_m", position_W_m);
  require_finite("direction_W", direction_W);
  if (!(direction_W.norm() > 1e-9))
    throw InvalidParameter("direction_W", vector_text(direction_W), "must not be the zero vector");
  require_finite("c0_mps", c0_mps);
  require_finite("c1_per_s", c1_per_s);
  require_finite("c2_per_ms", c2_per_ms);
  const double fan_x_m = position_W_m.dot(direction_W.normalized());
  require_finite("fit_end_m", fit_end_m);
  if (!(fit_end_m > fan_x_m))
    throw InvalidParameter("fit_end_m", number_text(fit_end_m),
                       fmt::format("must be downstream of the fan (axial coordinate {})", number_text(fan_x_m)));
  // The speed on [fan_x, fit_end] (its extremes are at the ends and the vertex) must not be
  // negative anywhere, nor above the strongest wind a fault may blow.
  double lowest_mps = std::min(quadratic(*this, fan_x_m), quadratic(*this, fit_end_m));
  double highest_mps = std::max(quadratic(*this, fan_x_m), quadratic(*this, fit_end_m));
  if (c2_per_ms != 0.0) {
    const double vertex_m = -c1_per_s / (2.0 * c2_per_ms);
    if (vertex_m > fan_x_m && vertex_m < fit_end_m) {
      lowest_mps = std::min(lowest_mps, quadratic(*this, vertex_m));
      highest_mps = std::max(highest_mps, quadratic(*this, vertex_m));
    }
  }
  if (lowest_mps < 0.0)
    throw InvalidParameter("c0_mps", number_text(c0_mps),
                       fmt::format("the eq 40 profile goes negative ({} m/s) between the fan and fit_end_m",
                                   number_text(lowest_mps)));
  if (!(highest_mps <= kMaxWindSpeed_mps))
    throw InvalidParameter("c0_mps", number_text(c0_mps),
                           fmt::format("the eq 40 profile reaches {:.6g} m/s between the fan and fit_end_m, above the "
                                       "{} m/s a wind fault may blow",
                                       highest_mps, number_text(kMaxWindSpeed_mps)));
  require_documented_fields(*this);
}

FanWind::FanWind(const FanWindParams& params)
    : params_(params), axis_W_(core::Vec3::UnitX()), fan_x_m_(0.0) {
  params_.validate(std::numeric_limits<double>::infinity());
  axis_W_ = params_.direction_W.normalized();
  fan_x_m_ = params_.position_W_m.dot(axis_W_);
}

double FanWind::axis_speed_mps(double x_m) const noexcept {
  if (x_m < fan_x_m_) return 0.0;
  return quadratic(params_, std::min(x_m, params_.fit_end_m));  // eq 40, held past the fit
}

core::Vec3 FanWind::wind_at(double t_s, const core::Vec3& pos_W_m) const noexcept {
  if (!params_.schedule.active(t_s)) return core::Vec3::Zero();
  const double ramp = params_.ramp_up_s > 0.0
                          ? std::clamp(params_.schedule.elapsed_s(t_s) / params_.ramp_up_s, 0.0, 1.0)
                          : 1.0;
  const core::Vec3 from_fan_m = pos_W_m - params_.position_W_m;
  const double s_m = from_fan_m.dot(axis_W_);  // distance along the jet
  if (s_m < 0.0) return core::Vec3::Zero();
  const double r_m = (from_fan_m - s_m * axis_W_).norm();
  const double b_m = params_.half_width_m + params_.spread_rate * s_m;
  const double profile = std::exp(-std::numbers::ln2 * (r_m / b_m) * (r_m / b_m));
  return ramp * axis_speed_mps(fan_x_m_ + s_m) * profile * axis_W_;
}

void FanWind::apply(const plant::PerturbationContext& ctx, std::mt19937_64& /*rng*/,
                    plant::VehicleCondition& condition) noexcept {
  condition.wind_W_mps += wind_at(ctx.t_s, ctx.pos_W_m);
}

}  // namespace quadfault::faults
