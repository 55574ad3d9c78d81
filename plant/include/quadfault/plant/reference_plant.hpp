#pragma once
// An independent plant for cross-checks (issue 3): the rigid-body equations of eq 3 with full
// rotation (unit quaternion), the rotor lag of eq 2 and the rotor inputs of eq 1, integrated by
// fixed-step classic Runge-Kutta 4. It shares no code with Bullet; it takes the same rotor
// commands and vehicle conditions as BulletPlant.
#include <cstdint>

#include <Eigen/Core>

#include "quadfault/plant/mass_properties.hpp"
#include "quadfault/plant/perturbation.hpp"
#include "quadfault/plant/plant_state.hpp"
#include "quadfault/plant/rotor_model.hpp"

namespace quadfault::plant {

/// State x = (p, v, q, omega_B, Omega, phase), p and v of the combined centre of mass, and
///   p' = v,
///   M v' = R(q) (F_imb_x, F_imb_y, U1)_B - M g e_z - k m_d v_rel .* |v_rel|,  v_rel = v - wind  (eq 3),
///   q' = q (x) (0, omega_B) / 2,
///   J omega_B' = (U2, U3, U4) - c x (0, 0, U1) + sum_i (r_i - c) x F_imb_i - omega_B x J omega_B  (eq 3),
///   Omega_i' = (c_i - Omega_i) / tau  (eq 2),  phase_i' = spin_i Omega_i 2 pi / 60,
/// with U1 = sum F_i, U2 = (F4 - F2) L, U3 = (F3 - F1) L, U4 = M1 - M2 + M3 - M4 (eq 1), the rotor
/// command c clamped to the speed limits and held over the step. No ground: it flies in free air.
/// A payload change keeps the rigid velocity field (as BulletPlant does).
class ReferencePlant {
 public:
  /// Throws std::invalid_argument naming the field when config fails validate().
  ReferencePlant(const PlantConfig& config, const PlantInitialState& initial);

  void step(const core::Vec4& rotor_cmd_rpm) noexcept;
  void step(const core::Vec4& rotor_cmd_rpm, const VehicleCondition& condition) noexcept;

  [[nodiscard]] const PlantState& state() const noexcept { return state_; }
  [[nodiscard]] const MassProperties& mass_properties() const noexcept { return mass_; }

  using StateVector = Eigen::Matrix<double, 21, 1>;

 private:
  void set_mass_properties(const VehicleCondition& condition) noexcept;
  [[nodiscard]] StateVector derivative(const StateVector& x, const core::Vec4& cmd_rpm,
                                       const VehicleCondition& condition) const noexcept;
  void read_state() noexcept;

  PlantConfig config_;
  RotorModel rotors_;
  StateVector x_ = StateVector::Zero();
  PlantState state_;
  MassProperties mass_;
  Mat3 inertia_inv_B_ = Mat3::Identity();
  VehicleCondition payloads_;
  VehicleCondition nominal_;
  std::int64_t step_count_ = 0;
};

}  // namespace quadfault::plant
