#include "quadfault/core/validation.hpp"

namespace quadfault::core {

namespace {
std::string joined_key(std::string_view owner, std::string_view field) {
  return owner.empty() ? std::string(field) : std::string(owner) + "." + std::string(field);
}
}  // namespace

InvalidParameter::InvalidParameter(std::string owner, std::string field, std::string value, std::string rule)
    : std::invalid_argument(joined_key(owner, field) + " = " + value + ": " + rule),
      owner_(std::move(owner)), field_(std::move(field)), value_(std::move(value)), rule_(std::move(rule)) {}

std::string InvalidParameter::key() const { return joined_key(owner_, field_); }

InvalidParameter InvalidParameter::within(std::string_view prefix) const {
  return InvalidParameter(owner_, std::string(prefix) + field_, value_, rule_);
}

void fail_parameter(std::string_view owner, std::string_view field, double value, std::string_view rule) {
  throw InvalidParameter(std::string(owner), std::string(field), number_text(value), std::string(rule));
}

void require_greater(std::string_view owner, std::string_view field, double value, std::string_view other, double bound) {
  if (!(value > bound))
    fail_parameter(owner, field, value, "must be > " + std::string(other) + " (" + number_text(bound) + ")");
}

}  // namespace quadfault::core
