#include "quadfault/faults/invalid_field.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>

namespace quadfault::faults {

InvalidField::InvalidField(std::string key, std::string value, std::string reason)
    : std::invalid_argument(fmt::format("key '{}': value '{}': {}", key, value, reason)),
      key_(std::move(key)), value_(std::move(value)), reason_(std::move(reason)) {}

void require_finite(std::string_view key, double value) {
  if (!std::isfinite(value)) throw InvalidField(std::string(key), number_text(value), "must be finite");
}

void require_positive(std::string_view key, double value) {
  require_finite(key, value);
  if (!(value > 0.0)) throw InvalidField(std::string(key), number_text(value), "must be > 0");
}

void require_non_negative(std::string_view key, double value) {
  require_finite(key, value);
  if (!(value >= 0.0)) throw InvalidField(std::string(key), number_text(value), "must be >= 0");
}

void require_in_range(std::string_view key, double value, double lo, double hi) {
  require_finite(key, value);
  if (!(value >= lo && value <= hi))
    throw InvalidField(std::string(key), number_text(value),
                       fmt::format("must be in [{}, {}]", number_text(lo), number_text(hi)));
}

}  // namespace quadfault::faults
