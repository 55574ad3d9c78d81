#include "quadfault/faults/metric_spec.hpp"

#include <fmt/format.h>

#include <cmath>

namespace quadfault::faults {

namespace {

// Rules both validations apply; owner is empty for the file's keys (the parser adds "metric.").
void validate_band(std::string_view owner, double band_pct) {
  core::require_finite(owner, "band_pct", band_pct);
  if (!(band_pct > 0.0 && band_pct <= 100.0)) core::fail_parameter(owner, "band_pct", band_pct, "must be in (0, 100]");
}

void validate_window_order(std::string_view owner, double from_s, double to_s) {
  if (!(to_s > from_s))
    core::fail_parameter(owner, "window_to_s", to_s, fmt::format("must be after window_from_s ({})", number_text(from_s)));
}

}  // namespace

double MetricSpec::band() const noexcept { return band_pct / 100.0 * std::abs(step()); }

std::string_view MetricSpec::unit() const noexcept { return quantity() == MeasuredQuantity::velocity ? "m/s" : "m"; }

double MetricSpec::measured(const plant::TraceSample& sample) const noexcept {
  const auto i = static_cast<Eigen::Index>(axis);
  return quantity() == MeasuredQuantity::velocity ? sample.vel_W_mps[i] : sample.pos_W_m[i];
}

double MetricSpec::reference(const plant::TraceSample& sample) const noexcept {
  if (quantity() == MeasuredQuantity::position) return sample.ref_pos_W_m[static_cast<Eigen::Index>(axis)];
  return sample.t_s < step_time_s ? initial : target;
}

void MetricSpec::validate(double duration_s) const {
  if (step_m.has_value() == step_mps.has_value())
    throw InvalidParameter("step_m", step_m ? number_text(*step_m) : "",
                           "give exactly one of step_m (judge position) and step_mps (judge velocity)");
  // 1 mm (1 mm/s): a smaller step is below what motion capture resolves, and the errors in % of it
  // overflow; 1000 m (100 m/s): the distance (speed) beyond which a flight counts as diverged.
  if (step_m) require_in_range("step_m", *step_m, 1e-3, 1e3);
  if (step_mps) require_in_range("step_mps", *step_mps, 1e-3, 1e2);
  validate_time("window_from_s", window_from_s, duration_s);
  validate_time("window_to_s", window_to_s, duration_s);
  validate_window_order({}, window_from_s, window_to_s);
  validate_band({}, band_pct);
  if (settle_from_s) validate_time("settle_from_s", *settle_from_s, duration_s);
}

void MetricSpec::validate_resolved() const {
  constexpr std::string_view owner = "MetricSpec";
  if (axis < 0 || axis > 2) core::fail_parameter(owner, "axis", axis, "must be 0 (x), 1 (y) or 2 (z)");
  require_finite(owner, "step_time_s", step_time_s);
  require_finite(owner, "initial", initial);
  require_finite(owner, "target", target);
  if (!(std::abs(step()) > 0.0))
    core::fail_parameter(owner, "target", target,
                         fmt::format("must differ from initial = {} (the step is zero)", number_text(initial)));
  if (fault_onset_s) require_finite(owner, "fault_onset_s", *fault_onset_s);
  require_finite(owner, "window_from_s", window_from_s);
  require_finite(owner, "window_to_s", window_to_s);
  validate_window_order(owner, window_from_s, window_to_s);
  validate_band(owner, band_pct);
}

std::string_view axis_name(int axis) noexcept {
  return axis >= 0 && axis < 3 ? MetricSpec::kAxisNames[axis] : "?";
}

std::string_view to_string(MeasuredQuantity quantity) noexcept {
  switch (quantity) {
    case MeasuredQuantity::position: return "position";
    case MeasuredQuantity::velocity: return "velocity";
  }
  return "unknown";
}

}  // namespace quadfault::faults
