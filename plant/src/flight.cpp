// The multi-rate closed loop of section 5.3.1 around either plant.
//
// Per physics step k (t = k dt), in this order:
//   1. every mocap_hz: motion capture samples the true pose (plus noise and sensor perturbations),
//      the ground station updates its velocity estimate (MotionCapture);
//   2. every position_hz: the ground-station position controller steps on the latest estimate and
//      sends its AttitudeCommand over the link (delay link_delay_s + sum of extra_delay_s; lost if
//      any LinkPerturbation says so; changed by their corrupt(); FIFO, see CommandLink);
//   3. every attitude_hz: the vehicle takes the packets that have arrived and the on-board attitude
//      controller steps on its measurement: the TRUE attitude (an ideal AHRS, quaternion and ZYX
//      Euler), the gyro and accelerometer (the plant's body rates and specific force) and the
//      rotor telemetry, then every SensorPerturbation's perturb_onboard, then the Euler rates the
//      gyro implies at the measured attitude (q' = W gyro). Its rotor command is held until its
//      next step;
//   4. every trace_decimation steps: a TraceSample of the state at t;
//   5. the VehicleCondition is reset to nominal, every VehiclePerturbation adds to it, the plant
//      steps, the new state is checked for divergence, the rotor telemetry takes the new speeds.
// Randomness: the streams of RandomStreams (flight_data.hpp), one per kind of perturbation.
#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <string>
#include <utility>

#include "flight_data.hpp"
#include "quadfault/core/detail/shown_text.hpp"
#include "quadfault/core/nominal_model.hpp"
#include "quadfault/plant/attitude_kinematics.hpp"
#include "quadfault/plant/bullet_plant.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/plant/reference_plant.hpp"
#include "quadfault/plant/rotor_model.hpp"

namespace quadfault::plant {
namespace {

using detail::FlightData;
using detail::TickPlan;

/// Every step's usual case in fewer operations than divergence(): |pos|^2 and |vel|^2 below 0.98 of
/// the limits squared (NaN and infinity fail the comparison; the margin covers the rounding of
/// norm() = sqrt(squaredNorm()) and of the squares) and a finite sum of R_WB and omega_B (an
/// infinity or NaN in either makes the sum non-finite). A state that passes is not diverged; one
/// that fails goes to divergence(), which decides and words the message.
class DivergenceScreen {
 public:
  explicit DivergenceScreen(const DivergenceLimits& limits) noexcept
      : distance2_m2_(kMargin * limits.max_distance_m * limits.max_distance_m),
        speed2_m2ps2_(kMargin * limits.max_speed_mps * limits.max_speed_mps) {}
  [[nodiscard]] bool clearly_within(const PlantState& s) const noexcept {
    return s.pos_W_m.squaredNorm() < distance2_m2_ && s.vel_W_mps.squaredNorm() < speed2_m2ps2_ &&
           std::isfinite(s.R_WB.sum() + s.omega_B_radps.sum());
  }

 private:
  static constexpr double kMargin = 0.98;
  double distance2_m2_, speed2_m2ps2_;
};

/// Why the state counts as diverged (non-finite or runaway), if it does; a flip is judged apart.
std::optional<std::string> divergence(const PlantState& s, const DivergenceLimits& limits) {
  if (!s.pos_W_m.allFinite() || !s.vel_W_mps.allFinite() || !s.R_WB.allFinite() ||
      !s.omega_B_radps.allFinite())
    return std::string("non-finite state");
  if (s.pos_W_m.norm() > limits.max_distance_m)
    return fmt::format("|pos| = {:.6g} m > max_distance_m = {:.6g}", s.pos_W_m.norm(), limits.max_distance_m);
  if (s.vel_W_mps.norm() > limits.max_speed_mps)
    return fmt::format("|vel| = {:.6g} m/s > max_speed_mps = {:.6g}", s.vel_W_mps.norm(), limits.max_speed_mps);
  return std::nullopt;
}

std::string flip_text(const PlantState& s) {
  return fmt::format("flipped: body Z axis points down (R_WB(2,2) = {:.6g})", s.R_WB(2, 2));
}

/// w of eq 18 as the plant knows it, over one physics step: the mean acceleration of the tracked
/// point, (v+ - v) / dt, minus the nominal drift F0 at the mean velocity (eq 10), minus the nominal
/// thrust acceleration of the command being executed, U1 / m along the body Z axis that the
/// commanded roll and pitch give at the true heading. Nominal = model.vehicle, which is what the
/// controllers of the registry are built with.
core::Vec3 true_disturbance(const core::VehicleParams& nominal, const core::Vec3& vel_before,
                            const core::Vec3& vel_after, double dt_s,
                            const core::AttitudeCommand& executing, double yaw_rad) noexcept {
  const core::Vec3 acc = (vel_after - vel_before) / dt_s;
  const core::Vec3 z_axis =
      rotation_from_euler(core::Vec3(executing.euler_rad().x(), executing.euler_rad().y(), yaw_rad)).col(2);
  return acc - core::nominal_drift_W_mps2(nominal, 0.5 * (vel_before + vel_after)) -
         executing.thrust_N / nominal.mass_kg * z_axis;
}

/// A loop that runs every `every` physics steps, from step 0: due() is k % every == 0 for the k-th
/// call, counted down instead of divided.
class Tick {
 public:
  explicit Tick(long every) noexcept : every_(every) {}
  /// Whether the loop runs at this step; call once per physics step.
  bool due() noexcept {
    if (left_ > 0) {
      --left_;
      return false;
    }
    left_ = every_ - 1;
    return true;
  }
  /// Whether it runs at the next step (after this step's due()).
  [[nodiscard]] bool due_next() const noexcept { return left_ == 0; }

