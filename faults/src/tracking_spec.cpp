#include "quadfault/faults/tracking_spec.hpp"

#include <fmt/format.h>

#include <utility>

namespace quadfault::faults {

namespace {

// owner is empty for the file's keys (the parser adds "tracking.").
void validate_radii(std::string_view owner, double tube_radius_m, double safety_radius_m) {
  core::require_positive(owner, "tube_radius_m", tube_radius_m);
  core::require_positive(owner, "safety_radius_m", safety_radius_m);
  if (!(safety_radius_m > tube_radius_m))
    throw InvalidParameter(std::string(owner), "safety_radius_m", number_text(safety_radius_m),
                           fmt::format("must exceed tube_radius_m ({})", number_text(tube_radius_m)));
}

}  // namespace

void TrackingSpec::validate(double duration_s) const {
  validate_radii({}, tube_radius_m, safety_radius_m);
  for (const auto& [key, value] : {std::pair{"window_from_s", window_from_s}, std::pair{"window_to_s", window_to_s}})
    if (value) validate_time(key, *value, duration_s);
  if (window_from_s && window_to_s && !(*window_to_s > *window_from_s))
    throw InvalidParameter("window_to_s", number_text(*window_to_s),
                           fmt::format("must be after window_from_s ({})", number_text(*window_from_s)));
}

void TrackingSpec::validate_resolved() const {
  constexpr std::string_view owner = "TrackingSpec";
  validate_radii(owner, tube_radius_m, safety_radius_m);
  if (fault_onset_s) core::require_finite(owner, "fault_onset_s", *fault_onset_s);
  if (window_from_s) core::require_finite(owner, "window_from_s", *window_from_s);
  if (window_to_s) core::require_finite(owner, "window_to_s", *window_to_s);
}

}  // namespace quadfault::faults
