// The scenario format: a complete file reads back field by field, errors have the promised form.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/faults/scenario_parser.hpp"
#include "thrown.hpp"

namespace quadfault::faults {
namespace {

constexpr const char* kFull = R"(name: full
description: every section
duration_s: 12
seed: 42
initial: {position_W_m: [0.5, 0, 1], yaw_rad: 0.1, on_ground: false}
reference: {type: ramp, start_W_m: [0.5, 0, 1], target_W_m: [-0.25, 0, 1], start_s: 1, speed_mps: 0.25}
rates: {physics_hz: 2000, link_delay_s: 0.06}
faults:
  - {type: payload_step, onset_s: 3, end_s: 8, mass_kg: 0.1, offset_B_m: [0, 0, -0.02]}
  - {type: rotor_damage, onset_s: 2, rotor_index: 3, loss_fraction: 0.2, imbalance_N: 0.5}
  - {type: rotor_damage, onset_s: 2, loss_fraction: 0.05}
  - {type: fan_wind, onset_s: 0, ramp_up_s: 1.5}
  - {type: drag_board, onset_s: 0, multiplier: 2}
  - type: uniform_wind
    onset_s: 3
    wind_W_mps: [-4, 0, 0]
    ramp_s: 0.5
    turbulence: {intensity_mps: 0.3, length_scale_m: 2.5}
  - {type: delay_jitter, onset_s: 0, mean_extra_s: 0.01, max_extra_s: 0.02, loss_probability: 0.01}
  - {type: sensor_noise, onset_s: 0, position_std_m: 0.001, gyro_std_radps: 0.003, gyro_bias_B_radps: [0.01, 0, -0.02]}
metric: {axis: x, step_m: 0.75, window_from_s: 7, window_to_s: 12, band_pct: 2, settle_from_s: 4}
paper:
  figure: Fig 14
  section: "5.3.4"
  results:
    dob: {text: "SSE 2 %", sse_pct: 2, inside_band: true}
    bs: {text: "SSE about 5 %"}
)";

TEST(ScenarioParser, ReadsEveryField) {
  const Scenario s = parse_scenario_text(kFull, "full.yaml");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.source_file, "full.yaml");
  EXPECT_EQ(s.duration_s, 12.0);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.initial.position_W_m, core::Vec3(0.5, 0.0, 1.0));
  EXPECT_EQ(s.initial.yaw_rad, 0.1);
  const auto& ramp = std::get<RampReferenceSpec>(s.reference);
  EXPECT_EQ(ramp.target_W_m, core::Vec3(-0.25, 0.0, 1.0));
  EXPECT_EQ(ramp.speed_mps, 0.25);
  EXPECT_EQ(s.rates.physics_hz, 2000.0);
  EXPECT_EQ(s.rates.link_delay_s, 0.06);
  EXPECT_FALSE(s.rates.mocap_hz.has_value());
  ASSERT_EQ(s.faults.size(), 8u);
  const auto& payload = std::get<PayloadStepParams>(s.faults[0]);
  EXPECT_EQ(payload.schedule.end_s, 8.0);
  EXPECT_EQ(payload.offset_B_m, core::Vec3(0.0, 0.0, -0.02));
  EXPECT_EQ(std::get<RotorDamageParams>(s.faults[1]).rotor_index, 3);
  EXPECT_EQ(std::get<RotorDamageParams>(s.faults[1]).imbalance_N, 0.5);
  EXPECT_FALSE(std::get<RotorDamageParams>(s.faults[2]).rotor_index.has_value());
  EXPECT_EQ(std::get<FanWindParams>(s.faults[3]).ramp_up_s, 1.5);
  EXPECT_EQ(std::get<FanWindParams>(s.faults[3]).c2_per_ms, 1.4);  // eq 40 default
  const auto& wind = std::get<UniformWindParams>(s.faults[5]);
  ASSERT_TRUE(wind.turbulence.has_value());
  EXPECT_EQ(wind.turbulence->length_scale_m, 2.5);
  EXPECT_EQ(wind.turbulence->min_advection_mps, 1.0);
  EXPECT_EQ(std::get<DelayJitterParams>(s.faults[6]).loss_probability, 0.01);
  EXPECT_EQ(std::get<SensorNoiseParams>(s.faults[7]).attitude_std_rad, 0.0);
  EXPECT_EQ(std::get<SensorNoiseParams>(s.faults[7]).gyro_std_radps, 0.003);
  EXPECT_EQ(std::get<SensorNoiseParams>(s.faults[7]).gyro_bias_B_radps, core::Vec3(0.01, 0.0, -0.02));
  EXPECT_EQ(std::get<SensorNoiseParams>(s.faults[7]).accel_std_mps2, 0.0);  // absent: no accelerometer noise
  EXPECT_EQ(s.metric.axis, 0);
  EXPECT_EQ(s.metric.step_m, 0.75);
  EXPECT_EQ(s.metric.quantity(), MeasuredQuantity::position);
  EXPECT_EQ(s.metric.settle_from_s, 4.0);
  ASSERT_TRUE(s.paper.has_value());
  EXPECT_EQ(s.paper->section, "5.3.4");
  EXPECT_EQ(s.paper->results.at("dob").inside_band, true);
  EXPECT_EQ(s.paper->results.at("bs").text, "SSE about 5 %");
  EXPECT_FALSE(s.paper->results.at("bs").sse_pct.has_value());
}

