#pragma once
// Validation of vector fields, in the style of core/validation.hpp (key, value text, rule).
// Internal (detail/): the readers of vector fields (faults, scenarios, trajectories).
#include <string>
#include <string_view>

#include "quadfault/core/types.hpp"

namespace quadfault::faults {

/// "[x, y, z]", as an error message shows a vector value.
[[nodiscard]] std::string vector_text(const core::Vec3& v);
/// Throws InvalidParameter unless every component is finite.
void require_finite(std::string_view key, const core::Vec3& v);
/// Throws unless finite with Euclidean norm <= max_norm.
void require_norm_at_most(std::string_view key, const core::Vec3& v, double max_norm);

/// The strongest steady wind a fault may blow, in m/s (a gale; uniform_wind's mean, fan_wind's jet).
inline constexpr double kMaxWindSpeed_mps = 30.0;

/// How far from the origin a reference may lead, in m: a flight beyond it counts as diverged
/// (plant::DivergenceLimits::max_distance_m), so no flight could follow the reference there.
[[nodiscard]] double reference_reach_m() noexcept;
/// Throws unless the position is finite and within reference_reach_m() of the origin.
void require_within_reach(std::string_view key, const core::Vec3& position_W_m);

}  // namespace quadfault::faults
