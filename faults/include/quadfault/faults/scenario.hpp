#pragma once
// A scenario: what to fly, what goes wrong and when, and how to judge it (issue 4). Parsed from YAML
// by scenario_parser.hpp; flown through make_flight_model (scenario_flight.hpp). Every numeric
// field has a dotted name equal to its path in the file (scenario_parameters.hpp) for sweeps.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/fault_spec.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/metric_spec.hpp"
#include "quadfault/faults/tracking_spec.hpp"
#include "quadfault/faults/trajectory_specs.hpp"

namespace quadfault::faults {

/// Holds start_W_m until time_s, then target_W_m (the paper's step reference, Fig 7, 10, 12).
struct StepReferenceSpec {
  static constexpr std::string_view kType = "step";
  core::Vec3 start_W_m = core::Vec3::Zero();
  core::Vec3 target_W_m = core::Vec3::Zero();
  double time_s = 0.0;
  double yaw_rad = 0.0;
  template <class V>
  void visit(V& v) {
    v.vector("start_W_m", start_W_m, Need::required);
    v.vector("target_W_m", target_W_m, Need::required);
    v.number("time_s", time_s, Need::required);
    v.number("yaw_rad", yaw_rad, Need::optional);
  }
};

/// Holds start_W_m until start_s, moves to target_W_m at speed_mps, then holds (Fig 14).
struct RampReferenceSpec {
  static constexpr std::string_view kType = "ramp";
  core::Vec3 start_W_m = core::Vec3::Zero();
  core::Vec3 target_W_m = core::Vec3::Zero();
  double start_s = 0.0;
  double speed_mps = 0.0;
  double yaw_rad = 0.0;
  template <class V>
  void visit(V& v) {
    v.vector("start_W_m", start_W_m, Need::required);
    v.vector("target_W_m", target_W_m, Need::required);
    v.number("start_s", start_s, Need::required);
    v.number("speed_mps", speed_mps, Need::required);
    v.number("yaw_rad", yaw_rad, Need::optional);
  }
};

/// Holds start_W_m until start_s, then flies at velocity_W_mps (Fig 8's speed control).
struct VelocityReferenceSpec {
  static constexpr std::string_view kType = "velocity";
  core::Vec3 start_W_m = core::Vec3::Zero();
  core::Vec3 velocity_W_mps = core::Vec3::Zero();
  double start_s = 0.0;
  double yaw_rad = 0.0;
  template <class V>
  void visit(V& v) {
    v.vector("start_W_m", start_W_m, Need::required);
    v.vector("velocity_W_mps", velocity_W_mps, Need::required);
    v.number("start_s", start_s, Need::required);
    v.number("yaw_rad", yaw_rad, Need::optional);
  }
};

/// Holds position_W_m for the whole flight.
struct HoldReferenceSpec {
  static constexpr std::string_view kType = "hold";
  core::Vec3 position_W_m = core::Vec3::Zero();
  double yaw_rad = 0.0;
  template <class V>
  void visit(V& v) {
    v.vector("position_W_m", position_W_m, Need::required);
    v.number("yaw_rad", yaw_rad, Need::optional);
  }
};

using ReferenceSpec =
    std::variant<StepReferenceSpec, RampReferenceSpec, VelocityReferenceSpec, HoldReferenceSpec,
                 CircleReferenceSpec, Figure8ReferenceSpec, LissajousReferenceSpec, MinSnapReferenceSpec>;

/// Where the flight starts (plant::InitialState).
struct InitialSpec {
  core::Vec3 position_W_m = core::Vec3(0.0, 0.0, 1.0);  ///< centre of mass, world frame, Z up
  double yaw_rad = 0.0;
  bool on_ground = false;   ///< true: resting on the ground with the rotors at minimum speed
  template <class V>
  void visit(V& v) {
    v.vector("position_W_m", position_W_m, Need::required);
    v.number("yaw_rad", yaw_rad, Need::optional);
    v.flag("on_ground", on_ground, Need::required);
  }
};

/// Overrides of plant::LoopRates; an absent field keeps the plant's default.
struct RatesSpec {
  std::optional<double> physics_hz, mocap_hz, position_hz, attitude_hz, link_delay_s,
      rotor_time_constant_s;
  template <class V>
  void visit(V& v) {
    v.optional_number("physics_hz", physics_hz);
    v.optional_number("mocap_hz", mocap_hz);
    v.optional_number("position_hz", position_hz);
    v.optional_number("attitude_hz", attitude_hz);
    v.optional_number("link_delay_s", link_delay_s);
    v.optional_number("rotor_time_constant_s", rotor_time_constant_s);
  }
};

/// When a ground contact is a crash (plant::CrashLimits); absent: the plant's default.
struct CrashSpec {
  double impact_speed_mps = 1.0;
  template <class V>
  void visit(V& v) {
    v.number("impact_speed_mps", impact_speed_mps, Need::optional,
             {"m/s", Range::positive(), "a ground contact descending faster than this ends the flight crashed"});
  }
};

/// The on-board sensors' own dynamics (plant::SensorParams); absent: the plant's defaults.
struct SensorsSpec {
  double rotor_telemetry_time_constant_s = plant::SensorParams{}.rotor_telemetry_time_constant_s;
  template <class V>
  void visit(V& v) {
    v.number("rotor_telemetry_time_constant_s", rotor_telemetry_time_constant_s, Need::optional,
             {"s", Range::closed(0.0, 1.0), "first-order lag of the rotor-speed telemetry (0: the actual speeds)"});
  }
};

/// What the paper reports for one controller in this study (model.md section 6).
struct PaperResult {
  std::string text;                  ///< as the paper says it, e.g. "SSE 10 %"
  std::optional<double> sse_pct;     ///< the steady-state error it reports, % of the step
  std::optional<bool> inside_band;   ///< whether it claims the response settles inside the band
  /// "within 3 s": inside the band for good this long after the judged event (the disturbance
  /// onset, or the step when there is none); only with inside_band true.
  std::optional<double> within_s;
  /// "less vibration" than this registered controller in the same study (reports' vibration
  /// metric); empty: no such claim.
  std::string less_vibration_than;
  template <class V>
  void visit(V& v) {
    v.text("text", text, Need::required);
    v.optional_number("sse_pct", sse_pct);
    v.optional_flag("inside_band", inside_band);
    v.optional_number("within_s", within_s);
    v.text("less_vibration_than", less_vibration_than, Need::optional);
  }
};

struct PaperFigures {
  std::string figure;                           ///< e.g. "Fig 7a"
  std::string section;                          ///< e.g. "5.2"
  std::map<std::string, PaperResult> results;   ///< by registered controller name ("dob", "bs", "bs-hi")
};

struct Scenario {
  std::string name;               ///< unique id, e.g. "fig7a"
  std::string description;
  std::string source_file;        ///< the file it was parsed from (for messages)
  double duration_s = 0.0;        ///< (0, 600]
  std::uint64_t seed = 1;         ///< seeds the flight's generator (jitter, noise, turbulence)
  InitialSpec initial;
  ReferenceSpec reference;
  RatesSpec rates;
  std::optional<CrashSpec> crash;
  std::optional<SensorsSpec> sensors;
  std::vector<FaultSpec> faults;
  MetricSpec metric;  ///< the file's metric: block (resolve_metric completes it); unused for a trajectory
  std::optional<TrackingSpec> tracking;  ///< the file's tracking: block; required for a trajectory reference
  std::optional<PaperFigures> paper;
};

/// The first onset of any of s's faults after after_s; none when no fault starts after it.
[[nodiscard]] std::optional<double> first_fault_onset(const Scenario& s,
                                                      double after_s = -std::numeric_limits<double>::infinity());

/// s.metric placed on s's reference: step_time_s, initial and target from the reference's step on
/// the judged axis (its size from the file's step_m / step_mps, its direction from the reference),
/// fault_onset_s from settle_from_s when that comes after the step, else the first fault onset after
/// the step. Resolved per cell, since a sweep can move the reference.
[[nodiscard]] MetricSpec resolve_metric(const Scenario& s);

/// The tracking spec of s: its tracking: section (the defaults without one; a step study's vibration
/// window is then its metric window) with fault_onset_s the first fault's onset.
[[nodiscard]] TrackingSpec resolve_tracking(const Scenario& s);

/// True for the trajectory references (circle, figure8, lissajous, min_snap): judged by tracking:.
[[nodiscard]] bool is_trajectory(const ReferenceSpec& reference) noexcept;

/// Checks every value and the rules between them; throws InvalidParameter whose key is the full dotted
/// path ("faults[0].mass_kg").
void validate(const Scenario& scenario);

}  // namespace quadfault::faults