TEST(ScenarioParser, ResolveMetricPlacesTheFilesStepOnTheReference) {
  // kFull ramps x from 0.5 m down to -0.25 m from 1 s; its metric block says step_m 0.75 and
  // settle_from_s 4. Resolved: the step starts at 1 s, descends (initial = -0.25 + 0.75 = 0.5), and
  // recovery counts from 4 s. The faults start at 0, 2 and 3 s.
  Scenario s = parse_scenario_text(kFull, "full.yaml");
  MetricSpec m = resolve_metric(s);
  EXPECT_EQ(m.step_time_s, 1.0);
  EXPECT_EQ(m.initial, 0.5);
  EXPECT_EQ(m.target, -0.25);
  EXPECT_EQ(m.step(), -0.75);
  EXPECT_EQ(m.fault_onset_s, 4.0);
  EXPECT_EQ(m.band(), 0.015);  // 2 % of 0.75 m
  EXPECT_EQ(m.unit(), "m");
  // The file's window [7, 12]; a flight that ends at 10 s is judged over [5, 10].
  EXPECT_EQ(m.window_start(12.0), 7.0);
  EXPECT_EQ(m.window_end(12.0), 12.0);
  EXPECT_EQ(m.window_start(10.0), 5.0);
  EXPECT_EQ(m.window_end(10.0), 10.0);
  EXPECT_NO_THROW(m.validate_resolved());
  // Without settle_from_s, or with one before the step, recovery counts from the first fault after
  // the step (2 s): faults present from the start are part of the plant.
  s.metric.settle_from_s.reset();
  EXPECT_EQ(resolve_metric(s).fault_onset_s, 2.0);
  s.metric.settle_from_s = 0.5;
  EXPECT_EQ(resolve_metric(s).fault_onset_s, 2.0);
  EXPECT_EQ(first_fault_onset(s), 0.0);
  EXPECT_EQ(first_fault_onset(s, 2.0), 3.0);
  EXPECT_EQ(first_fault_onset(s, 3.0), std::nullopt);
  // The parsed block itself holds only the file's fields: nothing is resolved at read time.
  EXPECT_EQ(s.metric.target, 0.0);
  EXPECT_EQ(s.metric.fault_onset_s, std::nullopt);
}

