#include "quadfault/plant/reference_plant.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "quadfault/plant/rotor_model.hpp"

namespace quadfault::plant {
namespace {

// Layout of the state vector: each block starts where the previous one ends, and together they
// fill StateVector exactly (p 3, v 3, q 4, omega_B 3, Omega 4, phase 4 = 21).
constexpr int kPos = 0;
constexpr int kVel = kPos + 3;
constexpr int kQuat = kVel + 3;
constexpr int kOmega = kQuat + 4;
constexpr int kSpeed = kOmega + 3;
constexpr int kPhase = kSpeed + kRotorCount;
constexpr int kStateSize = kPhase + kRotorCount;
static_assert(kStateSize == ReferencePlant::StateVector::RowsAtCompileTime,
              "the state layout must fill the state vector exactly");

/// The rotation of q / |q| without normalising first: R = 1 + s (w [v]x + [v]x^2), s = 2 / |q|^2.
Mat3 rotation_of(const ReferencePlant::StateVector& x) noexcept {
  const double w = x[kQuat], a = x[kQuat + 1], b = x[kQuat + 2], c = x[kQuat + 3];
  const double s = 2.0 / (w * w + a * a + b * b + c * c);
  Mat3 R;
  R << 1.0 - s * (b * b + c * c), s * (a * b - w * c), s * (a * c + w * b),
       s * (a * b + w * c), 1.0 - s * (a * a + c * c), s * (b * c - w * a),
       s * (a * c - w * b), s * (b * c + w * a), 1.0 - s * (a * a + b * b);
  return R;
}

}  // namespace

ReferencePlant::ReferencePlant(const PlantConfig& config, const PlantInitialState& initial)
    : config_((config.validate(), config)), rotors_(config_.rotor) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(initial.yaw_rad, core::Vec3::UnitZ()));
  x_.segment<3>(kPos) = initial.pos_W_m;
  x_.segment<3>(kVel) = initial.vel_W_mps;
  x_.segment<4>(kQuat) << q.w(), q.x(), q.y(), q.z();
  x_.segment<4>(kSpeed) = clamp_speed_rpm(config_.rotor, initial.rotor_speed_rpm);
  set_mass_properties(nominal_);
  read_state();
}

void ReferencePlant::set_mass_properties(const VehicleCondition& condition) noexcept {
  const Mat3 R_WB = rotation_of(x_);
  const core::Vec3 omega_W = R_WB * x_.segment<3>(kOmega);
  const core::Vec3 old_offset_W = R_WB * mass_.com_B_m;
  const core::Vec3 origin_W = x_.segment<3>(kPos) - old_offset_W;
  const core::Vec3 origin_vel_W = x_.segment<3>(kVel) - omega_W.cross(old_offset_W);
  mass_ = plant::mass_properties(config_.vehicle, condition);
  inertia_inv_B_ = mass_.inertia_B_kgm2.inverse();
  payloads_.attached = condition.attached;
  payloads_.attached_count = condition.attached_count;
  const core::Vec3 new_offset_W = R_WB * mass_.com_B_m;
  x_.segment<3>(kPos) = origin_W + new_offset_W;
  x_.segment<3>(kVel) = origin_vel_W + omega_W.cross(new_offset_W);
}

