#include "quadfault/faults/scenario.hpp"

#include "quadfault/faults/detail/field_checks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/names.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/faults/detail/vector_checks.hpp"
#include "quadfault/plant/perturbation.hpp"
#include "quadfault/plant/plant_state.hpp"

namespace quadfault::faults {

namespace {

/// Runs check(); an InvalidParameter it throws gets prefix in front of its key.
template <class F>
void within(const std::string& prefix, F&& check) {
  try {
    check();
  } catch (const InvalidParameter& e) {
    throw e.within(prefix);
  }
}

void validate_name(const std::string& name) {
  if (const auto problem = core::name_problem(name)) throw InvalidParameter("name", name, *problem);
}

void validate_reference(const ReferenceSpec& reference, double duration_s) {
  struct Check {
    double duration_s;
    void operator()(const StepReferenceSpec& r) const {
      require_within_reach("start_W_m", r.start_W_m);
      require_within_reach("target_W_m", r.target_W_m);
      validate_time("time_s", r.time_s, duration_s);
      require_finite("yaw_rad", r.yaw_rad);
    }
    void operator()(const RampReferenceSpec& r) const {
      require_within_reach("start_W_m", r.start_W_m);
      require_within_reach("target_W_m", r.target_W_m);
      if (!((r.target_W_m - r.start_W_m).norm() > 0.0))
        throw InvalidParameter("target_W_m", vector_text(r.target_W_m), "must differ from start_W_m");
      validate_time("start_s", r.start_s, duration_s);
      require_in_range("speed_mps", r.speed_mps, 1e-3, 20.0);
      require_finite("yaw_rad", r.yaw_rad);
    }
    void operator()(const VelocityReferenceSpec& r) const {
      require_within_reach("start_W_m", r.start_W_m);
      require_norm_at_most("velocity_W_mps", r.velocity_W_mps, 20.0);
      validate_time("start_s", r.start_s, duration_s);
      require_finite("yaw_rad", r.yaw_rad);
      // Where it leads by the end of the flight (start + v (duration - start_s)) stays within reach.
      const core::Vec3 end_W_m = r.start_W_m + r.velocity_W_mps * (duration_s - r.start_s);
      if (!(end_W_m.norm() <= reference_reach_m()))
        throw InvalidParameter("velocity_W_mps", vector_text(r.velocity_W_mps),
                               fmt::format("leads to {} by the end of the flight, beyond {} m of the origin (where a "
                                           "flight counts as diverged)",
                                           vector_text(end_W_m), number_text(reference_reach_m())));
    }
    void operator()(const HoldReferenceSpec& r) const {
      require_within_reach("position_W_m", r.position_W_m);
      require_finite("yaw_rad", r.yaw_rad);
    }
    // Local classes take no member templates: one line per trajectory type.
    void operator()(const CircleReferenceSpec& r) const { validate_trajectory(r, duration_s); }
    void operator()(const Figure8ReferenceSpec& r) const { validate_trajectory(r, duration_s); }
    void operator()(const LissajousReferenceSpec& r) const { validate_trajectory(r, duration_s); }
    void operator()(const MinSnapReferenceSpec& r) const { validate_trajectory(r, duration_s); }
  };
  std::visit(Check{duration_s}, reference);
}

void validate_rates(const RatesSpec& rates) {
  const std::pair<std::string_view, const std::optional<double>*> rate_fields[] = {
      {"physics_hz", &rates.physics_hz}, {"mocap_hz", &rates.mocap_hz},
      {"position_hz", &rates.position_hz}, {"attitude_hz", &rates.attitude_hz}};
  for (const auto& [key, value] : rate_fields)
    if (*value) require_in_range(key, **value, 1.0, 1e5);
  if (rates.link_delay_s) require_in_range("link_delay_s", *rates.link_delay_s, 0.0, 1.0);
  if (rates.rotor_time_constant_s) {
    require_positive("rotor_time_constant_s", *rates.rotor_time_constant_s);  // eq 2 divides by it
    require_in_range("rotor_time_constant_s", *rates.rotor_time_constant_s, 0.0, 1.0);
  }
}

/// The dotted scenario key of a plant validation message "Owner.field = value: rule" (or
/// "Owner.field: rule"): LoopRates fields are rates.*, InitialState fields initial.*.
std::string scenario_key_of(std::string_view message) {
  const std::string_view head = message.substr(0, message.find_first_of(" :"));
  const auto dot = head.find('.');
  if (dot == std::string_view::npos) return "";
  const std::string_view owner = head.substr(0, dot), field = head.substr(dot + 1);
  if (owner == "LoopRates") return "rates." + std::string(field);
  if (owner == "InitialState") return "initial." + std::string(field);
  if (owner == "CrashLimits") return "crash." + std::string(field);
  if (owner == "SensorParams") return "sensors." + std::string(field);
  if (owner == "FlightModel" && field == "duration_s") return "duration_s";
  return "";
}

/// Runs a check of the plant's own rules (e.g. every loop rate divides physics_hz); a failure is
/// the scenario's InvalidParameter, at the scenario's key.
template <class Check>
void as_scenario_rule(const Check& check) {
  try {
    check();
  } catch (const InvalidParameter& e) {
    throw InvalidParameter(scenario_key_of(e.what()), e.value(), e.what());
  } catch (const std::invalid_argument& e) {
    throw InvalidParameter(scenario_key_of(e.what()), "", e.what());
  }
}

/// One set of rules (issue 11): whatever this reader accepts, the flight set-up accepts.
void validate_flight_setup(const Scenario& s) {
  as_scenario_rule([&] { make_flight_model(s).validate(); });
}

/// A loop a fault of some kind acts on: its ticks are the only times the fault is asked.
struct ActingLoop {
  std::string_view tick, rate_key;  ///< "physics step", "physics_hz"
  double hz;
};

/// The loops a fault acts on, from its perturbation's interface (plant/perturbation.hpp): a vehicle
/// fault on the physics steps, a link fault on the radio packets (one per position-controller
/// step), a sensor fault on the stream its parameters state (sensor_stream.hpp).
template <class Params>
std::vector<ActingLoop> acting_loops(const plant::LoopRates& rates) {
  using Perturbation = typename Params::Perturbation;
  if constexpr (std::is_base_of_v<plant::VehiclePerturbation, Perturbation>) {
    return {{"physics step", "physics_hz", rates.physics_hz}};
  } else if constexpr (std::is_base_of_v<plant::LinkPerturbation, Perturbation>) {
    return {{"radio packet", "position_hz", rates.position_hz}};
  } else {
    std::vector<ActingLoop> loops;
    if (perturbs_mocap(Params::kStream)) loops.push_back({"motion-capture sample", "mocap_hz", rates.mocap_hz});
    if (perturbs_onboard(Params::kStream)) loops.push_back({"attitude step", "attitude_hz", rates.attitude_hz});
    return loops;
  }
}

/// A fault's window [onset_s, end_s), within the flight, holds at least one tick of a loop it acts
/// on: a window between two ticks, or after the flight's last one, is as empty as one with end_s =
/// onset_s, and its fault would never act, while its onset still times the recovery. The flight's
/// last tick is at duration_s (the loops run at the last step too), kept by half a physics step of
/// rounding.
template <class Params>
void require_an_acting_tick(const Schedule& schedule, const plant::LoopRates& rates, double duration_s) {
  const double flight_end_s = duration_s + 0.5 / rates.physics_hz;
  const double to_s = schedule.end_s ? std::min(*schedule.end_s, flight_end_s) : flight_end_s;
  std::vector<std::string> none;
  for (const ActingLoop& loop : acting_loops<Params>(rates)) {
    if (rates.ticks_within(loop.hz, schedule.onset_s, to_s)) return;
    none.push_back(fmt::format("{} (one every {} s at {} {})", loop.tick, number_text(1.0 / loop.hz), loop.rate_key,
                               number_text(loop.hz)));
  }
  const std::string key = schedule.end_s ? "end_s" : "onset_s";
  const double value = schedule.end_s ? *schedule.end_s : schedule.onset_s;
  throw InvalidParameter(key, number_text(value),
                         fmt::format("the window from onset_s ({}) to {} holds no {}: the fault would never act",
                                     number_text(schedule.onset_s),
                                     schedule.end_s && *schedule.end_s <= flight_end_s
                                         ? "end_s"
                                         : fmt::format("the flight's end (duration_s {})", number_text(duration_s)),
                                     fmt::join(none, " nor ")));
}

/// The largest steady-state error a paper's figure can state, % of the step: ten times the step.
constexpr double kMaxPaperSse_pct = 1000.0;

void validate_paper(const PaperFigures& paper, double duration_s) {
  const std::vector<std::string> known = core::controller_names();
  for (const auto& [controller, result] : paper.results) {
    if (std::find(known.begin(), known.end(), controller) == known.end()) {
      std::string names;
      for (const auto& n : known) names += (names.empty() ? "" : ", ") + n;
      throw InvalidParameter(fmt::format("results.{}", controller), controller,
                         fmt::format("is not a registered controller ({})", names));
    }
    if (result.sse_pct) require_in_range(fmt::format("results.{}.sse_pct", controller), *result.sse_pct, 0.0, kMaxPaperSse_pct);
    if (result.within_s) {
      require_positive(fmt::format("results.{}.within_s", controller), *result.within_s);
      // The time after an event of the flight: no longer than the flight.
      if (*result.within_s > duration_s)
        throw InvalidParameter(fmt::format("results.{}.within_s", controller), number_text(*result.within_s),
                               fmt::format("is longer than the flight (duration_s = {})", number_text(duration_s)));
      if (result.inside_band != true)
        throw InvalidParameter(fmt::format("results.{}.within_s", controller), number_text(*result.within_s),
                               "a time to reach the band needs inside_band: true");
    }
    const std::string& rival = result.less_vibration_than;
    if (!rival.empty() && (rival == controller || std::find(known.begin(), known.end(), rival) == known.end()))
      throw InvalidParameter(fmt::format("results.{}.less_vibration_than", controller), rival,
                             "must name another registered controller");
  }
}

}  // namespace

bool is_trajectory(const ReferenceSpec& reference) noexcept {
  return std::holds_alternative<CircleReferenceSpec>(reference) || std::holds_alternative<Figure8ReferenceSpec>(reference) ||
         std::holds_alternative<LissajousReferenceSpec>(reference) || std::holds_alternative<MinSnapReferenceSpec>(reference);
}

void validate(const Scenario& s) {
  validate_name(s.name);
  require_finite("duration_s", s.duration_s);
  if (!(s.duration_s > 0.0 && s.duration_s <= 600.0))
    throw InvalidParameter("duration_s", number_text(s.duration_s), "must be in (0, 600] s");
  within("initial.", [&] {
    require_within_reach("position_W_m", s.initial.position_W_m);
    require_finite("yaw_rad", s.initial.yaw_rad);
    // Below its half height the body box starts inside the ground (z = 0), where the two plants
    // resolve the overlap differently; on_ground: true places it on the ground instead.
    if (!s.initial.on_ground && s.initial.position_W_m.z() < plant::kBodyHalfHeight_m)
      throw InvalidParameter("position_W_m", vector_text(s.initial.position_W_m),
                             fmt::format("z must be >= {} m, the body's half height above the ground, unless on_ground: true",
                                         number_text(plant::kBodyHalfHeight_m)));
  });
  within("reference.", [&] { validate_reference(s.reference, s.duration_s); });
  within("rates.", [&] { validate_rates(s.rates); });
  if (s.crash) within("crash.", [&] { require_documented_fields(*s.crash); });
  if (s.sensors) within("sensors.", [&] { require_documented_fields(*s.sensors); });
  const plant::LoopRates rates = make_loop_rates(s.rates);
  as_scenario_rule([&] { rates.validate(); });  // before the faults: their windows are checked against its ticks
  int payloads = 0;
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    within(fmt::format("faults[{}].", i), [&] {
      std::visit([&](const auto& f) {
        f.validate(s.duration_s);
        require_an_acting_tick<std::decay_t<decltype(f)>>(f.schedule, rates, s.duration_s);
      }, s.faults[i]);
    });
    if (std::holds_alternative<PayloadStepParams>(s.faults[i]) &&
        ++payloads > plant::VehicleCondition::kMaxAttached)
      throw InvalidParameter(fmt::format("faults[{}].type", i), "payload_step",
                         fmt::format("more than {} payloads (VehicleCondition::kMaxAttached)",
                                     plant::VehicleCondition::kMaxAttached));
  }
  if (!is_trajectory(s.reference)) within("metric.", [&] { s.metric.validate(s.duration_s); });
  if (s.tracking) within("tracking.", [&] { s.tracking->validate(s.duration_s); });
  if (s.paper) within("paper.", [&] { validate_paper(*s.paper, s.duration_s); });
  validate_flight_setup(s);
}

}  // namespace quadfault::faults
