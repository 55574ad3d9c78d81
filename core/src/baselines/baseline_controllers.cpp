#include "quadfault/core/baselines/detail/baseline_controllers.hpp"

#include <cmath>

#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/core/validation.hpp"

namespace quadfault::core::baselines {

namespace {
/// What the torque laws read of the measurement: the attitude and the gyro.
bool finite(const AttitudeMeasurement& m) noexcept {
  return finite_nonzero(m.q_WB) && m.gyro_B_radps.allFinite();
}

/// The command over the link: the attitude set-point as given, the collective thrust and the
/// body-rate / angular-acceleration feed-forward (zero when the law has none).
bool to_command(const Eigen::Quaterniond& q, double thrust_N, AttitudeCommand& cmd,
                const Vec3& rate_ff_Bd_radps = Vec3::Zero(), const Vec3& accel_ff_Bd_radps2 = Vec3::Zero()) noexcept {
  const AttitudeCommand c = AttitudeCommand::from_attitude(q, thrust_N, rate_ff_Bd_radps, accel_ff_Bd_radps2);
  if (!c.all_finite()) return false;
  cmd = c;
  return true;
}

/// Speed control (Fig 8): an axis whose position loop is open tracks the reference velocity only,
/// so its position error is taken as zero.
Vec3 position_set_point(const PositionMeasurement& meas, const Reference& ref) noexcept {
  Vec3 sp = ref.pos_W_m;
  for (int i = 0; i < 3; ++i)
    if (ref.position_loop[i] == 0.0) sp[i] = meas.pos_W_m[i];
  return sp;
}
}  // namespace

PidPositionController::PidPositionController(const Px4PositionGains& gains, const VehicleParams& nominal,
                                             const RotorCurve& rotor)
    : law_(gains, nominal.mass_kg, 4.0 * rotor.thrust_N(rotor.max_speed_rpm), nominal.gravity_mps2) {}

bool PidPositionController::step(const PositionMeasurement& meas, const Reference& ref, double dt_s,
                                 AttitudeCommand& cmd) noexcept {
  Px4PositionInput in;
  in.pos_W_m = meas.pos_W_m;
  in.vel_W_mps = meas.vel_W_mps;
  in.pos_sp_W_m = position_set_point(meas, ref);
  in.vel_ff_W_mps = ref.vel_W_mps;
  in.acc_ff_W_mps2 = ref.acc_W_mps2;
  in.yaw_sp_rad = ref.yaw_rad;
  if (!ref.position_loop.allFinite()) return false;
  Px4PositionControl next = law_;
  Px4PositionOutput out;
  AttitudeCommand c;
  if (!next.update(in, dt_s, out)) return false;
  // PX4 sends the trajectory's yaw rate beside the attitude set-point (yaw_sp_move_rate); over
  // this interface it is the body-rate feed-forward of a rotation about world z, R_d^T e_z psi_d'.
  const Vec3 yaw_rate_ff_B_radps = out.q_sp_WB.conjugate() * (Vec3::UnitZ() * ref.yaw_rate_radps);
  if (!to_command(out.q_sp_WB, out.thrust_N, c, yaw_rate_ff_B_radps)) return false;
  law_ = next;
  cmd = c;
  return true;
}

PidAttitudeController::PidAttitudeController(const Px4AttitudeGains& gains, const VehicleParams& nominal,
                                             const RotorCurve& rotor)
    : law_(gains, px4_torque_scale_Nm(nominal, rotor), kOnBoardPeriod_s), allocation_(nominal, rotor) {}

void PidAttitudeController::reset() noexcept {
  law_.reset();
  last_ = AllocationResult{};
}

bool PidAttitudeController::step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                                 RotorSpeedCommand& out) noexcept {
  if (!finite(meas) || !cmd.all_finite()) return false;
  Px4AttitudeInput in;
  in.q_WB = meas.q_WB;
  in.gyro_B_radps = meas.gyro_B_radps;
  in.q_sp_WB = cmd.attitude();
  // The world-z yaw rate back from the feed-forward (the z component of R_d Omega_ff; exact for
  // what PidPositionController sends), as PX4's (A3) takes it.
  in.yawspeed_ff_radps = (cmd.attitude() * cmd.body_rate_ff_Bd_radps).z();
  in.saturated_positive = last_.saturated_positive;
  in.saturated_negative = last_.saturated_negative;
  Px4AttitudeOutput torque;
  if (!law_.update(in, dt_s, torque)) return false;
  last_ = allocation_.allocate(cmd.thrust_N, torque.torque_B_Nm);
  out.speed_rpm = last_.speed_rpm;
  return true;
}

