#pragma once
// Helpers for the validate() methods of the parameter structs: each names the field, the value and the rule.
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "quadfault/core/fields.hpp"
#include "quadfault/core/types.hpp"

namespace quadfault::core {

/// Thrown by validate(): the message names the struct, the field, the value and the broken rule,
/// "owner.field = value: rule". A free-text one (first constructor) has empty parts.
class InvalidParameter : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
  InvalidParameter(std::string owner, std::string field, double value, std::string rule);
  [[nodiscard]] const std::string& owner() const noexcept { return owner_; }
  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] double value() const noexcept { return value_; }
  [[nodiscard]] const std::string& rule() const noexcept { return rule_; }

 private:
  std::string owner_, field_, rule_;
  double value_ = std::nan("");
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
/// Throws unless value is finite and inside doc.range (the rule of fields.hpp).
inline void require_field(std::string_view owner, std::string_view field, double value, const FieldDoc& doc) {
  require_finite(owner, field, value);
  if (!doc.range.contains(value)) fail_parameter(owner, field, value, doc.range.rule());
}

/// Checks every number() and vector() field of a struct with visit() against its FieldDoc.
template <class T>
void require_fields(std::string_view owner, const T& params) {
  struct Checker {
    std::string_view owner;
    void number(std::string_view key, double& x, Need, const FieldDoc& doc = {}) { require_field(owner, key, x, doc); }
    void vector(std::string_view key, Vec3& v, Need, const FieldDoc& doc = {}) {
      for (int i = 0; i < 3; ++i) require_field(owner, std::string(key) + "[" + std::to_string(i) + "]", v[i], doc);
    }
  } checker{owner};
  T copy = params;
  copy.visit(checker);
}

}  // namespace quadfault::core
