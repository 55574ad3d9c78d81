#pragma once
// Value types that cross the boundary between the loops of the paper's cascade (Fig 3).
#include <Eigen/Core>

namespace quadfault::core {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;

/// The trajectory reference y_r(t) and its derivatives (eq 13-16), world frame, Z up.
struct Reference {
  Vec3 pos_m = Vec3::Zero();        ///< y_r
  Vec3 vel_mps = Vec3::Zero();      ///< y_r'
  Vec3 acc_mps2 = Vec3::Zero();     ///< y_r''
  Vec3 jerk_mps3 = Vec3::Zero();    ///< y_r''' (for flatness feed-forward; eq 13-22 do not use it)
  Vec3 snap_mps4 = Vec3::Zero();    ///< y_r'''' (for flatness feed-forward)
  double yaw_rad = 0.0;             ///< desired heading psi_d
  double yaw_rate_radps = 0.0;      ///< psi_d'
  /// Per axis, 1 closes the PI position loop of eq 15; 0 opens it for speed control (Fig 8):
  /// then alpha1 = y_r' and alpha1' = y_r'' on that axis, and z1 is not integrated.
  Vec3 position_loop = Vec3::Ones();
};

/// What the ground station knows of the vehicle (motion capture), world frame.
struct PositionMeasurement {
  Vec3 pos_m = Vec3::Zero();        ///< x1 (eq 5)
  Vec3 vel_mps = Vec3::Zero();      ///< x2 (eq 5)
  Vec3 euler_rad = Vec3::Zero();    ///< (phi, theta, psi), ZYX
};

/// Output of the trajectory controller: u = (phi_d, theta_d, U1) of eq 11, plus psi_d.
struct AttitudeCommand {
  double roll_rad = 0.0;            ///< phi_d
  double pitch_rad = 0.0;           ///< theta_d
  double yaw_rad = 0.0;             ///< psi_d
  double thrust_N = 0.0;            ///< U1, total thrust
};

/// What the on-board attitude controller knows (IMU / attitude estimate).
struct AttitudeMeasurement {
  Vec3 euler_rad = Vec3::Zero();       ///< q = (phi, theta, psi)
  Vec3 euler_rate_radps = Vec3::Zero();///< q'
};

/// Rotor speed commands Omega_id (eq 25), RPM, rotor order of eq 1.
struct RotorSpeedCommand {
  Vec4 speed_rpm = Vec4::Zero();
};

}  // namespace quadfault::core
