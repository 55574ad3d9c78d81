#pragma once
// The one validation family of every parameter struct (controller gains, vehicle, references, fault
// and scenario sections): each helper names the field, the value and the broken rule.
// A struct that knows its name passes it as owner ("VehicleParams", "pid"); a section of a
// scenario file leaves it out, and the parser that knows where the section is adds the file, line
// and column (faults/src/scenario_parser.cpp) or a prefix (InvalidParameter::within).
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "quadfault/core/fields.hpp"
#include "quadfault/core/types.hpp"

namespace quadfault::core {

/// Thrown by validate(): "owner.field = value: rule" ("field = value: rule" without an owner).
/// A free-text one (first constructor) has empty parts.
class InvalidParameter : public std::invalid_argument {
 public:
  explicit InvalidParameter(const std::string& what) : std::invalid_argument(what) {}
  /// value is the text shown (number_text for a number).
  InvalidParameter(std::string owner, std::string field, std::string value, std::string rule);
  InvalidParameter(std::string field, std::string value, std::string rule)
      : InvalidParameter({}, std::move(field), std::move(value), std::move(rule)) {}
  [[nodiscard]] const std::string& owner() const noexcept { return owner_; }
  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }
  [[nodiscard]] const std::string& rule() const noexcept { return rule_; }
  /// "owner.field", or "field" without an owner.
  [[nodiscard]] std::string key() const;
  /// The same error with prefix in front of its field ("turbulence." + "intensity_mps").
  [[nodiscard]] InvalidParameter within(std::string_view prefix) const;

 private:
  std::string owner_, field_, value_, rule_;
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
  if (!(value >= lo && value <= hi)) fail_parameter(owner, field, value, Range::closed(lo, hi).rule());
}
/// A rule across two fields, stated with both values: "owner.field = value: must be > other (bound)".
void require_greater(std::string_view owner, std::string_view field, double value, std::string_view other, double bound);
/// Throws unless value is finite and inside doc.range (the rule of fields.hpp).
inline void require_field(std::string_view owner, std::string_view field, double value, const FieldDoc& doc) {
  require_finite(owner, field, value);
  if (!doc.range.contains(value)) fail_parameter(owner, field, value, doc.range.rule());
}

// The same rules for a section that does not know its name (the caller adds where it is).
inline void require_finite(std::string_view field, double value) { require_finite({}, field, value); }
inline void require_positive(std::string_view field, double value) { require_positive({}, field, value); }
inline void require_non_negative(std::string_view field, double value) { require_non_negative({}, field, value); }
inline void require_in_range(std::string_view field, double value, double lo, double hi) {
  require_in_range({}, field, value, lo, hi);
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
