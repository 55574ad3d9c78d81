#pragma once
// The contract between the plant and the fault library: what a fault may change, and when.
// The plant calls these every physics step (vehicle) or per packet/sample (link, sensors); an
// implementation must not allocate and must not throw. Randomness comes only from the generator the
// plant passes in, seeded from the flight's seed, so a flight is a pure function of its model.
// A perturbation may keep state (filters); each flight makes its own from a PerturbationFactory.
#include <array>
#include <functional>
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
  /// Whether the packet sent at send_time_s is lost.
  virtual bool lost(double /*send_time_s*/, std::mt19937_64& /*rng*/) noexcept { return false; }
};

/// Measurement errors of motion capture (position, attitude) before the ground station sees them.
class SensorPerturbation {
 public:
  virtual ~SensorPerturbation() = default;
  virtual void perturb(double t_s, std::mt19937_64& rng, core::Vec3& pos_m,
                       core::Vec3& euler_rad) noexcept = 0;
};

/// How a fault makes a fresh perturbation for one flight. fly() calls it once per flight, possibly
/// on several threads at once: it must not change what it captures.
template <class Perturbation>
using PerturbationFactory = std::function<std::unique_ptr<Perturbation>()>;

}  // namespace quadfault::plant
