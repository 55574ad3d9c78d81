#pragma once
// The error a fault or scenario section's validate() throws: the key (relative to its section), the
// value as text and the broken rule. The parser turns it into a ScenarioError with file:line:column.
#include <stdexcept>
#include <string>
#include <string_view>

#include "quadfault/core/fields.hpp"

namespace quadfault::faults {

class InvalidField : public std::invalid_argument {
 public:
  InvalidField(std::string key, std::string value, std::string reason);
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }

 private:
  std::string key_, value_, reason_;
};

/// The shortest text that reads back as the same double (what the error messages show).
using core::number_text;

/// Throws InvalidField(key, value, reason) unless value is finite.
void require_finite(std::string_view key, double value);
/// Throws unless value is finite and > 0.
void require_positive(std::string_view key, double value);
/// Throws unless value is finite and >= 0.
void require_non_negative(std::string_view key, double value);
/// Throws unless value is finite and in [lo, hi].
void require_in_range(std::string_view key, double value, double lo, double hi);

}  // namespace quadfault::faults
