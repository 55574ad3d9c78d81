#include "quadfault/core/validation.hpp"

#include <sstream>

namespace quadfault::core {

namespace {
std::string message(std::string_view owner, std::string_view field, double value, std::string_view rule) {
  std::ostringstream msg;
  msg.precision(17);
  msg << owner << "." << field << " = " << value << ": " << rule;
  return msg.str();
}
}  // namespace

InvalidParameter::InvalidParameter(std::string owner, std::string field, double value, std::string rule)
    : std::invalid_argument(message(owner, field, value, rule)),
      owner_(std::move(owner)), field_(std::move(field)), rule_(std::move(rule)), value_(value) {}

void fail_parameter(std::string_view owner, std::string_view field, double value, std::string_view rule) {
  throw InvalidParameter(std::string(owner), std::string(field), value, std::string(rule));
}

}  // namespace quadfault::core
