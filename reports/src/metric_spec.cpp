#include "quadfault/reports/metric_spec.hpp"

#include <fmt/format.h>

#include <cmath>

#include "quadfault/core/validation.hpp"

namespace quadfault::reports {
namespace {

[[noreturn]] void reject(std::string_view field, double value, std::string_view rule) {
  throw core::InvalidParameter(fmt::format("MetricSpec.{} = {}: {}", field, value, rule));
}

void require_finite(std::string_view field, double value) {
  if (!std::isfinite(value)) reject(field, value, "must be finite");
}

}  // namespace

double MetricSpec::band() const noexcept { return band_pct / 100.0 * std::abs(step()); }

std::string_view MetricSpec::unit() const noexcept { return quantity == MeasuredQuantity::velocity ? "m/s" : "m"; }

double MetricSpec::measured(const plant::TraceSample& sample) const noexcept {
  const auto i = static_cast<Eigen::Index>(axis);
  return quantity == MeasuredQuantity::velocity ? sample.vel_mps[i] : sample.pos_m[i];
}

double MetricSpec::reference(const plant::TraceSample& sample) const noexcept {
  if (quantity == MeasuredQuantity::position) return sample.ref_pos_m[static_cast<Eigen::Index>(axis)];
  return sample.t_s < step_time_s ? initial : target;
}

void MetricSpec::validate() const {
  if (axis < 0 || axis > 2) reject("axis", axis, "must be 0 (x), 1 (y) or 2 (z)");
  if (quantity != MeasuredQuantity::position && quantity != MeasuredQuantity::velocity)
    reject("quantity", static_cast<int>(quantity), "must be position (0) or velocity (1)");
  require_finite("step_time_s", step_time_s);
  require_finite("initial", initial);
  require_finite("target", target);
  if (!(std::abs(step()) > 0.0))
    reject("target", target, fmt::format("must differ from initial = {} (the step is zero)", initial));
  if (fault_onset_s) require_finite("fault_onset_s", *fault_onset_s);
  if (!(band_pct > 0.0 && band_pct < 100.0)) reject("band_pct", band_pct, "must be in (0, 100)");
  if (!(final_window_s > 0.0) || !std::isfinite(final_window_s))
    reject("final_window_s", final_window_s, "must be finite and > 0");
}

std::string_view axis_name(int axis) noexcept {
  switch (axis) {
    case 0: return "x";
    case 1: return "y";
    case 2: return "z";
    default: return "?";
  }
}

std::string_view to_string(MeasuredQuantity quantity) noexcept {
  switch (quantity) {
    case MeasuredQuantity::position: return "position";
    case MeasuredQuantity::velocity: return "velocity";
  }
  return "unknown";
}

}  // namespace quadfault::reports
