#include "quadfault/plant/reference_plant.hpp"

#include "rigid_body_rk4.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace quadfault::plant {
namespace {

constexpr double kRpmToRadps = 0.10471975511965977;  // 2 pi / 60
constexpr double kPi = 3.14159265358979323846;
/// The floor's Coulomb coefficient: the one BulletPlant's contact ends up with, the product of
/// btRigidBody's default friction 0.5 for the body and for the ground box (floor_contact.hpp).
constexpr double kFloorFriction = 0.5 * 0.5;

/// Rotor hubs of eq 1 in units of the arm L: 1 at +X_B, 2 at -Y_B, 3 at -X_B, 4 at +Y_B; each spins
/// opposite to the reaction torque eq 1 gives it (U4 = M1 - M2 + M3 - M4), i.e. -Z_B for 1 and 3.
constexpr double kHubX[4] = {1.0, 0.0, -1.0, 0.0};
constexpr double kHubY[4] = {0.0, -1.0, 0.0, 1.0};
constexpr double kSpinAboutZ[4] = {-1.0, 1.0, -1.0, 1.0};

// ReferencePlant::BodyState's layout: kPos, kVel, kQuat, kOmega of rigid_body.hpp.
using detail::kOmega, detail::kPos, detail::kQuat, detail::kVel;
using BodyState = ReferencePlant::BodyState;

/// Inertia of a point mass at r about the origin: m (|r|^2 1 - r r^T) (parallel-axis theorem).
Mat3 point_inertia(double mass_kg, const core::Vec3& r_m) noexcept {
  return mass_kg * (r_m.squaredNorm() * Mat3::Identity() - r_m * r_m.transpose());
}

/// The angle in [-pi, pi); one already there is returned as it is (floor of [0, 1) is 0), without the
/// floor and division.
double wrapped(double angle_rad) noexcept {
  if (angle_rad >= -kPi && angle_rad < kPi) return angle_rad;
  return angle_rad - 2.0 * kPi * std::floor((angle_rad + kPi) / (2.0 * kPi));
}

/// Three-vector segment i of the state.
Eigen::Map<core::Vec3> segment3(BodyState& x, int i) noexcept { return Eigen::Map<core::Vec3>(x.data() + i); }

}  // namespace

ReferencePlant::ReferencePlant(const PlantConfig& config, const PlantInitialState& initial)
    : config_((config.validate(), config)),
      rotor_powers_(config_.rotor.thrust_exponent, config_.rotor.torque_exponent),
      curve_coeffs_(config_.rotor.thrust_coeff, config_.rotor.torque_coeff),
      floor_(core::Vec3(config_.vehicle.arm_m, config_.vehicle.arm_m, kBodyHalfHeight_m), kFloorFriction) {
  for (int i = 0; i < 4; ++i) nominal_lag_.set(i, config_.rotor_time_constant_s, config_.dt_s);
  phase_per_rpm_ = kRpmToRadps * config_.dt_s;
  segment3(body_, kPos) = initial.pos_W_m;
  segment3(body_, kVel) = initial.vel_W_mps;
  body_[kQuat] = std::cos(0.5 * initial.yaw_rad);
  body_[kQuat + 3] = std::sin(0.5 * initial.yaw_rad);
  rotor_speed_rpm_ = config_.rotor.clamp_rpm(initial.rotor_speed_rpm);
  set_mass(VehicleCondition{});
  read_state();
  state_.specific_force_B_mps2 = state_.R_WB.row(2).transpose() * config_.vehicle.gravity_mps2;
}

void ReferencePlant::RotorLag::set(int rotor, double tau, double h) noexcept {
  tau_s[rotor] = tau;
  decay_half[rotor] = std::exp(-0.5 * h / tau);
  decay[rotor] = decay_half[rotor] * decay_half[rotor];
  mean_gain[rotor] = tau / h * (1.0 - decay[rotor]);
}