ReferencePlant::StateVector ReferencePlant::derivative(const StateVector& x, const core::Vec4& cmd_rpm,
                                                       const VehicleCondition& condition) const noexcept {
  const Mat3 R_WB = rotation_of(x);
  const core::Vec3 omega_B = x.segment<3>(kOmega);
  const core::Vec4 speed_rpm = x.segment<4>(kSpeed).cwiseMax(config_.rotor.min_speed_rpm);
  const RotorLoads loads = rotors_.loads(speed_rpm, condition.rotor_efficiency);
  const core::Vec4& F = loads.thrust_N;
  const core::Vec4& M = loads.torque_Nm;
  const double L = config_.vehicle.arm_m;

  // Eq 1.
  const double U1 = F.sum();
  core::Vec3 torque_B((F[3] - F[1]) * L, (F[2] - F[0]) * L, M[0] - M[1] + M[2] - M[3]);
  torque_B -= mass_.com_B_m.cross(core::Vec3(0.0, 0.0, U1));
  core::Vec3 force_B(0.0, 0.0, U1);
  for (int i = 0; i < kRotorCount; ++i) {
    const double amplitude_N = condition.rotor_imbalance_N[static_cast<std::size_t>(i)];
    if (amplitude_N == 0.0) continue;  // the common case: no imbalance
    const core::Vec3 imbalance_B =
        amplitude_N * core::Vec3(std::cos(x[kPhase + i]), std::sin(x[kPhase + i]), 0.0);
    force_B += imbalance_B;
    torque_B += (rotor_position_B_m(i, L) - mass_.com_B_m).cross(imbalance_B);
  }

  // Eq 3.
  const core::Vec3 air_vel_mps = x.segment<3>(kVel) - condition.wind_W_mps;
  const core::Vec3 drag_W_N = -condition.drag_multiplier *
      (config_.vehicle.drag_coeff_kgpm.array() * air_vel_mps.array() * air_vel_mps.array().abs()).matrix();
  StateVector dx;
  dx.segment<3>(kPos) = x.segment<3>(kVel);
  dx.segment<3>(kVel) = (R_WB * force_B + drag_W_N) / mass_.mass_kg -
                        config_.vehicle.gravity_mps2 * core::Vec3::UnitZ();
  // q' = q (x) (0, omega_B) / 2.
  const double w = x[kQuat], a = x[kQuat + 1], b = x[kQuat + 2], c = x[kQuat + 3];
  const double p = omega_B.x(), q = omega_B.y(), r = omega_B.z();
  dx.segment<4>(kQuat) << 0.5 * (-a * p - b * q - c * r), 0.5 * (w * p + b * r - c * q),
      0.5 * (w * q + c * p - a * r), 0.5 * (w * r + a * q - b * p);
  dx.segment<3>(kOmega) =
      inertia_inv_B_ * (torque_B - omega_B.cross(mass_.inertia_B_kgm2 * omega_B));
  // Eq 2.
  dx.segment<4>(kSpeed) = (cmd_rpm - x.segment<4>(kSpeed)) / config_.rotor_time_constant_s;
  for (int i = 0; i < kRotorCount; ++i)
    dx[kPhase + i] = kSpinSign[static_cast<std::size_t>(i)] * x[kSpeed + i] * kRpmToRadps;
  return dx;
}

void ReferencePlant::step(const core::Vec4& rotor_cmd_rpm) noexcept { step(rotor_cmd_rpm, nominal_); }

void ReferencePlant::step(const core::Vec4& rotor_cmd_rpm, const VehicleCondition& condition) noexcept {
  if (!same_payloads(condition, payloads_)) set_mass_properties(condition);
  const core::Vec4 cmd_rpm = clamp_speed_rpm(config_.rotor, rotor_cmd_rpm);
  const double h = config_.dt_s;
  const StateVector k1 = derivative(x_, cmd_rpm, condition);
  const StateVector k2 = derivative(x_ + 0.5 * h * k1, cmd_rpm, condition);
  const StateVector k3 = derivative(x_ + 0.5 * h * k2, cmd_rpm, condition);
  const StateVector k4 = derivative(x_ + h * k3, cmd_rpm, condition);
  x_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  x_.segment<4>(kQuat).normalize();
  for (int i = 0; i < kRotorCount; ++i) x_[kPhase + i] = wrap_phase_rad(x_[kPhase + i]);
  state_.t_s = static_cast<double>(++step_count_) * h;
  read_state();
}

void ReferencePlant::read_state() noexcept {
  state_.R_WB = rotation_of(x_);
  state_.omega_B_radps = x_.segment<3>(kOmega);
  const core::Vec3 offset_W = state_.R_WB * mass_.com_B_m;
  const core::Vec3 omega_W = state_.R_WB * state_.omega_B_radps;
  state_.pos_W_m = x_.segment<3>(kPos) - offset_W;
  state_.vel_W_mps = x_.segment<3>(kVel) - omega_W.cross(offset_W);
  state_.rotor_speed_rpm = x_.segment<4>(kSpeed);
}

}  // namespace quadfault::plant
