#pragma once
// Small helpers for the open-loop plant tests.
#include <cmath>

#include "quadfault/plant/perturbation.hpp"
#include "quadfault/plant/plant_state.hpp"
#include "quadfault/plant/rotor_model.hpp"

namespace quadfault::plant::testing {

/// Free air (no ground), 1 kHz, the paper's vehicle.
inline PlantConfig free_air() {
  PlantConfig config;
  config.ground_enabled = false;
  return config;
}

/// At rest at `pos` with every rotor already spinning at speed_rpm.
inline PlantInitialState spinning_at(const core::Vec4& speed_rpm,
                                     const core::Vec3& pos = core::Vec3(0.0, 0.0, 1.0)) {
  PlantInitialState init;
  init.pos_W_m = pos;
  init.rotor_speed_rpm = speed_rpm;
  return init;
}

/// Hover trim of eq 34 for the paper's vehicle: (m g / 4 / kF)^(1/eF), about 2785 RPM.
inline double hover_rpm(const PlantConfig& c) {
  return std::pow(c.vehicle.mass_kg * c.vehicle.gravity_mps2 / 4.0 / c.rotor.thrust_coeff,
                  1.0 / c.rotor.thrust_exponent);
}

/// Steps a plant n times with a constant command and condition.
template <class Plant>
void run_for(Plant& plant, const core::Vec4& cmd_rpm, const VehicleCondition& condition, int n) {
  for (int i = 0; i < n; ++i) plant.step(cmd_rpm, condition);
}

/// Drops a plant from height_m with every rotor cut (efficiency 0) and the drag scaled by
/// drag_multiplier, for n steps; returns the final state.
template <class Plant>
PlantState drop(const PlantConfig& config, double height_m, double drag_multiplier, int n) {
  VehicleCondition cut;
  cut.rotor_efficiency = {0.0, 0.0, 0.0, 0.0};
  cut.drag_multiplier = drag_multiplier;
  Plant plant(config, spinning_at(core::Vec4::Constant(1.0), core::Vec3(0.0, 0.0, height_m)));
  run_for(plant, core::Vec4::Constant(1.0), cut, n);
  return plant.state();
}

/// Holds hover trim from rest at (0, 0, 1) m for n steps; returns the final state.
template <class Plant>
PlantState hold_trim(const PlantConfig& config, int n) {
  const core::Vec4 trim = core::Vec4::Constant(hover_rpm(config));
  Plant plant(config, spinning_at(trim));
  run_for(plant, trim, VehicleCondition{}, n);
  return plant.state();
}

}  // namespace quadfault::plant::testing
