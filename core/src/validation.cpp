#include "quadfault/core/validation.hpp"

#include <sstream>

namespace quadfault::core {

void fail_parameter(std::string_view owner, std::string_view field, double value, std::string_view rule) {
  std::ostringstream msg;
  msg.precision(17);
  msg << owner << "." << field << " = " << value << ": " << rule;
  throw InvalidParameter(msg.str());
}

}  // namespace quadfault::core
