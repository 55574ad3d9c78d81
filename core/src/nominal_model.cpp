#include "quadfault/core/nominal_model.hpp"

#include "quadfault/core/validation.hpp"

namespace quadfault::core {

void InputLimits::validate() const {
  constexpr std::string_view kOwner = "InputLimits";
  require_in_range(kOwner, "max_tilt_rad", max_tilt_rad, 1e-3, 1.5);
  require_non_negative(kOwner, "min_thrust_N", min_thrust_N);
  require_positive(kOwner, "max_thrust_N", max_thrust_N);
  if (!(max_thrust_N > min_thrust_N))
    fail_parameter(kOwner, "max_thrust_N", max_thrust_N, "must be > min_thrust_N");
}

}  // namespace quadfault::core
