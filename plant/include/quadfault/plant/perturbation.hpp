#pragma once
// The contract between the plant and the fault library: what a fault may change, and when.
// The plant calls these every physics step (vehicle) or per packet/sample (link, sensors); an
// implementation must not allocate and must not throw. Randomness comes only from the generator the
// plant passes in, seeded from the flight's seed, so a flight is a pure function of its model.
// A perturbation may keep state (filters); each flight makes its own from a PerturbationFactory.
#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <random>

#include "quadfault/core/types.hpp"

namespace quadfault::plant {

/// A payload rigidly attached to the vehicle (point mass).
struct AttachedMass {
  double mass_kg = 0.0;
  core::Vec3 offset_B_m = core::Vec3::Zero();  ///< position relative to the nominal centre of mass, body frame
};

/// What faults change in the vehicle and its air; reset to nominal before every physics step,
/// then every perturbation adds to it.
struct VehicleCondition {
  static constexpr int kMaxAttached = 4;
  std::array<AttachedMass, kMaxAttached> attached{};  ///< payloads currently on board
  int attached_count = 0;
  std::array<double, 4> rotor_efficiency{1.0, 1.0, 1.0, 1.0};   ///< multiplies thrust and drag torque of rotor i
  std::array<double, 4> rotor_imbalance_N{0.0, 0.0, 0.0, 0.0};  ///< amplitude of an in-plane force turning at rotor i's speed
  double drag_multiplier = 1.0;                                  ///< multiplies the quadratic drag k (the fan study's board)
  core::Vec3 wind_W_mps = core::Vec3::Zero();                    ///< air velocity at the vehicle, world frame
  /// Rotor failures (PX4's `failure motor off|stuck|slow`, battery sag). Read by the plants only when
  /// rotor_failures is set, so a flight without them runs exactly the nominal arithmetic.
  bool rotor_failures = false;
  /// Upper speed limit of rotor i (RPM): its command is clamped to min(max_speed_rpm, this).
  std::array<double, 4> rotor_max_speed_rpm{kNoLimit, kNoLimit, kNoLimit, kNoLimit};
  /// Multiplies the time constant tau of rotor i's lag (eq 2): > 1 is a slow motor or ESC.
  std::array<double, 4> rotor_lag_factor{1.0, 1.0, 1.0, 1.0};
  /// The speed (RPM, >= 0) rotor i is driven to instead of its command, through its lag; NaN: none.
  /// 0 is a stopped rotor (below the 1 RPM floor of a running one), another value a stuck one.
  std::array<double, 4> rotor_forced_speed_rpm{kNone, kNone, kNone, kNone};
  /// Rotor i's speed jumps to its forced speed at once instead of through the lag (a blade lost).
  std::array<bool, 4> rotor_forced_at_once{false, false, false, false};

  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

  /// Adds a payload; returns false (and ignores it) if kMaxAttached are already on board.
  bool attach(const AttachedMass& m) noexcept {
    if (attached_count >= kMaxAttached) return false;
    attached[static_cast<std::size_t>(attached_count++)] = m;
    return true;
  }
};

/// Where the vehicle is, for perturbations that depend on it (fan field, turbulence).
struct PerturbationContext {
  double t_s = 0.0;
  double dt_s = 0.0;
  core::Vec3 pos_W_m = core::Vec3::Zero();
  core::Vec3 vel_W_mps = core::Vec3::Zero();
  core::Vec4 rotor_speed_rpm = core::Vec4::Zero();  ///< the rotors' actual speeds (eq 2) at t_s
};

/// A change of the vehicle or its air (payload, rotor damage, wind, board).
class VehiclePerturbation {
 public:
  virtual ~VehiclePerturbation() = default;
  /// Adds this perturbation's effect at ctx.t_s to condition.
  virtual void apply(const PerturbationContext& ctx, std::mt19937_64& rng,
                     VehicleCondition& condition) noexcept = 0;
};

/// A change of the radio link from ground station to vehicle (section 5.3.1).
class LinkPerturbation {
 public:
  virtual ~LinkPerturbation() = default;
  /// Extra transport delay (s, >= 0) for the packet sent at send_time_s, added to the nominal delay.
  virtual double extra_delay_s(double send_time_s, std::mt19937_64& rng) noexcept = 0;
  /// The largest extra_delay_s returns (s): the link's buffer is sized from it, so that no packet
  /// waits for room. One that returns more may fill the buffer; a packet sent then is dropped, and
  /// the flight's message counts them.
  [[nodiscard]] virtual double max_extra_delay_s() const noexcept { return 0.0; }
  /// Whether the packet sent at send_time_s is lost.
  virtual bool lost(double /*send_time_s*/, std::mt19937_64& /*rng*/) noexcept { return false; }
  /// Changes the packet sent at send_time_s on its way (a corrupted field); most links leave it.
  virtual void corrupt(double /*send_time_s*/, std::mt19937_64& /*rng*/, core::AttitudeCommand& /*command*/) noexcept {}
};

/// Measurement errors: of motion capture (position, attitude) before the ground station sees them,
/// and of the on-board measurement before the attitude controller sees it.
class SensorPerturbation {
 public:
  virtual ~SensorPerturbation() = default;
  /// Per motion-capture sample (world frame), from the flight's sensors stream. Default: no error.
  virtual void perturb(double /*t_s*/, std::mt19937_64& /*rng*/, core::Vec3& /*pos_W_m*/,
                       core::Vec3& /*euler_rad*/) noexcept {}
  /// Whether the sample due at t_s never reaches the ground station (a dropout); asked before
  /// anything is measured.
  virtual bool drops_sample(double /*t_s*/) noexcept { return false; }
  /// Per attitude-controller step, from the flight's own on-board stream: what the on-board
  /// controller reads, the gyro (body rates, rad/s) and accelerometer (specific force, m/s^2), both
  /// body frame, the attitude estimate (q_WB and euler_rad: a perturbation that changes one changes
  /// both, one rotation) and the rotor telemetry with its age. euler_rate_radps is set after every
  /// perturbation, from the perturbed attitude and gyro. Default: no error.
  virtual void perturb_onboard(double /*t_s*/, std::mt19937_64& /*rng*/,
                               core::AttitudeMeasurement& /*meas*/) noexcept {}
};

/// How a fault makes a fresh perturbation for one flight. fly() calls it once per flight, possibly
/// on several threads at once: it must not change what it captures.
template <class Perturbation>
using PerturbationFactory = std::function<std::unique_ptr<Perturbation>()>;

}  // namespace quadfault::plant
