// validate() of the vehicle and rotor parameter structs.
#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/core/validation.hpp"
#include "quadfault/core/vehicle_params.hpp"

namespace quadfault::core {

void VehicleParams::validate() const {
  constexpr std::string_view kOwner = "VehicleParams";
  require_positive(kOwner, "mass_kg", mass_kg);
  require_positive(kOwner, "inertia_kgm2.x", inertia_kgm2.x());
  require_positive(kOwner, "inertia_kgm2.y", inertia_kgm2.y());
  require_positive(kOwner, "inertia_kgm2.z", inertia_kgm2.z());
  require_positive(kOwner, "arm_m", arm_m);
  require_non_negative(kOwner, "drag_coeff_kgpm.x", drag_coeff_kgpm.x());
  require_non_negative(kOwner, "drag_coeff_kgpm.y", drag_coeff_kgpm.y());
  require_non_negative(kOwner, "drag_coeff_kgpm.z", drag_coeff_kgpm.z());
  require_positive(kOwner, "gravity_mps2", gravity_mps2);
}

void RotorCurve::validate() const {
  constexpr std::string_view kOwner = "RotorCurve";
  require_positive(kOwner, "thrust_coeff", thrust_coeff);
  require_positive(kOwner, "thrust_exponent", thrust_exponent);
  require_positive(kOwner, "torque_coeff", torque_coeff);
  require_positive(kOwner, "torque_exponent", torque_exponent);
  require_positive(kOwner, "min_speed_rpm", min_speed_rpm);
  require_positive(kOwner, "max_speed_rpm", max_speed_rpm);
  require_greater(kOwner, "max_speed_rpm", max_speed_rpm, "min_speed_rpm", min_speed_rpm);
}

}  // namespace quadfault::core
