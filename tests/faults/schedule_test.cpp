// Issue 4: each fault starts at its scheduled time to within one physics step and ends when told.
// Every fault type is built as the plant gets it (install into a FlightModel) and probed one physics
// step before its onset, at it, one step before its end and at it.
#include <gtest/gtest.h>

#include "fault_probe.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/fault_spec.hpp"
#include "quadfault/faults/scenario_parser.hpp"

namespace quadfault::faults {
namespace {

using testing::condition_at;
using testing::differs_from_nominal;
using testing::kPhysicsDt_s;
using testing::rotor_failure_fields_set;

constexpr double kOnset_s = 3.0;
constexpr double kEnd_s = 7.5;

/// A scenario holding one fault, written in YAML: the registered type's own example.
std::string scenario_with(std::string_view fault_yaml) {
  return "name: probe\nduration_s: 20\nseed: 1\ninitial: {position_W_m: [0, 0, 1], on_ground: false}\n"
         "reference: {type: hold, position_W_m: [0, 0, 1]}\n"
         "metric: {axis: z, step_m: 1.0, window_from_s: 10, window_to_s: 20}\n"
         "faults:\n  - " + std::string(fault_yaml) + "\n";
}

/// One fault of every registered type, each parsed from its kExample and rescheduled to
/// [kOnset_s, kEnd_s): a type registered in faults/CMakeLists.txt is probed without a line here.
std::vector<FaultSpec> one_of_each() {
  std::vector<FaultSpec> specs;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (specs.push_back(parse_scenario_text(scenario_with(std::variant_alternative_t<I, FaultSpec>::kExample),
                                         std::variant_alternative_t<I, FaultSpec>::kType)
                         .faults.at(0)),
     ...);
  }(std::make_index_sequence<std::variant_size_v<FaultSpec>>{});
  for (FaultSpec& spec : specs) std::visit([](auto& f) { f.schedule = Schedule{kOnset_s, kEnd_s}; }, spec);
  return specs;
}

/// Whether two on-board measurements are the same in every field.
bool same(const core::AttitudeMeasurement& a, const core::AttitudeMeasurement& b) {
  return a.euler_rad == b.euler_rad && a.euler_rate_radps == b.euler_rate_radps && a.q_WB.coeffs() == b.q_WB.coeffs() &&
         a.gyro_B_radps == b.gyro_B_radps && a.specific_force_B_mps2 == b.specific_force_B_mps2 &&
         a.rotor_speed_rpm == b.rotor_speed_rpm && a.rotor_speed_age_s == b.rotor_speed_age_s;
}

/// Whether the single sensor perturbation installed in model changes a motion-capture sample at t_s:
/// two samples of different poses (a freeze shows only in the second), or drops it.
bool mocap_acts_at(const plant::FlightModel& model, double t_s) {
  std::mt19937_64 rng(7);
  const auto sensor = model.sensor_faults.front()();
  core::Vec3 pos = core::Vec3::Zero(), euler = core::Vec3::Zero();
  sensor->perturb(t_s, rng, pos, euler);
  const core::Vec3 moved(1.0, 1.0, 1.0);
  core::Vec3 pos2 = moved, euler2 = moved;
  sensor->perturb(t_s, rng, pos2, euler2);
  return !pos.isZero(0.0) || !euler.isZero(0.0) || pos2 != moved || euler2 != moved || sensor->drops_sample(t_s);
}

/// Whether it changes the on-board measurement at t_s: twice with different readings, a held
/// report (telemetry dropout) shows only in the second.
bool onboard_acts_at(const plant::FlightModel& model, double t_s) {
  std::mt19937_64 rng(7);
  const auto onboard = model.sensor_faults.front()();
  const core::AttitudeMeasurement at_rest;
  core::AttitudeMeasurement read = at_rest;
  onboard->perturb_onboard(t_s, rng, read);
  core::AttitudeMeasurement turning = at_rest;
  turning.gyro_B_radps = turning.specific_force_B_mps2 = core::Vec3(1.0, 1.0, 1.0);
  turning.rotor_speed_rpm = core::Vec4::Constant(3000.0);
  core::AttitudeMeasurement read2 = turning;
  onboard->perturb_onboard(t_s, rng, read2);
  return !same(read, at_rest) || !same(read2, turning);
}

/// Whether the single perturbation installed in model acts at t_s (a fresh instance of it).
bool acts_at(const plant::FlightModel& model, double t_s) {
  std::mt19937_64 rng(7);
  if (!model.vehicle_faults.empty()) {
    const plant::VehicleCondition c = condition_at(*model.vehicle_faults.front()(), t_s, core::Vec3(0.0, 0.0, 0.85));
    if (rotor_failure_fields_set(c) && !c.rotor_failures)
      ADD_FAILURE() << "at t = " << t_s << " s it sets a rotor's limit, lag or forced speed without rotor_failures = "
                       "true: the plants ignore those fields then";
    return differs_from_nominal(c);
  }
  if (!model.link_faults.empty()) {
    // Up to 200 packets at t_s: a random loss or corruption (burst loss, garbage) shows in one of
    // them (the examples' 5 % corruption misses all 200 with probability 0.95^200 = 4e-5, the burst
    // loss's p = 0.086 with 2e-8); a fault out of schedule draws nothing and changes nothing.
    const auto link = model.link_faults.front()();
    for (int k = 0; k < 200; ++k) {
      core::AttitudeCommand packet;
      link->corrupt(t_s, rng, packet);
      const bool corrupted = !packet.euler_rad().isZero(0.0) || packet.thrust_N != 0.0;
      if (link->extra_delay_s(t_s, rng) > 0.0 || link->lost(t_s, rng) || corrupted) return true;
    }
    return false;
  }
  if (model.sensor_faults.empty()) {
    ADD_FAILURE() << "no perturbation installed";
    return false;
  }
  return mocap_acts_at(model, t_s) || onboard_acts_at(model, t_s);
}

TEST(Schedule, ActiveFromOnsetInclusiveToEndExclusive) {
  const Schedule s{kOnset_s, kEnd_s};
  EXPECT_FALSE(s.active(kOnset_s - kPhysicsDt_s));
  EXPECT_TRUE(s.active(kOnset_s));
  EXPECT_TRUE(s.active(kEnd_s - kPhysicsDt_s));
  EXPECT_FALSE(s.active(kEnd_s));
  const Schedule open{kOnset_s, std::nullopt};
  EXPECT_TRUE(open.active(1e6));
}

TEST(Schedule, EveryFaultTypeStartsAndEndsWithinOnePhysicsStep) {
  const std::vector<FaultSpec> specs = one_of_each();
  ASSERT_EQ(specs.size(), std::variant_size_v<FaultSpec>);
  for (const FaultSpec& spec : specs) {
    SCOPED_TRACE(std::string(type_of(spec)));
    plant::FlightModel config;
    install(spec, config);
    // Acting starts at onset_s (the first physics step at or after it) and ends at end_s.
    EXPECT_FALSE(acts_at(config, 0.0)) << "acts before its onset";
    EXPECT_FALSE(acts_at(config, kOnset_s - kPhysicsDt_s)) << "acts one physics step before its onset";
    EXPECT_TRUE(acts_at(config, kOnset_s))
        << "kExample changes no VehicleCondition field, link packet or measurement at its onset_s (a fault that "
           "grows from no effect needs an example that starts with a step)";
    EXPECT_TRUE(acts_at(config, kEnd_s - kPhysicsDt_s)) << "stops before its end_s";
    EXPECT_FALSE(acts_at(config, kEnd_s)) << "still acts at its end_s";
  }
}

// A sensor fault's kStream is the stream it perturbs: the scenario reader checks its window against
// that stream's ticks only, so a stream it leaves out must be one it never changes, and the one it
// names one it changes (at its kExample's onset).
TEST(Schedule, EverySensorFaultPerturbsTheStreamItStates) {
  for (const FaultSpec& spec : one_of_each()) {
    std::visit(
        [&](const auto& fault) {
          using Params = std::decay_t<decltype(fault)>;
          if constexpr (requires { Params::kStream; }) {
            SCOPED_TRACE(std::string(Params::kType));
            plant::FlightModel config;
            install(spec, config);
            EXPECT_EQ(mocap_acts_at(config, kOnset_s), perturbs_mocap(Params::kStream));
            EXPECT_EQ(onboard_acts_at(config, kOnset_s), perturbs_onboard(Params::kStream));
          }
        },
        spec);
  }
}

TEST(Schedule, RejectsImpossibleTimes) {
  EXPECT_THROW((Schedule{-1.0, std::nullopt}.validate(10.0)), InvalidParameter);
  EXPECT_THROW((Schedule{3.0, 3.0}.validate(10.0)), InvalidParameter);
  EXPECT_THROW((Schedule{3.0, 2.0}.validate(10.0)), InvalidParameter);
  EXPECT_THROW((Schedule{11.0, std::nullopt}.validate(10.0)), InvalidParameter);
  EXPECT_NO_THROW((Schedule{3.0, 4.0}.validate(10.0)));
  try {
    Schedule{3.0, 2.0}.validate(10.0);
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.key(), "end_s");
    EXPECT_EQ(e.value(), "2");
  }
}

}  // namespace
}  // namespace quadfault::faults
