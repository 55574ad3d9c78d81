#include "pd_controller.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include <quadfault/core/controller_registry.hpp>

namespace pd_example {

namespace qc = quadfault::core;

namespace {

bool finite(const qc::Vec3& v) noexcept { return v.allFinite(); }

/// The angle in (-pi, pi].
double wrapped(double angle_rad) noexcept {
  return angle_rad - 2.0 * std::numbers::pi * std::ceil((angle_rad - std::numbers::pi) / (2.0 * std::numbers::pi));
}

}  // namespace

PdPositionController::PdPositionController(const PdGains& gains, const qc::VehicleParams& nominal)
    : gains_(gains), vehicle_(nominal) {}

bool PdPositionController::step(const qc::PositionMeasurement& meas, const qc::Reference& ref, double dt_s,
                                qc::AttitudeCommand& cmd) noexcept {
  if (!(dt_s > 0.0) || !finite(meas.pos_W_m) || !finite(meas.vel_W_mps) || !finite(ref.pos_W_m) || !finite(ref.vel_W_mps) ||
      !finite(ref.acc_W_mps2) || !finite(ref.position_loop) || !std::isfinite(ref.yaw_rad))
    return false;
  const qc::Vec3 kp(gains_.kp_xy_per_s2, gains_.kp_xy_per_s2, gains_.kp_z_per_s2);
  const qc::Vec3 kd(gains_.kd_xy_per_s, gains_.kd_xy_per_s, gains_.kd_z_per_s);
  // A velocity reference opens the position term on its axes (Reference::position_loop = 0).
  const qc::Vec3 acc_W_mps2 = ref.acc_W_mps2 + (kp.array() * ref.position_loop.array() * (ref.pos_W_m - meas.pos_W_m).array() +
                                            kd.array() * (ref.vel_W_mps - meas.vel_W_mps).array()).matrix();
  qc::Vec3 force_N = vehicle_.mass_kg * (acc_W_mps2 + qc::Vec3(0.0, 0.0, vehicle_.gravity_mps2));
  // Bound the tilt of f: never push down, and |f_xy| <= f_z tan(max_tilt).
  force_N.z() = std::max(force_N.z(), 0.1 * vehicle_.mass_kg * vehicle_.gravity_mps2);
  const double horizontal_N = std::hypot(force_N.x(), force_N.y());
  const double max_horizontal_N = force_N.z() * std::tan(gains_.max_tilt_rad);
  if (horizontal_N > max_horizontal_N) {
    force_N.x() *= max_horizontal_N / horizontal_N;
    force_N.y() *= max_horizontal_N / horizontal_N;
  }
  // Body Z of R = Rz(psi) Ry(theta) Rx(phi) in the heading frame is (sin theta cos phi, -sin phi,
  // cos theta cos phi): solve it for the direction of f.
  const double c = std::cos(ref.yaw_rad), s = std::sin(ref.yaw_rad);
  const double forward_N = c * force_N.x() + s * force_N.y();
  const double left_N = -s * force_N.x() + c * force_N.y();
  const double roll_rad = std::atan2(-left_N, std::hypot(forward_N, force_N.z()));
  const double pitch_rad = std::atan2(forward_N, force_N.z());
  cmd = qc::AttitudeCommand::from_euler(qc::Vec3(roll_rad, pitch_rad, ref.yaw_rad),
                                        std::min(force_N.norm(), gains_.max_thrust_N));
  return true;
}

PdAttitudeController::PdAttitudeController(const PdGains& gains) : gains_(gains), mixer_(qc::MixerParams{}) {}

bool PdAttitudeController::step(const qc::AttitudeMeasurement& meas, const qc::AttitudeCommand& cmd, double dt_s,
                                qc::RotorSpeedCommand& out) noexcept {
  const qc::Vec3& euler_d_rad = cmd.euler_rad();  // the command's ZYX Euler form
  if (!(dt_s > 0.0) || !finite(meas.euler_rad) || !finite(meas.euler_rate_radps) || !finite(euler_d_rad) ||
      !std::isfinite(cmd.thrust_N))
    return false;
  const qc::Vec3 error_rad(euler_d_rad.x() - meas.euler_rad.x(), euler_d_rad.y() - meas.euler_rad.y(),
                           wrapped(euler_d_rad.z() - meas.euler_rad.z()));
  qc::ScaledInputs u;
  u.thrust = mixer_.scaled_thrust(cmd.thrust_N);
  u.torque = gains_.kp_att * error_rad - gains_.kd_att * meas.euler_rate_radps;
  out.speed_rpm = mixer_.mix_rpm(u);
  return true;
}

void register_pd_controller() {
  qc::register_controller(
      qc::ControllerInfo{"pd", "PD position loop with exact thrust-vector tilt, PD attitude loop (examples/custom_controller)",
                         "quadfault example: textbook PD cascade"},
      PdGains{}, [](const PdGains& g, const qc::VehicleParams& nominal) {
        return qc::ControllerPair{std::make_unique<PdPositionController>(g, nominal),
                                  std::make_unique<PdAttitudeController>(g)};
      });
}

}  // namespace pd_example