 private:
  long every_;
  long left_ = 0;
};

/// One flight of `model` on `plant`: the steps 1-5 above, one function each. Every member function
/// that can end the flight returns false after setting the outcome.
template <class Plant>
class FlightLoop {
 public:
  FlightLoop(const FlightModel& model, Plant& plant, FlightData& data, core::PositionController& position,
             core::AttitudeController& attitude)
      : model_(model),
        ticks_(model),
        screen_(model.divergence),
        plant_(plant),
        data_(data),
        position_(position),
        attitude_(attitude) {}

  void run() {
    attitude_.reset();
    Tick mocap(ticks_.mocap_every), position(ticks_.position_every), attitude(ticks_.attitude_every),
        trace(ticks_.trace_every);
    for (long k = 0;; ++k) {
      const double t_s = static_cast<double>(k) * ticks_.dt_s;
      const PlantState& s = plant_.state();
      const bool mocap_tick = mocap.due(), position_tick = position.due(), attitude_tick = attitude.due(),
                 trace_tick = trace.due();
      // Euler angles only on the ticks that read them (three inverse trig calls).
      const core::Vec3 euler_rad =
          mocap_tick || attitude_tick || trace_tick ? euler_from_rotation(s.R_WB) : core::Vec3::Zero();
      if (mocap_tick) sample_motion_capture(k, t_s, s, euler_rad);
      if (position_tick && !step_ground_station(t_s)) return;
      if (attitude_tick && !step_vehicle(t_s, s, euler_rad)) return;
      if (trace_tick) record(t_s, s, euler_rad);
      if (k == ticks_.total_steps) break;
      if (!step_physics(k, t_s, trace.due_next())) return;
    }
    data_.result.end_time_s = static_cast<double>(ticks_.total_steps) * ticks_.dt_s;
    // Flipped but never reached the ground: the flip was the divergence.
    if (flip_) fail(FlightOutcome::diverged, flip_->first, flip_->second);
  }

 private:
  /// 1. Motion capture; its first sample also starts the position controller.
  void sample_motion_capture(long k, double t_s, const PlantState& s, const core::Vec3& euler_rad) {
    data_.mocap.sample(t_s, s.pos_W_m, euler_rad, data_.rng.sensors, data_.sensor_perturbations);
    if (k == 0) position_.reset(data_.mocap.measurement());
  }

  /// 2. The position controller, and its packet onto the link.
  bool step_ground_station(double t_s) {
    if (!position_.step(data_.mocap.measurement(), model_.reference->at(t_s), ticks_.position_dt_s,
                        data_.ground_command))
      return fail(FlightOutcome::controller_failed, t_s,
                  fmt::format("position controller '{}' failed at t = {:.6g} s", core::shown(position_.name()), t_s));
    double delay_s = model_.rates.link_delay_s;
    bool lost = false;
    core::AttitudeCommand packet = data_.ground_command;
    for (const auto& p : data_.link_perturbations) {
      delay_s += p->extra_delay_s(t_s, data_.rng.link);
      lost = p->lost(t_s, data_.rng.link) || lost;
      p->corrupt(t_s, data_.rng.link, packet);
    }
    if (!lost) data_.link.send(t_s, delay_s, packet);
    return true;
  }

