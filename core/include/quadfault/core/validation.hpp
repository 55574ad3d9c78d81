#pragma once
// Helpers for the validate() methods of the parameter structs: each names the field, the value and the rule.
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace quadfault::core {

/// Thrown by validate(): the message names the struct, the field, the value and the broken rule.
class InvalidParameter : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

[[noreturn]] void fail_parameter(std::string_view owner, std::string_view field, double value,
                                 std::string_view rule);

inline void require_finite(std::string_view owner, std::string_view field, double value) {
  if (!std::isfinite(value)) fail_parameter(owner, field, value, "must be finite");
}
inline void require_positive(std::string_view owner, std::string_view field, double value) {
  require_finite(owner, field, value);
  if (!(value > 0.0)) fail_parameter(owner, field, value, "must be > 0");
}
inline void require_non_negative(std::string_view owner, std::string_view field, double value) {
  require_finite(owner, field, value);
  if (!(value >= 0.0)) fail_parameter(owner, field, value, "must be >= 0");
}
inline void require_in_range(std::string_view owner, std::string_view field, double value, double lo,
                             double hi) {
  require_finite(owner, field, value);
  if (!(value >= lo && value <= hi))
    fail_parameter(owner, field, value,
                   "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

}  // namespace quadfault::core
