#pragma once
// Value types that cross the boundary between the loops of the paper's cascade (Fig 3).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace quadfault::core {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;

/// The trajectory reference y_r(t) and its derivatives (eq 13-16), world frame, Z up.
struct Reference {
  Vec3 pos_W_m = Vec3::Zero();      ///< y_r
  Vec3 vel_W_mps = Vec3::Zero();    ///< y_r'
  Vec3 acc_W_mps2 = Vec3::Zero();   ///< y_r''
  Vec3 jerk_W_mps3 = Vec3::Zero();  ///< y_r''' (for flatness feed-forward; eq 13-22 do not use it)
  Vec3 snap_W_mps4 = Vec3::Zero();  ///< y_r'''' (for flatness feed-forward)
  double yaw_rad = 0.0;             ///< desired heading psi_d
  double yaw_rate_radps = 0.0;      ///< psi_d'
  /// Per axis, 1 closes the PI position loop of eq 15; 0 opens it for speed control (Fig 8):
  /// then alpha1 = y_r' and alpha1' = y_r'' on that axis, and z1 is not integrated.
  Vec3 position_loop = Vec3::Ones();
};

/// What the ground station knows of the vehicle (motion capture), world frame.
struct PositionMeasurement {
  Vec3 pos_W_m = Vec3::Zero();      ///< x1 (eq 5)
  Vec3 vel_W_mps = Vec3::Zero();    ///< x2 (eq 5)
  Vec3 euler_rad = Vec3::Zero();    ///< (phi, theta, psi), ZYX
};

/// Output of the trajectory controller (over the radio link), input of the on-board loop: the
/// desired attitude R_WB_des (body to world), the collective thrust and optional feed-forward.
/// The attitude is held in two forms that always describe the same rotation: a unit quaternion
/// and its ZYX Euler angles (phi_d, theta_d, psi_d). from_euler() keeps the Euler angles a law
/// computed exactly as given (eq 11's u with psi_d; the paper's attitude law of eq 23 works on
/// them) and makes the quaternion from them when attitude() asks (a law on the angles never pays
/// for it); from_attitude() keeps the quaternion as given and computes the angles. Default: level,
/// heading 0, no thrust, no feed-forward.
struct AttitudeCommand {
  /// Inline: the position laws make one every step, and a call would spill the step's registers.
  [[nodiscard]] static AttitudeCommand from_euler(const Vec3& euler_des_rad, double thrust_N) noexcept {
    AttitudeCommand c;
    c.euler_des_rad_ = euler_des_rad;
    c.thrust_N = thrust_N;
    return c;
  }
  /// body_rate_ff / angular_accel_ff: Omega_d and Omega_d' (see the members), zero when unknown.
  [[nodiscard]] static AttitudeCommand from_attitude(const Eigen::Quaterniond& q_WB_des, double thrust_N,
                                                     const Vec3& body_rate_ff_Bd_radps = Vec3::Zero(),
                                                     const Vec3& angular_accel_ff_Bd_radps2 = Vec3::Zero()) noexcept;

  /// R_WB_des as a unit quaternion (from_attitude: as given; from_euler: made from the angles,
  /// quaternion_from_euler of attitude_kinematics.hpp, on each call).
  [[nodiscard]] Eigen::Quaterniond attitude() const noexcept;
  /// R_WB_des as ZYX Euler angles (phi_d, theta_d, psi_d), rad (from_euler: as given).
  [[nodiscard]] const Vec3& euler_rad() const noexcept { return euler_des_rad_; }
  /// Every number finite (a non-finite command is rejected by the attitude loops).
  [[nodiscard]] bool all_finite() const noexcept;

  // The rotation in the form the command was made in; euler_des_rad_ always holds the angles
  // (from_attitude computes them once), q_WB_des_ only a given quaternion.
 private:
  Eigen::Quaterniond q_WB_des_ = Eigen::Quaterniond::Identity();  ///< from_attitude: as given
  Vec3 euler_des_rad_ = Vec3::Zero();
  bool quaternion_given_ = false;  ///< from_attitude made it: q_WB_des_ holds the rotation

 public:
  double thrust_N = 0.0;  ///< U1 of eq 11: collective thrust along the body Z axis, N
  /// Omega_d: the desired body rates, rad/s, in the desired body frame Bd (R_WB_des' = R_WB_des
  /// [Omega_d]x, Lee et al. 2010 eq 20); a law tracking them at attitude R_WB uses
  /// R_WB^T R_WB_des Omega_d (Lee eq 22).
  Vec3 body_rate_ff_Bd_radps = Vec3::Zero();
  /// Omega_d': its time derivative, rad/s^2, same frame.
  Vec3 angular_accel_ff_Bd_radps2 = Vec3::Zero();
};

/// What the on-board attitude controller knows, all sampled at its step (attitude_hz):
/// the attitude estimate in both forms, the IMU (gyro, accelerometer) and the rotor telemetry.
struct AttitudeMeasurement {
  Vec3 euler_rad = Vec3::Zero();        ///< q = (phi, theta, psi), ZYX, rad
  /// q' = W(phi, theta) gyro (attitude_kinematics.hpp), rad/s: the Euler rates the gyro implies.
  Vec3 euler_rate_radps = Vec3::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< the same attitude, body to world
  Vec3 gyro_B_radps = Vec3::Zero();     ///< body angular rates, body frame, rad/s (noise and bias included)
  /// Specific force (accelerometer) at the body origin, body frame, m/s^2: acceleration minus
  /// gravity, so +g along body Z in hover and 0 in free fall.
  Vec3 specific_force_B_mps2 = Vec3::Zero();
  /// Measured rotor speeds (ESC telemetry), RPM, eq 1 order: the rotors' actual speeds behind
  /// the telemetry's own first-order lag (plant::SensorParams::rotor_telemetry_time_constant_s).
  Vec4 rotor_speed_rpm = Vec4::Zero();
  /// Age of rotor_speed_rpm (s): 0 while the telemetry reports every physics step; in a telemetry
  /// dropout (faults' rotor_telemetry_dropout) the time since the report it still holds: stale.
  double rotor_speed_age_s = 0.0;
};

/// Rotor speed commands Omega_id (eq 25), RPM, rotor order of eq 1.
struct RotorSpeedCommand {
  Vec4 speed_rpm = Vec4::Zero();
};

}  // namespace quadfault::core
