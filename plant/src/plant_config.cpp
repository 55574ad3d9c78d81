#include "quadfault/core/validation.hpp"
#include "quadfault/plant/plant_state.hpp"

namespace quadfault::plant {

void PlantConfig::validate() const {
  vehicle.validate();
  rotor.validate();
  core::require_positive("PlantConfig", "dt_s", dt_s);
  core::require_positive("PlantConfig", "rotor_time_constant_s", rotor_time_constant_s);
}

}  // namespace quadfault::plant