  /// 3. The packets that have arrived, and the attitude controller on its measurement.
  bool step_vehicle(double t_s, const PlantState& s, const core::Vec3& euler_rad) {
    data_.link.deliver(t_s);
    core::AttitudeMeasurement meas;
    meas.euler_rad = euler_rad;
    meas.q_WB = Eigen::Quaterniond(s.R_WB);
    meas.gyro_B_radps = s.omega_B_radps;
    meas.specific_force_B_mps2 = s.specific_force_B_mps2;
    meas.rotor_speed_rpm = data_.telemetry.speed_rpm();
    for (const auto& p : data_.sensor_perturbations) p->perturb_onboard(t_s, data_.rng.imu, meas);
    meas.euler_rate_radps = euler_rates_from_body_rates(meas.euler_rad, meas.gyro_B_radps);
    if (!attitude_.step(meas, data_.link.current(), ticks_.attitude_dt_s, data_.rotor_cmd))
      return fail(FlightOutcome::controller_failed, t_s,
                  fmt::format("attitude controller '{}' failed at t = {:.6g} s", core::shown(attitude_.name()), t_s));
    // A NaN speed is no command at all (an infinite one saturates like any other): the plants
    // would read it differently (Bullet's state goes non-finite, the reference plant's rotor stops).
    if (data_.rotor_cmd.speed_rpm.hasNaN())
      return fail(FlightOutcome::controller_failed, t_s,
                  fmt::format("attitude controller '{}' returned a rotor speed that is not a number at t = {:.6g} s",
                              core::shown(attitude_.name()), t_s));
    return true;
  }

  /// 4. One trace sample of the state at t_s.
  void record(double t_s, const PlantState& s, const core::Vec3& euler_rad) {
    TraceSample& sample = data_.result.trace.emplace_back();
    sample.t_s = t_s;
    sample.ref_pos_W_m = model_.reference->at(t_s).pos_W_m;
    sample.pos_W_m = s.pos_W_m;
    sample.vel_W_mps = s.vel_W_mps;
    sample.euler_rad = euler_rad;
    sample.rotor_speed_rpm = s.rotor_speed_rpm;
    sample.dist_est_W_mps2 = position_.disturbance_estimate_W_mps2();
    sample.dist_true_W_mps2 = data_.dist_true_W_mps2;
    sample.command = CommandSample::of(data_.link.current());
    sample.mocap_age_s = data_.mocap.age_s(t_s);
  }

  /// 5. The faults' condition, one physics step, the divergence check, and eq 18's w over the step
  /// when the next step is traced.
  bool step_physics(long k, double t_s, bool next_is_traced) {
    const PlantState& s = plant_.state();
    if (!data_.vehicle_perturbations.empty()) {  // without any, the condition stays nominal
      data_.condition = VehicleCondition{};
      const PerturbationContext ctx{t_s, ticks_.dt_s, s.pos_W_m, s.vel_W_mps, s.rotor_speed_rpm};
      for (const auto& p : data_.vehicle_perturbations) p->apply(ctx, data_.rng.vehicle, data_.condition);
    }
    const core::Vec3 vel_before = s.vel_W_mps;
    const double yaw_before_rad = next_is_traced ? std::atan2(s.R_WB(1, 0), s.R_WB(0, 0)) : 0.0;
    plant_.step(data_.rotor_cmd.speed_rpm, data_.condition);

    const double end_s = static_cast<double>(k + 1) * ticks_.dt_s;
    const PlantState& after = plant_.state();
    if (!screen_.clearly_within(after)) {
      if (auto why = divergence(after, model_.divergence))
        return fail(FlightOutcome::diverged, end_s, fmt::format("diverged at t = {:.6g} s: {}", end_s, *why));
    }
    data_.telemetry.update(plant_.state().rotor_speed_rpm);
    if (!judge_ground(end_s, after, -vel_before.z())) return false;
    if (next_is_traced)
      data_.dist_true_W_mps2 = true_disturbance(model_.vehicle, vel_before, plant_.state().vel_W_mps, ticks_.dt_s,
                                              data_.link.current(), yaw_before_rad);
    return true;
  }

