#pragma once
// An independent plant (no Bullet, none of BulletPlant's code): the rigid-body equations of eq 3
// with full rotation (unit quaternion) integrated by classic Runge-Kutta 4, the rotor lag of eq 2
// solved exactly, the rotor curves of eq 34-35 (powers by core's FixedPowerPair kernel) and the payloads'
// mass properties computed here in its own few lines. Cross-checks fly it beside BulletPlant; sweeps
// use it as the fast plant.
#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "quadfault/core/detail/fixed_power.hpp"

#include "quadfault/plant/detail/floor_contact.hpp"
#include "quadfault/plant/detail/rigid_body.hpp"
#include "quadfault/plant/perturbation.hpp"
#include "quadfault/plant/plant_state.hpp"

namespace quadfault::plant {

/// Per physics step of length h, with the rotor command c clamped to the speed limits and held:
///   Omega_i(t) = c_i + (Omega_i(0) - c_i) e^(-t/tau)                         (eq 2, exact)
///   loads at the step's mean speed: F_i = e_i kF Omega^eF, M_i = e_i kM Omega^eM   (eq 34-35)
///   U1 = sum F_i, U2 = (F4 - F2) L, U3 = (F3 - F1) L, U4 = M1 - M2 + M3 - M4      (eq 1)
/// held over the step, then RK4 on the 13 rigid-body states (p, v of the combined centre of mass,
/// q, omega_B; plant/src/rigid_body_rk4.hpp, the four stages fused, in pairs of doubles):
///   p' = v,
///   M v' = R(q) (F_imb_x, F_imb_y, U1)_B - M g e_z - k m_d v_rel .* |v_rel|,  v_rel = v - wind  (eq 3),
///   q' = q (x) (0, omega_B) / 2,
///   J omega_B' = (U2, U3, U4) - c x (0, 0, U1) + sum_i (r_i - c) x F_imb_i - omega_B x J omega_B,
/// the imbalance force turning with its rotor at the exact phase of each RK4 stage.
/// Rotor failures (VehicleCondition::rotor_failures): the command's upper clamp lowered to the
/// rotor's ceiling, the command replaced by a forced speed (stuck; 0 stops it, then it carries no
/// load), the speed set to it at once if so asked, and tau multiplied by the rotor's factor.
/// A payload change keeps the rigid velocity field (as BulletPlant does).
/// Ground (config.ground_enabled): the level floor z = 0 under the vehicle's collision box (half
/// extents L, L, kBodyHalfHeight_m about the body origin, as Bullet's), its corners unilateral
/// contacts with Coulomb friction (mu = 0.25, as Bullet's contact ends up with), resolved by impulses
/// after each free step (detail/floor_contact.hpp): the vehicle rests, slides or tips over an edge
/// as the loads say.
class ReferencePlant {
 public:
  /// Throws std::invalid_argument naming the field when config fails validate().
  ReferencePlant(const PlantConfig& config, const PlantInitialState& initial);

  void step(const core::Vec4& rotor_cmd_rpm) noexcept;
  void step(const core::Vec4& rotor_cmd_rpm, const VehicleCondition& condition) noexcept;

  [[nodiscard]] const PlantState& state() const noexcept { return state_; }

  /// The 13 rigid-body states RK4 integrates: position (0-2, m) and velocity (3-5, m/s) of the
  /// combined centre of mass in the world frame, q_WB = (w, x, y, z) (6-9, unit between steps),
  /// omega_B (10-12, rad/s).
  using BodyState = detail::RigidBodyState;
  /// Mass, combined centre of mass (from the body origin) and inertia about it, body axes.
  struct Mass {
    double mass_kg = 0.0;
    double inv_mass_per_kg = 0.0;  ///< 1 / mass_kg
    core::Vec3 com_B_m = core::Vec3::Zero();
    bool com_offset = false;  ///< com_B_m is not zero
    detail::RigidBodyInertia inertia;
  };

 private:
  void set_mass(const VehicleCondition& condition) noexcept;
  void read_state() noexcept;

  PlantConfig config_;
  core::FixedPowerPair rotor_powers_;  ///< (Omega^eF, Omega^eM) (eq 34-35)
  Eigen::Array2d curve_coeffs_;       ///< (kF, kM) (eq 34-35)
  detail::FloorContact floor_;        ///< the collision box against the floor
  /// Each rotor's lag over a step h: tau, e^(-h/2/tau), e^(-h/tau), tau (1 - e^(-h/tau)) / h (eq 2's
  /// mean over a step).
  struct RotorLag {
    double tau_s[4], decay_half[4], decay[4], mean_gain[4];
    void set(int rotor, double tau, double h) noexcept;
  };
  RotorLag nominal_lag_{};
  BodyState body_{};
  Mass mass_;
  core::Vec4 rotor_speed_rpm_ = core::Vec4::Zero();
  std::array<double, 4> phase_rad_{};               ///< imbalance phase of each rotor
  double phase_per_rpm_ = 0.0;                      ///< rad turned per step at 1 RPM: 2 pi / 60 dt
  std::array<AttachedMass, VehicleCondition::kMaxAttached> payloads_{};
  int payload_count_ = 0;
  PlantState state_;
  bool floor_contact_ = false;                      ///< the floor pushed on the vehicle in the last step
  std::int64_t step_count_ = 0;
};

}  // namespace quadfault::plant