TEST(ScenarioParser, ResolveTrackingTakesTheSectionOrTheStepStudysWindow) {
  // kFull has no tracking: section: the default radii, the vibration window is its metric window
  // [7, 12] and the onset its first fault's (the fan wind and others at 0 s).
  Scenario s = parse_scenario_text(kFull, "full.yaml");
  TrackingSpec t = resolve_tracking(s);
  EXPECT_EQ(t.tube_radius_m, 0.1);
  EXPECT_EQ(t.safety_radius_m, 1.0);
  EXPECT_EQ(t.window_from_s, 7.0);
  EXPECT_EQ(t.window_to_s, 12.0);
  EXPECT_EQ(t.fault_onset_s, 0.0);
  // With a section, its own fields (an absent window stays absent: the whole flight).
  s.tracking = TrackingSpec{};
  s.tracking->tube_radius_m = 0.2;
  s.tracking->safety_radius_m = 1.5;
  t = resolve_tracking(s);
  EXPECT_EQ(t.tube_radius_m, 0.2);
  EXPECT_EQ(t.safety_radius_m, 1.5);
  EXPECT_EQ(t.window_from_s, std::nullopt);
  EXPECT_EQ(t.fault_onset_s, 0.0);
  s.faults.clear();
  EXPECT_EQ(resolve_tracking(s).fault_onset_s, std::nullopt);
}

