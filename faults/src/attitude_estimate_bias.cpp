#include "quadfault/faults/attitude_estimate_bias.hpp"

#include <limits>

#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/faults/detail/field_checks.hpp"

namespace quadfault::faults {

void AttitudeEstimateBiasParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_documented_fields(*this);
}

namespace {
/// The unit quaternion of rotation vector e (angle |e| about e / |e|; the identity for e = 0).
Eigen::Quaterniond rotation_of(const core::Vec3& e) {
  const double angle_rad = e.norm();
  if (angle_rad == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, e / angle_rad));
}
}  // namespace

AttitudeEstimateBias::AttitudeEstimateBias(const AttitudeEstimateBiasParams& params)
    : params_(params), error_W_(rotation_of(params.error_W_rad)) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void AttitudeEstimateBias::perturb_onboard(double t_s, std::mt19937_64& /*rng*/,
                                           core::AttitudeMeasurement& meas) noexcept {
  if (!params_.schedule.active(t_s)) return;
  meas.q_WB = (error_W_ * meas.q_WB).normalized();
  meas.euler_rad = core::euler_from_quaternion(meas.q_WB);
}

}  // namespace quadfault::faults
