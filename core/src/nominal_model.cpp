#include "quadfault/core/nominal_model.hpp"

#include "quadfault/core/validation.hpp"

namespace quadfault::core {

void InputLimits::validate() const {
  constexpr std::string_view kOwner = "InputLimits";
  require_fields(kOwner, *this);
  if (!(max_thrust_N > min_thrust_N))
    fail_parameter(kOwner, "max_thrust_N", max_thrust_N, "must be > min_thrust_N");
}

}  // namespace quadfault::core
