#include "quadfault/plant/reference_plant.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace quadfault::plant {
namespace {

constexpr double kRpmToRadps = 0.10471975511965977;  // 2 pi / 60
constexpr double kPi = 3.14159265358979323846;

/// Rotor hubs of eq 1 in units of the arm L: 1 at +X_B, 2 at -Y_B, 3 at -X_B, 4 at +Y_B; each spins
/// opposite to the reaction torque eq 1 gives it (U4 = M1 - M2 + M3 - M4), i.e. -Z_B for 1 and 3.
constexpr double kHubX[4] = {1.0, 0.0, -1.0, 0.0};
constexpr double kHubY[4] = {0.0, -1.0, 0.0, 1.0};
constexpr double kSpinAboutZ[4] = {-1.0, 1.0, -1.0, 1.0};

// Layout of ReferencePlant::BodyState: p 3, v 3, q 4, omega_B 3, each block where the last ends.
constexpr int kPos = 0, kVel = kPos + 3, kQuat = kVel + 3, kOmega = kQuat + 4, kStates = kOmega + 3;
using BodyState = ReferencePlant::BodyState;
static_assert(std::tuple_size_v<BodyState> == kStates, "the layout must fill the state exactly");

/// R(q / |q|) without normalising q first: R = 1 + s (w [v]x + [v]x^2), s = 2 / |q|^2.
Mat3 rotation_of(const BodyState& x) noexcept {
  const double w = x[kQuat], a = x[kQuat + 1], b = x[kQuat + 2], c = x[kQuat + 3];
  const double s = 2.0 / (w * w + a * a + b * b + c * c);
  Mat3 R;
  R << 1.0 - s * (b * b + c * c), s * (a * b - w * c), s * (a * c + w * b),
       s * (a * b + w * c), 1.0 - s * (a * a + c * c), s * (b * c - w * a),
       s * (a * c - w * b), s * (b * c + w * a), 1.0 - s * (a * a + b * b);
  return R;
}

/// Inertia of a point mass at r about the origin: m (|r|^2 1 - r r^T) (parallel-axis theorem).
Mat3 point_inertia(double mass_kg, const core::Vec3& r_m) noexcept {
  return mass_kg * (r_m.squaredNorm() * Mat3::Identity() - r_m * r_m.transpose());
}

/// What stays fixed over one RK4 stage: the loads of eq 1 (body frame, about the combined CoM,
/// imbalance included) and the air.
struct StepLoads {
  double force_B_N[3] = {0.0, 0.0, 0.0};
  double torque_B_Nm[3] = {0.0, 0.0, 0.0};
  double drag_coeff_kgpm[3] = {0.0, 0.0, 0.0};  ///< k times the drag multiplier
  double wind_W_mps[3] = {0.0, 0.0, 0.0};
  bool in_plane_force = false;  ///< force_B_N has X or Y components (a rotor imbalance)
};

/// Eq 3 for the rigid-body states under loads held over the stage, written out in scalars (this
/// is the reference plant's inner loop: four times per physics step, inlined into step()). The
/// products that are exactly zero are skipped (the same sums: adding 0 changes nothing): those of
/// the in-plane force without an imbalance, and the off-diagonal inertia without products of
/// inertia.
[[gnu::always_inline]] inline void derivative(const BodyState& x, const ReferencePlant::Mass& mass,
                                              const StepLoads& loads, double gravity_mps2, BodyState& dx) noexcept {
  const double w = x[kQuat], a = x[kQuat + 1], b = x[kQuat + 2], c = x[kQuat + 3];
  const double s = 2.0 / (w * w + a * a + b * b + c * c);
  const double fx = loads.force_B_N[0], fy = loads.force_B_N[1], fz = loads.force_B_N[2];
  // v' = (R f_B + drag) / M - g e_z, R = R(q / |q|).
  double f_W[3] = {s * (a * c + w * b) * fz, s * (b * c - w * a) * fz, (1.0 - s * (a * a + b * b)) * fz};
  if (loads.in_plane_force) {
    f_W[0] = (1.0 - s * (b * b + c * c)) * fx + s * (a * b - w * c) * fy + f_W[0];
    f_W[1] = s * (a * b + w * c) * fx + (1.0 - s * (a * a + c * c)) * fy + f_W[1];
    f_W[2] = s * (a * c - w * b) * fx + s * (b * c + w * a) * fy + f_W[2];
  }
  for (int i = 0; i < 3; ++i) {
    const double air_mps = x[kVel + i] - loads.wind_W_mps[i];
    dx[kPos + i] = x[kVel + i];
    dx[kVel + i] = (f_W[i] - loads.drag_coeff_kgpm[i] * air_mps * std::abs(air_mps)) * mass.inv_mass_per_kg;
  }
  dx[kVel + 2] -= gravity_mps2;
  // q' = q (x) (0, omega_B) / 2.
  const double p = x[kOmega], q = x[kOmega + 1], r = x[kOmega + 2];
  dx[kQuat] = 0.5 * (-a * p - b * q - c * r);
  dx[kQuat + 1] = 0.5 * (w * p + b * r - c * q);
  dx[kQuat + 2] = 0.5 * (w * q + c * p - a * r);
  dx[kQuat + 3] = 0.5 * (w * r + a * q - b * p);
  // J omega' = tau - omega x J omega.
  const Mat3& J = mass.inertia_B_kgm2;
  const Mat3& Ji = mass.inertia_inv_B;
  if (mass.principal_axes) {
    const double h[3] = {J(0, 0) * p, J(1, 1) * q, J(2, 2) * r};
    dx[kOmega] = Ji(0, 0) * (loads.torque_B_Nm[0] - (q * h[2] - r * h[1]));
    dx[kOmega + 1] = Ji(1, 1) * (loads.torque_B_Nm[1] - (r * h[0] - p * h[2]));
    dx[kOmega + 2] = Ji(2, 2) * (loads.torque_B_Nm[2] - (p * h[1] - q * h[0]));
    return;
  }
  const double h[3] = {J(0, 0) * p + J(0, 1) * q + J(0, 2) * r, J(1, 0) * p + J(1, 1) * q + J(1, 2) * r,
                       J(2, 0) * p + J(2, 1) * q + J(2, 2) * r};
  const double net[3] = {loads.torque_B_Nm[0] - (q * h[2] - r * h[1]), loads.torque_B_Nm[1] - (r * h[0] - p * h[2]),
                         loads.torque_B_Nm[2] - (p * h[1] - q * h[0])};
  for (int i = 0; i < 3; ++i) dx[kOmega + i] = Ji(i, 0) * net[0] + Ji(i, 1) * net[1] + Ji(i, 2) * net[2];
}

/// x + h k, state by state, for the states derivative() reads: from v on (it never reads a stage's
/// position; RK4's position update sums the stages' velocities, which it returns as p').
[[gnu::always_inline]] inline BodyState advanced(const BodyState& x, double h, const BodyState& k) noexcept {
  BodyState out;
  for (int i = kPos; i < kVel; ++i) out[i] = 0.0;
  for (int i = kVel; i < kStates; ++i) out[i] = x[i] + h * k[i];
  return out;
}

/// Classic RK4 on the rigid body over one step h, the loads as they are at the stage times 0, h/2
/// (the second and third stages) and h; q renormalised.
BodyState rk4_step(const BodyState& x, const ReferencePlant::Mass& mass, const StepLoads& start,
                   const StepLoads& middle, const StepLoads& end, double gravity_mps2, double h) noexcept {
  BodyState k1, k2, k3, k4;
  derivative(x, mass, start, gravity_mps2, k1);
  derivative(advanced(x, 0.5 * h, k1), mass, middle, gravity_mps2, k2);
  derivative(advanced(x, 0.5 * h, k2), mass, middle, gravity_mps2, k3);
  derivative(advanced(x, h, k3), mass, end, gravity_mps2, k4);
  BodyState next;
  for (int i = 0; i < kStates; ++i) next[i] = x[i] + (h / 6.0) * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
  Eigen::Map<core::Vec4>(next.data() + kQuat).normalize();
  return next;
}

/// The angle in [-pi, pi); one already there is returned as it is (floor of [0, 1) is 0), without the
/// floor and division.
double wrapped(double angle_rad) noexcept {
  if (angle_rad >= -kPi && angle_rad < kPi) return angle_rad;
  return angle_rad - 2.0 * kPi * std::floor((angle_rad + kPi) / (2.0 * kPi));
}

/// The body origin's height: the centre of mass minus R(q) c along Z.
double origin_height_m(const BodyState& x, const core::Vec3& com_B_m) noexcept {
  if (com_B_m.isZero(0.0)) return x[kPos + 2];
  return x[kPos + 2] - rotation_of(x).row(2).dot(com_B_m);
}

/// Three-vector segment i of the state.
Eigen::Map<core::Vec3> segment3(BodyState& x, int i) noexcept { return Eigen::Map<core::Vec3>(x.data() + i); }

}  // namespace

