#pragma once
// What both plants (Bullet and the independent RK4 reference) share: their parameters, their
// initial state and the state they report after each step.
#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/core/vehicle_params.hpp"
#include "quadfault/plant/attitude_kinematics.hpp"

namespace quadfault::plant {

struct PlantConfig {
  core::VehicleParams vehicle;            ///< the true vehicle (Table 1)
  core::RotorCurve rotor;                 ///< eq 34-35 and the speed limits
  double dt_s = 0.001;                    ///< fixed physics step (s)
  double rotor_time_constant_s = 0.017;   ///< tau of the first-order rotor lag, eq 2 (model.md reading)
  bool ground_enabled = true;             ///< the ground at z = 0 (Bullet: a finite static box; reference: a level floor)
  /// Throws std::invalid_argument (core::InvalidParameter) naming the field and value.
  void validate() const;
};

struct PlantInitialState {
  core::Vec3 pos_W_m = core::Vec3(0.0, 0.0, 1.0);   ///< body origin (the vehicle's own CoM), world
  core::Vec3 vel_W_mps = core::Vec3::Zero();
  double yaw_rad = 0.0;                              ///< level attitude with this heading
  core::Vec4 rotor_speed_rpm = core::Vec4::Constant(1.0);
};

/// The state after a step. Position and velocity are those of the body origin, i.e. the vehicle's
/// own centre of mass, the point motion capture tracks; with a payload on board the combined centre
/// of mass sits at pos_W_m + R_WB * MassProperties::com_B_m.
struct PlantState {
  double t_s = 0.0;
  core::Vec3 pos_W_m = core::Vec3::Zero();
  core::Vec3 vel_W_mps = core::Vec3::Zero();
  Mat3 R_WB = Mat3::Identity();                      ///< body to world
  core::Vec3 omega_B_radps = core::Vec3::Zero();     ///< body angular velocity, body frame
  core::Vec4 rotor_speed_rpm = core::Vec4::Zero();   ///< actual speeds after the lag (eq 2)
  /// The ground held the vehicle in this step (Bullet: the solver applied an impulse at a contact
  /// of the body box with the ground box, or the boxes overlap; reference: its floor pushed on a
  /// corner of the same box, or lifted one out of it).
  bool ground_contact = false;
  /// What an accelerometer at the body origin reads, body frame (m/s^2): the specific force
  /// (acceleration minus gravity) over the last step, as an IMU's delta-velocity gives it, in the
  /// mid-step body frame (the mean of the two rotations, second-order accurate),
  ///   ((R_WB(t - dt) + R_WB(t)) / 2)^T ((v_W(t) - v_W(t - dt)) / dt + g e_z),
  /// so +g along body Z at rest or in hover and 0 in free fall; before the first step the
  /// at-rest value R_WB^T g e_z. Each plant computes it from its own state.
  core::Vec3 specific_force_B_mps2 = core::Vec3::Zero();
};

/// Half height of the vehicle's collision box (landing gear): resting on the ground, the body
/// origin sits this high above z = 0.
inline constexpr double kBodyHalfHeight_m = 0.05;

}  // namespace quadfault::plant
