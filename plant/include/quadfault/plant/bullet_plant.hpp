#pragma once
// The simulated quadrotor: one btRigidBody in a btDiscreteDynamicsWorld (issue 3), driven by four
// rotors with the first-order lag of eq 2, the static curves of eq 34-35 at the arm points of eq 1,
// and quadratic drag against the local air (eq 3).
#include <cstdint>
#include <memory>

#include "quadfault/plant/mass_properties.hpp"
#include "quadfault/plant/perturbation.hpp"
#include "quadfault/plant/plant_state.hpp"
#include "quadfault/plant/rotor_model.hpp"

namespace quadfault::plant {

/// Physics per step (fixed dt_s, no allocation, never throws):
/// - rotor lag (eq 2), exact for a command held over the step: Omega+ = c + (Omega - c) e^(-dt/tau),
///   c = command clamped to [1, 8000] RPM; the loads use the mean speed over the step,
///   c + (Omega - c) (tau/dt)(1 - e^(-dt/tau));
/// - thrust F_i (eq 34) along +Z_B at rotor i's hub (eq 1 layout, rotor_position_B_m), times the
///   rotor's efficiency; drag torque M_i (eq 35) about Z_B with the signs of U4 = M1-M2+M3-M4;
///   an optional imbalance force of the condition's amplitude in the rotor plane, turning with the rotor;
/// - rotor failures (VehicleCondition::rotor_failures): a lowered speed ceiling clamps the command,
///   a forced speed replaces it (stuck rotor; 0 for a stopped one, at once or through the lag), and
///   the lag's time constant is tau times the rotor's factor;
/// - drag -k m_d v_rel |v_rel| per axis at the centre of mass, v_rel = v - wind, m_d the condition's
///   drag multiplier; gravity from the world.
///
/// Payloads (VehicleCondition::attached) are handled by giving the one body new mass properties,
/// re-centred: the body's Bullet frame is the combined centre of mass on the principal axes of the
/// combined inertia, and the collision box is held in place on the vehicle by a compound shape
/// (used only while the centre of mass is displaced: it costs ~20 % more per step than the box).
/// Chosen over a second body on a fixed constraint because a constraint is solved iteratively
/// (soft, so the payload would wobble), costs solver time every step, and a second body doubles the
/// work of a world sized for one. When the payloads change, the rigid velocity field is kept (the
/// body origin's velocity and the angular velocity are unchanged: a payload picked up moves with
/// the vehicle at once), which is what the reference plant does too.
class BulletPlant {
 public:
  /// Throws std::invalid_argument naming the field when config fails validate().
  BulletPlant(const PlantConfig& config, const PlantInitialState& initial);
  ~BulletPlant();
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;

  /// One physics step of the nominal vehicle (no perturbation).
  void step(const core::Vec4& rotor_cmd_rpm) noexcept;
  /// One physics step with the vehicle and air of condition.
  void step(const core::Vec4& rotor_cmd_rpm, const VehicleCondition& condition) noexcept;

  [[nodiscard]] const PlantState& state() const noexcept { return state_; }
  [[nodiscard]] const MassProperties& mass_properties() const noexcept { return mass_; }
  /// Bullet's activation state of the vehicle body (DISABLE_DEACTIVATION = 4 when set up right).
  [[nodiscard]] int activation_state() const noexcept;
  /// Whether Bullet simulates the vehicle body (false would mean it went to sleep).
  [[nodiscard]] bool body_active() const noexcept;

 private:
  struct World;
  void set_mass_properties(const VehicleCondition& condition) noexcept;
  void read_state() noexcept;
  /// Eq 2 for rotors with failures (VehicleCondition's rotor fields); returns the mean speeds.
  core::Vec4 failed_rotors_lag(const core::Vec4& rotor_cmd_rpm, const VehicleCondition& condition) noexcept;
  /// A contact point of the body with the ground that the solver pushed on in the last step, or
  /// that penetrates.
  [[nodiscard]] bool touches_ground() const noexcept;

  PlantConfig config_;
  RotorModel rotors_;
  std::unique_ptr<World> world_;
  PlantState state_;
  MassProperties mass_;
  Mat3 R_BP_ = Mat3::Identity();          ///< principal axes of the combined inertia, in body axes
  bool recentred_ = false;                 ///< Bullet's frame differs from the body frame (payload on board)
  VehicleCondition payloads_;              ///< the payloads mass_ was computed for
  VehicleCondition nominal_;               ///< the condition step(cmd) uses
  core::Vec4 imbalance_phase_rad_ = core::Vec4::Zero();
  std::int64_t step_count_ = 0;            ///< time is step_count_ * dt_s (no drift from summing)
  double lag_decay_ = 0.0;                 ///< e^(-dt/tau)
  double lag_mean_ = 0.0;                  ///< (tau/dt)(1 - e^(-dt/tau))
};

}  // namespace quadfault::plant
