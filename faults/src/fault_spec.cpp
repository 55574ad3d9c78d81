#include "quadfault/faults/fault_spec.hpp"

#include <memory>

#include "quadfault/faults/overloaded.hpp"

namespace quadfault::faults {

namespace {

/// A factory that holds its own copy of the parameters and makes a fresh Fault per flight.
template <class Perturbation, class Fault, class Params>
plant::PerturbationFactory<Perturbation> factory(const Params& params) {
  return [params]() -> std::unique_ptr<Perturbation> { return std::make_unique<Fault>(params); };
}

}  // namespace

void install(const FaultSpec& spec, plant::FlightModel& model) {
  using plant::LinkPerturbation, plant::SensorPerturbation, plant::VehiclePerturbation;
  auto& vehicle = model.vehicle_faults;
  std::visit(Overloaded{
                 [&](const PayloadStepParams& p) { vehicle.push_back(factory<VehiclePerturbation, PayloadStep>(p)); },
                 [&](const RotorDamageParams& p) { vehicle.push_back(factory<VehiclePerturbation, RotorDamage>(p)); },
                 [&](const FanWindParams& p) { vehicle.push_back(factory<VehiclePerturbation, FanWind>(p)); },
                 [&](const DragBoardParams& p) { vehicle.push_back(factory<VehiclePerturbation, DragBoard>(p)); },
                 [&](const UniformWindParams& p) { vehicle.push_back(factory<VehiclePerturbation, UniformWind>(p)); },
                 [&](const DelayJitterParams& p) { model.link_faults.push_back(factory<LinkPerturbation, DelayJitter>(p)); },
                 [&](const SensorNoiseParams& p) { model.sensor_faults.push_back(factory<SensorPerturbation, SensorNoise>(p)); },
             },
             spec);
}

}  // namespace quadfault::faults
