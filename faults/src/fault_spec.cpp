#include "quadfault/faults/fault_spec.hpp"

#include <memory>

#include "quadfault/faults/overloaded.hpp"

namespace quadfault::faults {

void install(const FaultSpec& spec, plant::FlightConfig& config) {
  auto vehicle = [&config](auto perturbation) { config.vehicle_perturbations.push_back(std::move(perturbation)); };
  std::visit(Overloaded{
                 [&](const PayloadStepParams& p) { vehicle(std::make_shared<PayloadStep>(p)); },
                 [&](const RotorDamageParams& p) { vehicle(std::make_shared<RotorDamage>(p)); },
                 [&](const FanWindParams& p) { vehicle(std::make_shared<FanWind>(p)); },
                 [&](const DragBoardParams& p) { vehicle(std::make_shared<DragBoard>(p)); },
                 [&](const UniformWindParams& p) { vehicle(std::make_shared<UniformWind>(p)); },
                 [&](const DelayJitterParams& p) {
                   config.link_perturbations.push_back(std::make_shared<DelayJitter>(p));
                 },
                 [&](const SensorNoiseParams& p) {
                   config.sensor_perturbations.push_back(std::make_shared<SensorNoise>(p));
                 },
             },
             spec);
}

}  // namespace quadfault::faults