ReferencePlant::ReferencePlant(const PlantConfig& config, const PlantInitialState& initial)
    : config_((config.validate(), config)),
      thrust_power_(config_.rotor.thrust_exponent),
      torque_power_(config_.rotor.torque_exponent) {
  lag_decay_half_ = std::exp(-0.5 * config_.dt_s / config_.rotor_time_constant_s);
  lag_decay_ = lag_decay_half_ * lag_decay_half_;
  lag_mean_gain_ = config_.rotor_time_constant_s / config_.dt_s * (1.0 - lag_decay_);
  segment3(body_, kPos) = initial.pos_W_m;
  segment3(body_, kVel) = initial.vel_W_mps;
  body_[kQuat] = std::cos(0.5 * initial.yaw_rad);
  body_[kQuat + 3] = std::sin(0.5 * initial.yaw_rad);
  rotor_speed_rpm_ = initial.rotor_speed_rpm.cwiseMax(config_.rotor.min_speed_rpm).cwiseMin(config_.rotor.max_speed_rpm);
  set_mass(VehicleCondition{});
  read_state();
  state_.specific_force_B_mps2 = state_.R_WB.row(2).transpose() * config_.vehicle.gravity_mps2;
}

void ReferencePlant::set_mass(const VehicleCondition& condition) noexcept {
  // Keep the rigid velocity field: the body origin's pose and velocity and omega stay as they are.
  const Mat3 R_WB = rotation_of(body_);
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
  mass_.inertia_B_kgm2 = inertia_origin - point_inertia(mass_.mass_kg, mass_.com_B_m);
  mass_.inertia_inv_B = mass_.inertia_B_kgm2.inverse();
  const auto off_diagonal_zero = [](const Mat3& m) {
    return m(0, 1) == 0.0 && m(0, 2) == 0.0 && m(1, 0) == 0.0 && m(1, 2) == 0.0 && m(2, 0) == 0.0 && m(2, 1) == 0.0;
  };
  mass_.principal_axes = off_diagonal_zero(mass_.inertia_B_kgm2) && off_diagonal_zero(mass_.inertia_inv_B);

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
  core::Vec4 cmd_rpm = rotor_cmd_rpm.cwiseMax(curve.min_speed_rpm).cwiseMin(curve.max_speed_rpm);
  // Each rotor's lag: tau, e^(-h/2/tau), e^(-h/tau), tau (1 - e^(-h/tau)) / h (a slow rotor has
  // its own tau).
  double tau[4], decay_half[4], decay[4], mean_gain[4];
  for (int i = 0; i < 4; ++i) {
    tau[i] = config_.rotor_time_constant_s;
    decay_half[i] = lag_decay_half_;
    decay[i] = lag_decay_;
    mean_gain[i] = lag_mean_gain_;
  }
  if (condition.rotor_failures) {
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
      if (condition.rotor_lag_factor[r] != 1.0) {
        tau[i] *= condition.rotor_lag_factor[r];
        decay_half[i] = std::exp(-0.5 * h / tau[i]);
        decay[i] = decay_half[i] * decay_half[i];
        mean_gain[i] = tau[i] / h * (1.0 - decay[i]);
      }
    }
  }
  const core::Vec4 gap_rpm = rotor_speed_rpm_ - cmd_rpm;
  // Eq 2 exactly: the mean of c + g e^(-t/tau) over [0, h] is c + g tau (1 - e^(-h/tau)) / h.
  core::Vec4 mean_rpm;
  for (int i = 0; i < 4; ++i) mean_rpm[i] = cmd_rpm[i] + mean_gain[i] * gap_rpm[i];

  // Eq 34-35 at the mean speed (Omega^e by core::FixedPower: inline, relative error < 1e-15 against
  // std::pow, without its call's latency); a stopped rotor (mean speed 0) carries nothing.
  double F[4], M[4];
  for (int i = 0; i < 4; ++i) {
    const double e = condition.rotor_efficiency[static_cast<std::size_t>(i)];
    F[i] = M[i] = 0.0;
    if (!(mean_rpm[i] > 0.0)) continue;
    const auto [thrust_power, torque_power] = core::FixedPower::pair(thrust_power_, torque_power_, mean_rpm[i]);
    F[i] = e * curve.thrust_coeff * thrust_power;
    M[i] = e * curve.torque_coeff * torque_power;
  }
  const double L = config_.vehicle.arm_m;
  const double U1 = F[0] + F[1] + F[2] + F[3];
  const core::Vec3& c = mass_.com_B_m;
  // Eq 1 about the body origin, then moved to the combined CoM: - c x (0, 0, U1).
  StepLoads loads;
  loads.force_B_N[2] = U1;
  loads.torque_B_Nm[0] = (F[3] - F[1]) * L - c.y() * U1;
  loads.torque_B_Nm[1] = (F[2] - F[0]) * L + c.x() * U1;
  loads.torque_B_Nm[2] = M[0] - M[1] + M[2] - M[3];
  for (int i = 0; i < 3; ++i) {
    loads.drag_coeff_kgpm[i] = condition.drag_multiplier * config_.vehicle.drag_coeff_kgpm[i];
    loads.wind_W_mps[i] = condition.wind_W_mps[i];
  }

  // Imbalance forces at the stage times 0, h/2, h: the phase integrates Omega(t) exactly.
  bool imbalanced = false;
  for (double a : condition.rotor_imbalance_N) imbalanced = imbalanced || a != 0.0;
  const double g = config_.vehicle.gravity_mps2;
  BodyState next;
  if (imbalanced) {
    loads.in_plane_force = true;
    StepLoads turned[3] = {loads, loads, loads};
    const double times[3] = {0.0, 0.5 * h, h};
    for (int s = 0; s < 3; ++s) {
      for (int i = 0; i < 4; ++i) {
        const double amplitude_N = condition.rotor_imbalance_N[static_cast<std::size_t>(i)];
        if (amplitude_N == 0.0) continue;
        const double decays[3] = {1.0, decay_half[i], decay[i]};
        const double turned_rpm_s = cmd_rpm[i] * times[s] + gap_rpm[i] * tau[i] * (1.0 - decays[s]);
        const double phase = phase_rad_[static_cast<std::size_t>(i)] + kSpinAboutZ[i] * kRpmToRadps * turned_rpm_s;
        const core::Vec3 f_B = amplitude_N * core::Vec3(std::cos(phase), std::sin(phase), 0.0);
        const core::Vec3 tau_B = (core::Vec3(kHubX[i] * L, kHubY[i] * L, 0.0) - c).cross(f_B);
        for (int k = 0; k < 3; ++k) {
          turned[s].force_B_N[k] += f_B[k];
          turned[s].torque_B_Nm[k] += tau_B[k];
        }
      }
    }
    next = rk4_step(body_, mass_, turned[0], turned[1], turned[2], g, h);
  } else {
    next = rk4_step(body_, mass_, loads, loads, loads, g, h);
  }

  floor_contact_ = config_.ground_enabled && origin_height_m(next, c) < kBodyHalfHeight_m;
  if (floor_contact_) {
    // Resting (or landing): held on the floor as it was, the body origin at the floor's height.
    const double lift_m = kBodyHalfHeight_m - origin_height_m(body_, c);
    next = body_;
    next[kPos + 2] += lift_m;
    for (int i = 0; i < 3; ++i) next[kVel + i] = next[kOmega + i] = 0.0;
  }
  body_ = next;
  for (int i = 0; i < 4; ++i) {
    rotor_speed_rpm_[i] = cmd_rpm[i] + decay[i] * gap_rpm[i];
    const double turned_rpm_s = cmd_rpm[i] * h + gap_rpm[i] * tau[i] * (1.0 - decay[i]);
    auto& phase = phase_rad_[static_cast<std::size_t>(i)];
    phase = wrapped(phase + kSpinAboutZ[i] * kRpmToRadps * turned_rpm_s);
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
  state_.R_WB = rotation_of(body_);
  state_.omega_B_radps = segment3(body_, kOmega);
  state_.pos_W_m = segment3(body_, kPos);
  state_.vel_W_mps = segment3(body_, kVel);
  state_.rotor_speed_rpm = rotor_speed_rpm_;
  state_.ground_contact = floor_contact_;
  if (mass_.com_B_m.isZero(0.0)) return;
  const core::Vec3 offset_W = state_.R_WB * mass_.com_B_m;
  state_.pos_W_m -= offset_W;
  state_.vel_W_mps -= (state_.R_WB * state_.omega_B_radps).cross(offset_W);
}

}  // namespace quadfault::plant
