#pragma once
// Geometric tracking control on SE(3): T. Lee, M. Leok, N. H. McClamroch, "Geometric tracking
// control of a quadrotor UAV on SE(3)", IEEE CDC 2010 (equation numbers below are that paper's),
// in the form of RotorPy's SE3Control (rotorpy/controllers/quadrotor_control.py): gains per unit
// inertia, world Z up (Lee's e3 points down; here F points up, so +g e3).
// Split as the vehicle flies it: Se3Position at the ground station, Se3Attitude on board.
//  (11)-(12)  e_x = x - x_d, e_v = v - v_d
//  (15)       F_d = m (-K_x e_x - K_v e_v + g e3 + x_d'')          (the ground station)
//  (16)-(17)  f = F_d . R e3  (on board, with the measured R and the commanded b3d)
//  (18)-(19)  b3d = F_d / |F_d|; b2d = b3d x b1c / |b3d x b1c|, b1c = (cos psi, sin psi, 0);
//             b1d = b2d x b3d; R_d = [b1d b2d b3d]
//  (20)       Omega_d, Omega_d' from x_d''' and x_d'''' by differential flatness (below)
//  (21)-(22)  e_R = 1/2 (R_d^T R - R^T R_d)^vee,  e_Omega = Omega - R^T R_d Omega_d
//  (16)       M = J (-k_R e_R - k_Omega e_Omega) + Omega x J Omega
//                 - J (Omega^ R^T R_d Omega_d - R^T R_d Omega_d')
// Omega_d from the reference only (differential flatness, Mellinger and Kumar 2011 section III,
// exact for the b1c construction of (19)): with a_d = F_d / m, b3d' = (j - (b3d.j) b3d) / |a_d|
// (j = x_d'''), p = -b2d . b3d', q = b1d . b3d', and r from differentiating b2d . b1c = 0; Omega_d'
// the same way from the snap with zero yaw acceleration. The feedback terms of F_d are not
// differentiated (the common simplification; they vanish on a tracked trajectory).
#include <Eigen/Geometry>

#include "quadfault/core/types.hpp"

namespace quadfault::core::baselines {

/// RotorPy's gains for its 0.5 kg Hummingbird; k_R, k_Omega multiply J (the linearised attitude
/// loop theta'' = -k_R theta - k_Omega theta' has omega_n = sqrt(544) = 23.3 rad/s, zeta = 1.0).
struct Se3Gains {
  Vec3 kx_per_s2 = Vec3(6.5, 6.5, 15.0);   ///< K_x / m
  Vec3 kv_per_s = Vec3(4.0, 4.0, 9.0);     ///< K_v / m
  double kr_per_s2 = 544.0;                ///< k_R / J
  double komega_per_s = 46.64;             ///< k_Omega / J
  /// Throws InvalidParameter (owner "se3") when a gain is not positive and finite.
  void validate() const;
};

struct Se3PositionInput {
  Vec3 pos_W_m = Vec3::Zero();
  Vec3 vel_W_mps = Vec3::Zero();
  Vec3 pos_d_W_m = Vec3::Zero();
  Vec3 vel_d_W_mps = Vec3::Zero();
  Vec3 acc_d_W_mps2 = Vec3::Zero();
  Vec3 jerk_d_W_mps3 = Vec3::Zero();
  Vec3 snap_d_W_mps4 = Vec3::Zero();
  double yaw_d_rad = 0.0;
  double yaw_rate_d_radps = 0.0;
};

struct Se3PositionOutput {
  Eigen::Quaterniond q_d_WB = Eigen::Quaterniond::Identity();  ///< R_d of (18)-(19)
  double thrust_N = 0.0;                                       ///< |F_d| of (15)
  Vec3 omega_d_Bd_radps = Vec3::Zero();                        ///< Omega_d of (20), in the desired body frame
  Vec3 omega_dot_d_Bd_radps2 = Vec3::Zero();                   ///< Omega_d' of (20), in the desired body frame
};

/// Ground-station part: (11)-(15), (18)-(20).
class Se3Position {
 public:
  Se3Position(const Se3Gains& gains, double mass_kg, double gravity_mps2);
  /// False (out untouched) on a non-finite input or when F_d vanishes (no thrust direction).
  [[nodiscard]] bool update(const Se3PositionInput& in, Se3PositionOutput& out) const noexcept;

 private:
  Se3Gains g_;
  double mass_kg_;
  double gravity_mps2_;
};

struct Se3AttitudeInput {
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Vec3 gyro_B_radps = Vec3::Zero();
  Eigen::Quaterniond q_d_WB = Eigen::Quaterniond::Identity();
  double thrust_N = 0.0;                         ///< |F_d|
  Vec3 omega_d_Bd_radps = Vec3::Zero();         ///< Omega_d, in the desired body frame
  Vec3 omega_dot_d_Bd_radps2 = Vec3::Zero();    ///< Omega_d', in the desired body frame
};

struct Se3AttitudeOutput {
  double thrust_N = 0.0;                ///< f of (17): |F_d| (b3d . R e3)
  Vec3 torque_B_Nm = Vec3::Zero();      ///< M of (16)
  Vec3 e_R_B_rad = Vec3::Zero();        ///< (21), in B: sin(error angle) times its axis (rad when small)
  Vec3 e_Omega_B_radps = Vec3::Zero();  ///< (22), in B
};

/// On-board part: (16)-(17), (21)-(22).
class Se3Attitude {
 public:
  Se3Attitude(const Se3Gains& gains, const Vec3& inertia_kgm2);
  [[nodiscard]] bool update(const Se3AttitudeInput& in, Se3AttitudeOutput& out) const noexcept;

 private:
  Se3Gains g_;
  Vec3 inertia_kgm2_;
};

}  // namespace quadfault::core::baselines