void ReferencePlant::set_mass(const VehicleCondition& condition) noexcept {
  // Keep the rigid velocity field: the body origin's pose and velocity and omega stay as they are.
  const Mat3 R_WB = detail::rotation_W_B(body_);
  const core::Vec3 omega_W = R_WB * segment3(body_, kOmega);
  const core::Vec3 origin_W = segment3(body_, kPos) - R_WB * mass_.com_B_m;
  const core::Vec3 origin_vel_W = segment3(body_, kVel) - omega_W.cross(R_WB * mass_.com_B_m);

  // M = m + sum m_j, c = sum m_j o_j / M, J_c = diag(I) + sum m_j [o_j] - M [c] (point inertias).
  const core::VehicleParams& v = config_.vehicle;
  mass_.mass_kg = v.mass_kg;
  core::Vec3 first_moment = core::Vec3::Zero();
  Mat3 inertia_origin = v.inertia_kgm2.asDiagonal();
  payload_count_ = condition.attached_count;
  for (int j = 0; j < condition.attached_count; ++j) {
    const AttachedMass& m = condition.attached[static_cast<std::size_t>(j)];
    payloads_[static_cast<std::size_t>(j)] = m;
    mass_.mass_kg += m.mass_kg;
    first_moment += m.mass_kg * m.offset_B_m;
    inertia_origin += point_inertia(m.mass_kg, m.offset_B_m);
  }
  mass_.inv_mass_per_kg = 1.0 / mass_.mass_kg;
  mass_.com_B_m = first_moment / mass_.mass_kg;
  mass_.com_offset = !mass_.com_B_m.isZero(0.0);
  const Mat3 inertia_B_kgm2 = inertia_origin - point_inertia(mass_.mass_kg, mass_.com_B_m);
  const Mat3 inertia_inv_B = inertia_B_kgm2.inverse();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      mass_.inertia.inertia_B_kgm2[i][j] = inertia_B_kgm2(i, j);
      mass_.inertia.inertia_inv_B[i][j] = inertia_inv_B(i, j);
    }
  }
  mass_.inertia.set_derived();
  floor_.set_centre_of_mass(mass_.com_B_m);

  segment3(body_, kPos) = origin_W + R_WB * mass_.com_B_m;
  segment3(body_, kVel) = origin_vel_W + omega_W.cross(R_WB * mass_.com_B_m);
}

void ReferencePlant::step(const core::Vec4& rotor_cmd_rpm) noexcept { step(rotor_cmd_rpm, VehicleCondition{}); }