Se3PositionController::Se3PositionController(std::string_view name, const Se3Gains& gains,
                                             const VehicleParams& nominal)
    : name_(name), law_(gains, nominal.mass_kg, nominal.gravity_mps2) {}

bool Se3PositionController::step(const PositionMeasurement& meas, const Reference& ref, double dt_s,
                                 AttitudeCommand& cmd) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s) || !ref.position_loop.allFinite()) return false;
  Se3PositionInput in;
  in.pos_W_m = meas.pos_W_m;
  in.vel_W_mps = meas.vel_W_mps;
  in.pos_d_W_m = position_set_point(meas, ref);
  in.vel_d_W_mps = ref.vel_W_mps;
  in.acc_d_W_mps2 = ref.acc_W_mps2;
  in.jerk_d_W_mps3 = ref.jerk_W_mps3;
  in.snap_d_W_mps4 = ref.snap_W_mps4;
  in.yaw_d_rad = ref.yaw_rad;
  in.yaw_rate_d_radps = ref.yaw_rate_radps;
  Se3PositionOutput out;
  AttitudeCommand c;
  // R_d with its body rates and their rate from the reference's jerk and snap (eq 20).
  if (!law_.update(in, out) ||
      !to_command(out.q_d_WB, out.thrust_N, c, out.omega_d_Bd_radps, out.omega_dot_d_Bd_radps2))
    return false;
  cmd = c;
  return true;
}

Se3AttitudeController::Se3AttitudeController(const Se3Gains& gains, const VehicleParams& nominal, const RotorCurve& rotor)
    : law_(gains, nominal.inertia_kgm2), allocation_(nominal, rotor) {}

bool Se3AttitudeController::step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                                 RotorSpeedCommand& out) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s) || !finite(meas) || !cmd.all_finite()) return false;
  Se3AttitudeInput in;
  in.q_WB = meas.q_WB;
  in.gyro_B_radps = meas.gyro_B_radps;
  in.q_d_WB = cmd.attitude();
  in.thrust_N = cmd.thrust_N;
  in.omega_d_Bd_radps = cmd.body_rate_ff_Bd_radps;
  in.omega_dot_d_Bd_radps2 = cmd.angular_accel_ff_Bd_radps2;
  Se3AttitudeOutput u;
  if (!law_.update(in, u)) return false;
  out.speed_rpm = allocation_.allocate(u.thrust_N, u.torque_B_Nm).speed_rpm;
  return true;
}

IndiAttitudeController::IndiAttitudeController(const IndiGains& gains, const VehicleParams& nominal,
                                               const RotorCurve& rotor)
    : law_(gains, nominal, rotor, kOnBoardPeriod_s) {}

bool IndiAttitudeController::step(const AttitudeMeasurement& meas, const AttitudeCommand& cmd, double dt_s,
                                  RotorSpeedCommand& out) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s) || !finite(meas) || !cmd.all_finite()) return false;
  IndiInput in;
  in.q_WB = meas.q_WB;
  in.gyro_B_radps = meas.gyro_B_radps;
  in.rotor_speed_rpm = meas.rotor_speed_rpm;  // telemetry (IndiAttitude::update rejects a non-finite one)
  in.q_d_WB = cmd.attitude();
  in.thrust_N = cmd.thrust_N;
  // Omega_d and its rate in the current body frame (Lee et al. 2010 eq 16's feed-forward terms).
  const BodyRateFeedForward ff = feedforward_in_body(meas.q_WB, cmd.attitude(), cmd.body_rate_ff_Bd_radps,
                                                     cmd.angular_accel_ff_Bd_radps2, meas.gyro_B_radps);
  in.omega_ff_B_radps = ff.omega_B_radps;
  in.omega_dot_ff_B_radps2 = ff.omega_dot_B_radps2;
  IndiOutput u;
  if (!law_.update(in, dt_s, u)) return false;
  out.speed_rpm = u.rotor_speed_rpm;
  return true;
}

}  // namespace quadfault::core::baselines