TEST(ScenarioParser, ErrorNamesFileLineColumnKeyValueAndReason) {
  std::string text = kFull;
  text.replace(text.find("mass_kg: 0.1"), 12, "mass_kg: -0.1");
  try {
    (void)parse_scenario_text(text, "full.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    // Line 9 is the payload's flow mapping; its value "-0.1" starts at column 57.
    EXPECT_STREQ(e.what(), "full.yaml:9:57: key 'faults[0].mass_kg': value '-0.1': must be in (0, 5]");
    EXPECT_EQ(e.key(), "faults[0].mass_kg");
    EXPECT_EQ(e.value(), "-0.1");
  }
}

// A value that is not UTF-8 is shown by its bytes: "caf\xe9" is Latin-1 (it was shown as '').
TEST(ScenarioParser, AValueThatIsNotUtf8IsShownByItsBytes) {
  std::string text = kFull;
  text.replace(text.find("every section"), 13, "caf\xe9");
  EXPECT_EQ(quadfault::testing::thrown_message<ScenarioError>([&] { (void)parse_scenario_text(text, "latin1.yaml"); }),
            "latin1.yaml:2:14: key 'description': value 'caf\\xe9': not valid UTF-8");
}

// Text is one line: a folded block's closing line break is dropped, a newline inside is refused
// (it ended a gnuplot title and ran the rest as commands).
TEST(ScenarioParser, TextIsOneLineAndAFoldedBlockIsOne) {
  std::string folded = kFull;
  const std::string line = folded.substr(folded.find("description:"), folded.find('\n', folded.find("description:")) - folded.find("description:"));
  folded.replace(folded.find(line), line.size(), "description: >\n  two folded\n  lines");
  EXPECT_EQ(parse_scenario_text(folded, "folded.yaml").description, "two folded lines");
  std::string literal = kFull;
  literal.replace(literal.find(line), line.size(), "description: |\n  two\n  lines");
  EXPECT_NE(quadfault::testing::thrown_message<ScenarioError>([&] { (void)parse_scenario_text(literal, "literal.yaml"); })
                .find("key 'description': value 'two\\x0alines': contains a control character"),
            std::string::npos);
}

TEST(ScenarioParser, SensorsSectionSetsTheTelemetryLagOfTheFlight) {
  // Absent, the flight keeps the plant's 5 ms; given, the value reaches the flight model; out of
  // [0, 1] s it is an error at its line (the appended last line) and column (after the 43
  // characters of "sensors: {rotor_telemetry_time_constant_s: ").
  EXPECT_FALSE(parse_scenario_text(kFull, "full.yaml").sensors.has_value());
  EXPECT_EQ(make_flight_model(parse_scenario_text(kFull, "full.yaml")).sensors.rotor_telemetry_time_constant_s, 0.005);
  const std::string with_lag = std::string(kFull) + "sensors: {rotor_telemetry_time_constant_s: 0.02}\n";
  const Scenario s = parse_scenario_text(with_lag, "full.yaml");
  ASSERT_TRUE(s.sensors.has_value());
  EXPECT_EQ(make_flight_model(s).sensors.rotor_telemetry_time_constant_s, 0.02);
  const std::string text = std::string(kFull) + "sensors: {rotor_telemetry_time_constant_s: 1.5}\n";
  const auto line = std::count(kFull, kFull + std::char_traits<char>::length(kFull), '\n') + 1;
  try {
    (void)parse_scenario_text(text, "full.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.what(), "full.yaml:" + std::to_string(line) +
                            ":44: key 'sensors.rotor_telemetry_time_constant_s': value '1.5': must be in [0, 1]");
  }
}

TEST(ScenarioParser, ContentAfterTheDocumentIsNotCalledASecondDocument) {
  // yaml-cpp starts a new document after a complete flow root; only one that starts with '---' is
  // a second document. A ',' after the root (column 26 here) is stray content, named as such.
  const auto error_of = [](const std::string& text) -> ScenarioError {
    try {
      (void)parse_scenario_text(text, "s.yaml");
    } catch (const ScenarioError& e) {
      return e;
    }
    ADD_FAILURE() << "accepted: " << text;
    return ScenarioError("s.yaml", std::nullopt, "", "", "accepted");
  };
  const ScenarioError comma = error_of("{name: x, duration_s: 10},\n");
  ASSERT_TRUE(comma.position().has_value());
  EXPECT_EQ(comma.position()->line, 1);
  EXPECT_EQ(comma.position()->column, 26);
  EXPECT_NE(std::string(comma.what()).find("content after the end of the document"), std::string::npos) << comma.what();
  EXPECT_EQ(std::string(comma.what()).find("second YAML document"), std::string::npos) << comma.what();
  const ScenarioError next_line = error_of("{name: x, duration_s: 10}\n{name: y}\n");
  ASSERT_TRUE(next_line.position().has_value());
  EXPECT_EQ(next_line.position()->line, 2);
  EXPECT_NE(std::string(next_line.what()).find("content after the end of the document"), std::string::npos);
  // A real second document is reported as one, at its root (line 3).
  const ScenarioError second = error_of("name: x\n---\nname: y\n");
  ASSERT_TRUE(second.position().has_value());
  EXPECT_EQ(second.position()->line, 3);
  EXPECT_NE(std::string(second.what()).find("a second YAML document ('---')"), std::string::npos) << second.what();
}

TEST(ScenarioParser, TimedAndVibrationClaimsAreReadAndChecked) {
  // within_s and less_vibration_than reach the scenario; a time without inside_band: true, or a
  // vibration rival that is not another registered controller, is an error naming the key.
  std::string text = kFull;
  text.replace(text.find(R"(dob: {text: "SSE 2 %", sse_pct: 2, inside_band: true})"), 53,
               R"(dob: {text: "SSE 2 %", sse_pct: 2, inside_band: true, within_s: 3, less_vibration_than: bs})");
  const Scenario s = parse_scenario_text(text, "full.yaml");
  EXPECT_EQ(s.paper->results.at("dob").within_s, 3.0);
  EXPECT_EQ(s.paper->results.at("dob").less_vibration_than, "bs");
  EXPECT_FALSE(s.paper->results.at("bs").within_s.has_value());
  auto error_of = [](const std::string& from, const std::string& to) {
    std::string bad = kFull;
    bad.replace(bad.find(from), from.size(), to);
    try {
      (void)parse_scenario_text(bad, "full.yaml");
    } catch (const ScenarioError& e) {
      return e.key() + ": " + e.what();
    }
    return std::string("no error");
  };
  const std::string timed_outside =
      error_of(R"(bs: {text: "SSE about 5 %"})", R"(bs: {text: "SSE about 5 %", inside_band: false, within_s: 2})");
  EXPECT_NE(timed_outside.find("paper.results.bs.within_s: "), std::string::npos) << timed_outside;
  EXPECT_NE(timed_outside.find("needs inside_band: true"), std::string::npos) << timed_outside;
  const std::string rival = error_of(R"(inside_band: true})", R"(inside_band: true, less_vibration_than: dob})");
  EXPECT_NE(rival.find("paper.results.dob.less_vibration_than: "), std::string::npos) << rival;
  EXPECT_NE(rival.find("must name another registered controller"), std::string::npos) << rival;
}

TEST(ScenarioParser, MissingFileIsAScenarioError) {
  EXPECT_THROW((void)parse_scenario_file("/nonexistent/scenario.yaml"), ScenarioError);
}

}  // namespace
}  // namespace quadfault::faults
