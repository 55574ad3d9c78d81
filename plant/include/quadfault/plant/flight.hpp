#pragma once
// One closed-loop flight: the Bullet plant wrapping the paper's controller at the paper's rates
// (section 5.3.1). A flight is a pure function of its FlightModel (including the seed): the model
// is immutable, and each fly() makes the flight's own data from it (perturbation instances, random
// streams, link buffer, motion-capture history, trace), so one model can be flown any number of
// times, on any number of threads at once.
#include <cstdint>
#include <memory>
#include <string_view>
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
  /// Whether the loop at loop_hz (physics_hz or one of the rates above) ticks in [from_s, to_s):
  /// at a time t = k / physics_hz, k a multiple of physics_hz / loop_hz, computed as the flight
  /// loop computes its t. Rates as validate() accepts them.
  [[nodiscard]] bool ticks_within(double loop_hz, double from_s, double to_s) const noexcept;
};

struct InitialState {
  core::Vec3 pos_W_m = core::Vec3(0.0, 0.0, 1.0);  ///< centre of mass, world frame (Z up)
  double yaw_rad = 0.0;
  /// true: start resting on the ground (pos_W_m.z replaced by kBodyHalfHeight_m) with rotors at
  /// minimum speed and a zero-thrust command; false: start in hover trim (rotors at the speed that
  /// carries m g, the vehicle holding a level m g command as if it had been hovering).
  bool on_ground = false;
};

struct SensorParams {
  double mocap_pos_noise_std_m = 0.0;     ///< Gaussian noise on motion-capture position
  double mocap_att_noise_std_rad = 0.0;   ///< Gaussian noise on motion-capture attitude
  /// Samples in the ground station's least-squares velocity estimate (2 = backward difference,
  /// 3 = central difference); see MotionCapture.
  int velocity_window_samples = 3;
  /// First-order lag of the on-board rotor-speed telemetry (RotorTelemetry), s; 0 = the actual
  /// speeds. Default 5 ms (our choice: a few commutation periods of an ESC's speed estimate plus
  /// its report, a quarter of the rotors' own 17 ms lag of eq 2).
  double rotor_telemetry_time_constant_s = 0.005;
  void validate() const;
};

/// Which plant flies: Bullet (the simulation) or the independent RK4 reference (cross-checks and
/// fast sweeps: about a quarter of Bullet's cost per flight).
enum class PlantKind { bullet, reference };

[[nodiscard]] std::string_view to_string(PlantKind kind) noexcept;

/// When a flight counts as diverged (FlightOutcome::diverged); also on a non-finite state, or a
/// flipped attitude (body Z axis pointing down) that never reaches the ground (see CrashLimits).
struct DivergenceLimits {
  double max_distance_m = 1000.0;   ///< |pos| beyond this is absurd
  double max_speed_mps = 100.0;     ///< |vel| beyond this is absurd
  void validate() const;
};

/// When a ground contact ends the flight as FlightOutcome::crashed: the vehicle touches the ground
/// while descending faster than impact_speed_mps (vertical speed of the body origin at the start
/// of the contact step), or touches it at any speed after flipping over (body Z axis down).
/// A slower touch (a start on the ground, a landing) is not a crash. Without a ground
/// (ground_enabled false) a flip is a divergence at once.
struct CrashLimits {
  /// 1 m/s: a skid landing gear absorbs a touch-down at about 0.5-1 m/s; faster is a hard impact.
  double impact_speed_mps = 1.0;
  void validate() const;
};

/// What a flight is: the configuration and the faults (as factories of their perturbations).
struct FlightModel {
  core::VehicleParams vehicle;            ///< the true vehicle (the controller has its own nominal copy)
  core::RotorCurve rotor;                 ///< eq 34-35
  LoopRates rates;
  SensorParams sensors;
  InitialState initial;
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  /// At most this many physics steps per flight (validate()): 200 s at physics_hz 1e5, 600 s at 33 kHz.
  static constexpr long kMaxPhysicsSteps = 20'000'000;
  static constexpr int kDefaultTraceDecimation = 20;
  /// At most this many trace samples per flight (validate()): the trace is held in memory and
  /// written whole. The longest flight at the default decimation fits.
  static constexpr long kMaxTraceSamples = kMaxPhysicsSteps / kDefaultTraceDecimation + 1;
  /// Record one sample every N physics steps. 20: 50 Hz at the default physics_hz, the rate of the
  /// ground-station loop (every command the position controller sends is in the trace), and a
  /// 20 s flight's trace is 1001 samples of 224 B (219 KiB).
  int trace_decimation = kDefaultTraceDecimation;
  bool ground_enabled = true;             ///< the ground at z = 0 (both plants; see PlantConfig)
  PlantKind plant = PlantKind::bullet;    ///< which plant flies (the reference: the fast sweep plant)
  DivergenceLimits divergence;
  CrashLimits crash;
  std::shared_ptr<const core::ReferenceTrajectory> reference;
  /// The faults, by the interface they act through; each flight makes its own instances, in this
  /// order (the order in which they draw from the flight's random streams).
  std::vector<PerturbationFactory<VehiclePerturbation>> vehicle_faults;
  std::vector<PerturbationFactory<LinkPerturbation>> link_faults;
  std::vector<PerturbationFactory<SensorPerturbation>> sensor_faults;
  /// Throws std::invalid_argument naming the field and value.
  void validate() const;
};

/// Flies the model with the given controllers (reset at the start). Never throws for a diverging
/// flight: the outcome says so. Throws std::invalid_argument for an invalid model.
///
/// The loop (details in flight.cpp): motion capture samples the true pose at mocap_hz (noise, then
/// SensorPerturbations) and the ground station estimates velocity from those samples (least-squares
/// slope, MotionCapture); the position controller runs at position_hz on that estimate; its command
/// crosses a FIFO link (CommandLink) with delay link_delay_s + sum of extra_delay_s; the on-board
/// attitude controller runs at attitude_hz on the TRUE attitude (an ideal AHRS), the gyro and the
/// accelerometer (the plant's body rates and specific force) and the rotor telemetry
/// (RotorTelemetry), each after every SensorPerturbation's perturb_onboard, and the Euler rates the
/// gyro implies.
/// A flight in the air starts in hover trim; one on the ground starts idle. The trace records the
/// body origin (the vehicle's own centre of mass, which motion capture tracks) and, as
/// dist_true_W_mps2, w of eq 18 over the last physics step before each sample.
[[nodiscard]] FlightResult fly(const FlightModel& model, core::PositionController& position,
                               core::AttitudeController& attitude);

}  // namespace quadfault::plant
