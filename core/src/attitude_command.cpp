#include <cmath>

#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/core/types.hpp"

namespace quadfault::core {

AttitudeCommand AttitudeCommand::from_attitude(const Eigen::Quaterniond& q_WB_des, double thrust_N,
                                               const Vec3& body_rate_ff_Bd_radps,
                                               const Vec3& angular_accel_ff_Bd_radps2) noexcept {
  AttitudeCommand c;
  c.q_WB_des_ = q_WB_des;
  c.quaternion_given_ = true;
  c.euler_des_rad_ = euler_from_quaternion(q_WB_des);
  c.thrust_N = thrust_N;
  c.body_rate_ff_Bd_radps = body_rate_ff_Bd_radps;
  c.angular_accel_ff_Bd_radps2 = angular_accel_ff_Bd_radps2;
  return c;
}

Eigen::Quaterniond AttitudeCommand::attitude() const noexcept {
  return quaternion_given_ ? q_WB_des_ : quaternion_from_euler(euler_des_rad_);
}

bool AttitudeCommand::all_finite() const noexcept {
  // From finite angles the quaternion is finite and of unit norm; a given one is checked itself.
  const bool rotation_finite = !quaternion_given_ || finite_nonzero(q_WB_des_);
  return rotation_finite && euler_des_rad_.allFinite() &&
         std::isfinite(thrust_N) && body_rate_ff_Bd_radps.allFinite() && angular_accel_ff_Bd_radps2.allFinite();
}

}  // namespace quadfault::core
