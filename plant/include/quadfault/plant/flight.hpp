#pragma once
// One closed-loop flight: the Bullet plant wrapping the paper's controller at the paper's rates
// (section 5.3.1). A flight is a pure function of its FlightConfig (including the seed).
#include <cstdint>
#include <memory>
#include <vector>

#include "quadfault/core/controller.hpp"
#include "quadfault/core/reference_trajectory.hpp"
#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/core/vehicle_params.hpp"
#include "quadfault/plant/perturbation.hpp"
#include "quadfault/plant/trace.hpp"

namespace quadfault::plant {

/// Rates and delays of the loop (section 5.3.1 and model.md section 3).
struct LoopRates {
  double physics_hz = 1000.0;          ///< Bullet fixed step rate
  double mocap_hz = 200.0;             ///< motion capture sampling of pose
  double position_hz = 50.0;           ///< ground-station position controller and radio packets
  double attitude_hz = 500.0;          ///< on-board attitude controller
  double link_delay_s = 0.04;          ///< nominal transport delay ground station -> vehicle
  double rotor_time_constant_s = 0.017;///< first-order rotor lag of eq 2 (model.md reading)
  void validate() const;
};

struct InitialState {
  core::Vec3 pos_m = core::Vec3(0.0, 0.0, 1.0);  ///< centre of mass, world frame (Z up)
  double yaw_rad = 0.0;
  bool on_ground = false;  ///< true: start resting on the ground with rotors at minimum speed
};

struct SensorParams {
  double mocap_pos_noise_std_m = 0.0;     ///< Gaussian noise on motion-capture position
  double mocap_att_noise_std_rad = 0.0;   ///< Gaussian noise on motion-capture attitude
  void validate() const;
};

struct FlightConfig {
  core::VehicleParams vehicle;            ///< the true vehicle (the controller has its own nominal copy)
  core::RotorCurve rotor;                 ///< eq 34-35
  LoopRates rates;
  SensorParams sensors;
  InitialState initial;
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  int trace_decimation = 10;              ///< record one sample every N physics steps
  bool ground_enabled = true;             ///< a finite static ground box at z = 0
  std::shared_ptr<const core::ReferenceTrajectory> reference;
  /// Each flight needs its own perturbation instances (they may hold filter state).
  std::vector<std::shared_ptr<VehiclePerturbation>> vehicle_perturbations;
  std::vector<std::shared_ptr<LinkPerturbation>> link_perturbations;
  std::vector<std::shared_ptr<SensorPerturbation>> sensor_perturbations;
  /// Throws std::invalid_argument naming the field and value.
  void validate() const;
};

/// Flies the configuration with the given controllers (reset at the start). Never throws for a
/// diverging flight: the outcome says so. Throws std::invalid_argument for an invalid config.
[[nodiscard]] FlightResult fly(const FlightConfig& config, core::PositionController& position,
                               core::AttitudeController& attitude);

}  // namespace quadfault::plant
