#pragma once
// The record of one flight: what reports/ turns into metrics and plots.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadfault/core/types.hpp"

namespace quadfault::plant {

/// The command a trace records: its ZYX Euler form and thrust (the trace CSV's cmd_* columns).
struct CommandSample {
  double roll_rad = 0.0;   ///< phi_d
  double pitch_rad = 0.0;  ///< theta_d
  double yaw_rad = 0.0;    ///< psi_d
  double thrust_N = 0.0;   ///< U1
  [[nodiscard]] static CommandSample of(const core::AttitudeCommand& c) noexcept {
    return {c.euler_rad().x(), c.euler_rad().y(), c.euler_rad().z(), c.thrust_N};
  }
};

/// One recorded instant of a flight (world frame, Z up).
struct TraceSample {
  double t_s = 0.0;
  core::Vec3 ref_pos_W_m = core::Vec3::Zero();      ///< y_r(t)
  core::Vec3 pos_W_m = core::Vec3::Zero();          ///< true position of the centre of mass
  core::Vec3 vel_W_mps = core::Vec3::Zero();        ///< true velocity
  core::Vec3 euler_rad = core::Vec3::Zero();        ///< true (phi, theta, psi)
  /// Actual rotor speeds (after the lag). Unaligned: an aligned Vec4 would make the sample 16-byte
  /// aligned and pad it from 216 to 224 bytes, 8 KB per 1000 samples of every trace.
  Eigen::Matrix<double, 4, 1, Eigen::DontAlign> rotor_speed_rpm = core::Vec4::Zero();
  core::Vec3 dist_est_W_mps2 = core::Vec3::Zero();  ///< the observer's w~ (zero without observer)
  /// The lumped disturbance as the plant knows it: the true acceleration minus F0(v) minus the
  /// commanded thrust U1/m along the commanded body axis (exact rotation). Eq 18's w also holds the
  /// small-angle error of G0 (eq 9), which this leaves out: about 0.2 m/s^2 laterally at 0.5 rad.
  core::Vec3 dist_true_W_mps2 = core::Vec3::Zero();
  CommandSample command;                             ///< last command the vehicle received
  /// Age of the motion-capture sample the ground station's estimate rests on (0 when a sample
  /// arrived at t_s; it grows through a dropout, when the ground station's state is stale).
  double mocap_age_s = 0.0;
};

enum class FlightOutcome {
  completed,          ///< flew the whole duration
  diverged,           ///< the state became non-finite or absurd; the trace ends there
  controller_failed,  ///< a controller step reported failure
  crashed,            ///< hit the ground faster than CrashLimits::impact_speed_mps (or upside down); the trace ends there
  error,              ///< never set by a flight: a runner's cell that threw while being set up, flown or judged
};

[[nodiscard]] std::string_view to_string(FlightOutcome outcome) noexcept;

/// The ground contact that ended a crashed flight.
struct Impact {
  double t_s = 0.0;        ///< end of the physics step in which the vehicle touched the ground
  double speed_mps = 0.0;  ///< descent speed -v_z of the body origin at the start of that step
};

struct FlightResult {
  std::vector<TraceSample> trace;
  FlightOutcome outcome = FlightOutcome::completed;
  std::string message;      ///< why the flight ended early; empty when completed
  double end_time_s = 0.0;  ///< time the flight ended
  std::optional<Impact> impact;  ///< set exactly when outcome == crashed
};

}  // namespace quadfault::plant
