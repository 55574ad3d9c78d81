#include "quadfault/faults/detail/vector_checks.hpp"

#include <fmt/format.h>

#include "quadfault/faults/fields.hpp"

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

}  // namespace quadfault::faults
