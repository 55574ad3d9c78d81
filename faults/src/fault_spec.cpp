#include "quadfault/faults/fault_spec.hpp"

#include <memory>
#include <type_traits>

namespace quadfault::faults {
namespace {

/// The model's list of factories of the plant interface Fault acts through.
template <class Fault>
auto& factories(plant::FlightModel& model) {
  if constexpr (std::is_base_of_v<plant::VehiclePerturbation, Fault>) return model.vehicle_faults;
  else if constexpr (std::is_base_of_v<plant::LinkPerturbation, Fault>) return model.link_faults;
  else {
    static_assert(std::is_base_of_v<plant::SensorPerturbation, Fault>, "a fault acts through one plant interface");
    return model.sensor_faults;
  }
}

}  // namespace

void install(const FaultSpec& spec, plant::FlightModel& model) {
  std::visit(
      [&model]<class Params>(const Params& params) {
        using Fault = typename Params::Perturbation;
        // The factory holds its own copy of the parameters and makes a fresh Fault per flight.
        factories<Fault>(model).push_back([params] { return std::make_unique<Fault>(params); });
      },
      spec);
}

}  // namespace quadfault::faults
