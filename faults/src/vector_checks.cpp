#include "quadfault/faults/detail/vector_checks.hpp"

#include <fmt/format.h>

#include "quadfault/faults/fields.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::faults {

std::string vector_text(const core::Vec3& v) {
  return fmt::format("[{}, {}, {}]", number_text(v.x()), number_text(v.y()), number_text(v.z()));
}

void require_finite(std::string_view key, const core::Vec3& v) {
  if (!v.allFinite()) throw InvalidParameter(std::string(key), vector_text(v), "must be finite");
}

void require_norm_at_most(std::string_view key, const core::Vec3& v, double max_norm) {
  require_finite(key, v);
  if (v.norm() > max_norm)
    throw InvalidParameter(std::string(key), vector_text(v),
                       fmt::format("magnitude must be <= {}", number_text(max_norm)));
}

double reference_reach_m() noexcept { return plant::DivergenceLimits{}.max_distance_m; }

void require_within_reach(std::string_view key, const core::Vec3& position_W_m) {
  require_finite(key, position_W_m);
  if (position_W_m.norm() > reference_reach_m())
    throw InvalidParameter(std::string(key), vector_text(position_W_m),
                           fmt::format("must be within {} m of the origin (beyond it a flight counts as diverged)",
                                       number_text(reference_reach_m())));
}

}  // namespace quadfault::faults