void ReferencePlant::step(const core::Vec4& rotor_cmd_rpm, const VehicleCondition& condition) noexcept {
  bool same_payloads = condition.attached_count == payload_count_;
  for (int j = 0; same_payloads && j < payload_count_; ++j) {
    const auto i = static_cast<std::size_t>(j);
    same_payloads = condition.attached[i].mass_kg == payloads_[i].mass_kg &&
                    condition.attached[i].offset_B_m == payloads_[i].offset_B_m;
  }
  if (!same_payloads) set_mass(condition);

  const double h = config_.dt_s;
  const core::RotorCurve& curve = config_.rotor;
  core::Vec4 cmd_rpm = curve.clamp_rpm(rotor_cmd_rpm);
  // Each rotor's lag (a slow rotor has its own tau).
  const RotorLag* lag = &nominal_lag_;
  RotorLag failed_lag;
  if (condition.rotor_failures) {
    failed_lag = nominal_lag_;
    lag = &failed_lag;
    for (int i = 0; i < 4; ++i) {
      const auto r = static_cast<std::size_t>(i);
      // A ceiling lowers the top of the clamp; a forced speed (stuck, or 0: stopped) replaces the command.
      const double top_rpm = std::min(curve.max_speed_rpm, condition.rotor_max_speed_rpm[r]);
      cmd_rpm[i] = std::min(cmd_rpm[i], std::max(top_rpm, curve.min_speed_rpm));
      const double forced_rpm = condition.rotor_forced_speed_rpm[r];
      if (forced_rpm == forced_rpm) {  // not NaN
        cmd_rpm[i] = std::min(forced_rpm, top_rpm);
        if (condition.rotor_forced_at_once[r]) rotor_speed_rpm_[i] = cmd_rpm[i];
      }
      if (condition.rotor_lag_factor[r] != 1.0)
        failed_lag.set(i, config_.rotor_time_constant_s * condition.rotor_lag_factor[r], h);
    }
  }
  const core::Vec4 gap_rpm = rotor_speed_rpm_ - cmd_rpm;
  // Eq 2 exactly: the mean of c + g e^(-t/tau) over [0, h] is c + g tau (1 - e^(-h/tau)) / h.
  core::Vec4 mean_rpm;
  for (int i = 0; i < 4; ++i) mean_rpm[i] = cmd_rpm[i] + lag->mean_gain[i] * gap_rpm[i];

  // Eq 34-35 at the mean speed (Omega^eF and Omega^eM together by core::FixedPowerPair: inline,
  // relative error < 1e-15 against std::pow); a stopped rotor (mean speed 0) carries nothing.
  double F[4], M[4];
  for (int i = 0; i < 4; ++i) {
    const double e = condition.rotor_efficiency[static_cast<std::size_t>(i)];
    F[i] = M[i] = 0.0;
    if (!(mean_rpm[i] > 0.0)) continue;
    const Eigen::Array2d loads_per_power = e * curve_coeffs_;
    const Eigen::Array2d thrust_torque = loads_per_power * rotor_powers_(mean_rpm[i]);
    F[i] = thrust_torque[0];
    M[i] = thrust_torque[1];
  }
  const double L = config_.vehicle.arm_m;
  const double U1 = F[0] + F[1] + F[2] + F[3];
  const core::Vec3& c = mass_.com_B_m;
  // Eq 1 about the body origin, then moved to the combined CoM: - c x (0, 0, U1).
  detail::StageLoads loads;
  loads.force_B_per_kg[2] = U1 * mass_.inv_mass_per_kg;
  loads.torque_B_Nm[0] = (F[3] - F[1]) * L - c.y() * U1;
  loads.torque_B_Nm[1] = (F[2] - F[0]) * L + c.x() * U1;
  loads.torque_B_Nm[2] = M[0] - M[1] + M[2] - M[3];
  for (int i = 0; i < 3; ++i) {
    loads.drag_per_m[i] = condition.drag_multiplier * config_.vehicle.drag_coeff_kgpm[i] * mass_.inv_mass_per_kg;
    loads.wind_W_mps[i] = condition.wind_W_mps[i];
  }

  // Imbalance forces at the stage times 0, h/2, h: the phase integrates Omega(t) exactly.
  const auto& imbalance_N = condition.rotor_imbalance_N;
  const bool imbalanced = imbalance_N[0] != 0.0 || imbalance_N[1] != 0.0 || imbalance_N[2] != 0.0 ||
                          imbalance_N[3] != 0.0;
  const double g = config_.vehicle.gravity_mps2;
  BodyState next;
  if (imbalanced) {
    detail::StageLoads turned[3] = {loads, loads, loads};
    const double times[3] = {0.0, 0.5 * h, h};
    for (int s = 0; s < 3; ++s) {
      for (int i = 0; i < 4; ++i) {
        const double amplitude_N = condition.rotor_imbalance_N[static_cast<std::size_t>(i)];
        if (amplitude_N == 0.0) continue;
        const double decays[3] = {1.0, lag->decay_half[i], lag->decay[i]};
        const double turned_rpm_s = cmd_rpm[i] * times[s] + gap_rpm[i] * lag->tau_s[i] * (1.0 - decays[s]);
        const double phase = phase_rad_[static_cast<std::size_t>(i)] + kSpinAboutZ[i] * kRpmToRadps * turned_rpm_s;
        const core::Vec3 f_B = amplitude_N * core::Vec3(std::cos(phase), std::sin(phase), 0.0);
        const core::Vec3 tau_B = (core::Vec3(kHubX[i] * L, kHubY[i] * L, 0.0) - c).cross(f_B);
        for (int k = 0; k < 3; ++k) {
          turned[s].force_B_per_kg[k] += f_B[k] * mass_.inv_mass_per_kg;
          turned[s].torque_B_Nm[k] += tau_B[k];
        }
      }
    }
    detail::rigid_body_rk4_step(body_, mass_.inertia, turned[0], turned[1], turned[2], g, h, next);
  } else {
    detail::rigid_body_rk4_step(body_, mass_.inertia, loads, g, h, next);
  }

  // The floor (floor_contact.hpp): only when a corner of the box can reach it.
  floor_contact_ = config_.ground_enabled && next[kPos + 2] < floor_.reach_m() &&
                   floor_.resolve(next, mass_.inertia, mass_.inv_mass_per_kg, h);
  body_ = next;
  // Eq 2 at t = h; each rotor turns by h times its mean speed over the step (the stage phases' turn
  // at t = h).
  rotor_speed_rpm_ = cmd_rpm + Eigen::Map<const core::Vec4>(lag->decay).cwiseProduct(gap_rpm);
  for (int i = 0; i < 4; ++i) {
    auto& phase = phase_rad_[static_cast<std::size_t>(i)];
    phase = wrapped(phase + kSpinAboutZ[i] * (phase_per_rpm_ * mean_rpm[i]));
  }
  const core::Vec3 origin_vel_before_W = state_.vel_W_mps;
  const Mat3 R_WB_before = state_.R_WB;
  state_.t_s = static_cast<double>(++step_count_) * h;
  read_state();
  // Accelerometer at the body origin: (delta v / h + g e_z) in the mid-step frame (R0 + R1) / 2.
  core::Vec3 specific_W = (state_.vel_W_mps - origin_vel_before_W) / h;
  specific_W.z() += g;
  state_.specific_force_B_mps2 = (0.5 * (R_WB_before + state_.R_WB)).transpose() * specific_W;
}

void ReferencePlant::read_state() noexcept {
  state_.R_WB = detail::rotation_W_B(body_);
  state_.omega_B_radps = segment3(body_, kOmega);
  state_.pos_W_m = segment3(body_, kPos);
  state_.vel_W_mps = segment3(body_, kVel);
  state_.rotor_speed_rpm = rotor_speed_rpm_;
  state_.ground_contact = floor_contact_;
  if (!mass_.com_offset) return;
  const core::Vec3 offset_W = state_.R_WB * mass_.com_B_m;
  state_.pos_W_m -= offset_W;
  state_.vel_W_mps -= (state_.R_WB * state_.omega_B_radps).cross(offset_W);
}

}  // namespace quadfault::plant
