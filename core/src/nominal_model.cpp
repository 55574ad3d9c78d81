#include "quadfault/core/nominal_model.hpp"

#include "quadfault/core/validation.hpp"

namespace quadfault::core {

void InputLimits::validate() const {
  constexpr std::string_view kOwner = "InputLimits";
  require_fields(kOwner, *this);
  require_greater(kOwner, "max_thrust_N", max_thrust_N, "min_thrust_N", min_thrust_N);
}

}  // namespace quadfault::core