  /// Crash detection (CrashLimits) and the flip rule: a ground contact while descending faster
  /// than the limit, or after a flip, ends the flight crashed; a flip without a ground ends it
  /// diverged at once, with a ground the flight goes on to the impact it leads to.
  /// Every step's usual case (no contact, not flipped) returns at once; the rest is judge_contact_or_flip.
  bool judge_ground(double end_s, const PlantState& after, double descent_mps) {
    if (!after.ground_contact && !(after.R_WB(2, 2) < 0.0)) return true;
    return judge_contact_or_flip(end_s, after, descent_mps);
  }

  [[gnu::noinline]] bool judge_contact_or_flip(double end_s, const PlantState& after, double descent_mps) {
    if (after.ground_contact && (descent_mps > model_.crash.impact_speed_mps || flip_)) {
      data_.result.impact = Impact{end_s, descent_mps};
      return fail(FlightOutcome::crashed, end_s,
                  fmt::format("crashed at t = {:.6g} s: hit the ground at {:.3f} m/s{}", end_s, descent_mps,
                              flip_ ? " after a flip" : fmt::format(" (> impact_speed_mps = {:.6g})",
                                                                    model_.crash.impact_speed_mps)));
    }
    if (after.R_WB(2, 2) < 0.0 && !flip_) {
      const std::string why = fmt::format("diverged at t = {:.6g} s: {}", end_s, flip_text(after));
      if (!model_.ground_enabled) return fail(FlightOutcome::diverged, end_s, why);
      flip_.emplace(end_s, why + "; never reached the ground");
    }
    return true;
  }

  bool fail(FlightOutcome outcome, double end_time_s, std::string message) {
    data_.result.outcome = outcome;
    data_.result.end_time_s = end_time_s;
    data_.result.message = std::move(message);
    return false;
  }

  const FlightModel& model_;
  const TickPlan ticks_;
  const DivergenceScreen screen_;
  Plant& plant_;
  FlightData& data_;
  core::PositionController& position_;
  core::AttitudeController& attitude_;
  std::optional<std::pair<double, std::string>> flip_;  ///< when the vehicle flipped, and the message
};

/// The plant's configuration and starting state, and the command the vehicle starts holding.
struct Start {
  PlantConfig plant;
  PlantInitialState state;
  core::AttitudeCommand command;
};

Start start_of(const FlightModel& model) {
  Start start;
  start.plant.vehicle = model.vehicle;
  start.plant.rotor = model.rotor;
  start.plant.dt_s = 1.0 / model.rates.physics_hz;
  start.plant.rotor_time_constant_s = model.rates.rotor_time_constant_s;
  start.plant.ground_enabled = model.ground_enabled;
  start.state.pos_W_m = model.initial.pos_W_m;
  start.state.yaw_rad = model.initial.yaw_rad;
  double hold_thrust_N = 0.0;
  if (model.initial.on_ground) {
    start.state.pos_W_m.z() = kBodyHalfHeight_m;
    start.state.rotor_speed_rpm.setConstant(model.rotor.min_speed_rpm);
  } else {
    start.state.rotor_speed_rpm.setConstant(
        model.rotor.hover_speed_rpm(model.vehicle.mass_kg, model.vehicle.gravity_mps2));
    hold_thrust_N = model.vehicle.mass_kg * model.vehicle.gravity_mps2;
  }
  start.command = core::AttitudeCommand::from_euler(core::Vec3(0.0, 0.0, model.initial.yaw_rad), hold_thrust_N);
  return start;
}

template <class Plant>
FlightResult fly_on(const FlightModel& model, const Start& start, core::PositionController& position,
                    core::AttitudeController& attitude) {
  Plant plant(start.plant, start.state);
  FlightData data(model, start.command, plant.state().rotor_speed_rpm);
  FlightLoop<Plant>(model, plant, data, position, attitude).run();
  if (const std::size_t dropped = data.link.dropped(); dropped > 0) {
    // Not a fault's loss: the buffer was full (a link fault that delays more than it says).
    std::string& message = data.result.message;
    message += fmt::format("{}{} packets dropped: more in flight than the link's buffer of {}", message.empty() ? "" : "; ",
                           dropped, data.link.capacity());
  }
  return std::move(data.result);
}

}  // namespace

FlightResult fly(const FlightModel& model, core::PositionController& position,
                 core::AttitudeController& attitude) {
  model.validate();
  const Start start = start_of(model);
  switch (model.plant) {
    case PlantKind::reference: return fly_on<ReferencePlant>(model, start, position, attitude);
    case PlantKind::bullet: break;
  }
  return fly_on<BulletPlant>(model, start, position, attitude);
}

}  // namespace quadfault::plant
