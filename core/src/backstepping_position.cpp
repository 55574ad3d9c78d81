#include "quadfault/core/backstepping_position.hpp"

#include <algorithm>
#include <utility>

#include "quadfault/core/detail/every_finite.hpp"
#include "quadfault/core/detail/fast_trig.hpp"
#include "quadfault/core/validation.hpp"

namespace quadfault::core {

namespace {
// Below this cos(phi) cos(theta) (about 78 deg of tilt) eq 9's inversion is meaningless; the
// controller keeps commanding as if the tilt were this large instead of dividing by ~0.
constexpr double kMinCosTilt = 0.2;
}  // namespace

void BacksteppingParams::validate() const {
  require_fields("BacksteppingParams", *this);
  limits.validate();
}

BacksteppingPositionController::BacksteppingPositionController(std::string name,
                                                               const VehicleParams& nominal,
                                                               const BacksteppingParams& params)
    : name_(std::move(name)),
      nominal_((nominal.validate(), nominal)),
      inverse_mass_per_kg_(1.0 / nominal.mass_kg),
      params_((params.validate(), params)),
      observer_(params.observer_bandwidth_radps, params.observer_limit_mps2) {}

void BacksteppingPositionController::reset(const PositionMeasurement& initial) noexcept {
  observer_.reset(initial.vel_W_mps);
  pos_error_integral_m_s_.setZero();
  z2_W_mps_.setZero();
}

Vec3 BacksteppingPositionController::disturbance_estimate_W_mps2() const noexcept {
  return params_.use_observer ? observer_.last_estimate_W_mps2() : Vec3::Zero();
}

namespace {
/// loop * v per axis: v where the position loop is closed (1), 0 on a speed-controlled axis (0).
/// With every axis closed, v itself: 1 * v is v, bit for bit, so the product is skipped.
template <bool kAllAxesClosed>
[[nodiscard]] Vec3 on_closed_axes([[maybe_unused]] const Vec3& loop, const Vec3& v) noexcept {
  if constexpr (kAllAxesClosed) return v;
  else return (loop.array() * v.array()).matrix();
}
}  // namespace

bool BacksteppingPositionController::step(const PositionMeasurement& meas, const Reference& ref,
                                          double dt_s, AttitudeCommand& cmd) noexcept {
  // Every axis closed is the usual case (only a speed-controlled reference opens one, Fig 8).
  const bool all_axes_closed = (ref.position_loop.array() == 1.0).all();
  return all_axes_closed ? step_law<true>(meas, ref, dt_s, cmd) : step_law<false>(meas, ref, dt_s, cmd);
}

template <bool kAllAxesClosed>
bool BacksteppingPositionController::step_law(const PositionMeasurement& meas, const Reference& ref,
                                              double dt_s, AttitudeCommand& cmd) noexcept {
  const Vec3& x1 = meas.pos_W_m;
  const Vec3& x2 = meas.vel_W_mps;
  const double c1p = params_.c1p_per_s;
  const double c1i = params_.c1i_per_s2;
  const Vec3& loop = ref.position_loop;

  // On a speed-controlled axis (position_loop = 0) the PI terms drop out: alpha1 = y_r'.
  const Vec3 z1 = x1 - ref.pos_W_m;                                                                    // eq 13
  const Vec3 alpha1 = on_closed_axes<kAllAxesClosed>(loop, -c1p * z1 - c1i * pos_error_integral_m_s_) + ref.vel_W_mps;  // eq 15
  const Vec3 z2 = x2 - alpha1;                                                                         // eq 13
  const Vec3 alpha1_dot = on_closed_axes<kAllAxesClosed>(loop, -c1p * (x2 - ref.vel_W_mps) - c1i * z1) + ref.acc_W_mps2;  // eq 16
  const Vec3 drift = nominal_drift_W_mps2(nominal_, inverse_mass_per_kg_, x2);  // F0, eq 10
  const Vec3 estimate = params_.use_observer ? observer_.estimate(x2) : Vec3::Zero();  // eq 19, 22
  const Vec3 thrust_acc = -params_.c2_per_s * z2 + alpha1_dot - drift - estimate;      // eq 21

  // fast_trig.hpp instead of std::sin/std::cos: inline, within 2 ulp.
  const SinCos yaw = sin_cos(meas.euler_rad.z());
  const double cos_product_raw = cos_product(meas.euler_rad.x(), meas.euler_rad.y());
  // Every input reaches one of these, and a non-finite input makes it NaN or infinite: one test
  // instead of one per input. Nothing has been changed yet.
  if (!(dt_s > 0.0) || !every_finite(thrust_acc, yaw.sin, cos_product_raw, ref.yaw_rad, dt_s)) return false;
  const double cos_tilt = std::max(cos_product_raw, kMinCosTilt);
  const NominalInverse inverse =
      invert_nominal(nominal_, params_.limits, thrust_acc, yaw.sin, yaw.cos, cos_tilt, ref.yaw_rad);
  // The observer integrates the input actually applied (after the limits), model.md section 4.
  if (params_.use_observer) observer_.update(x2, estimate, drift + inverse.applied_acc_W_mps2, dt_s);
  pos_error_integral_m_s_ += dt_s * on_closed_axes<kAllAxesClosed>(loop, z1);
  z2_W_mps_ = z2;
  cmd = inverse.command;
  return true;
}

}  // namespace quadfault::core
