// Sweeps (issue 6): every numeric fault parameter by its dotted name, validated like a parsed file.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "fault_probe.hpp"
#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/faults/scenario_parameters.hpp"
#include "quadfault/faults/scenario_parser.hpp"

namespace quadfault::faults {
namespace {

constexpr const char* kText = R"(name: sweep
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
faults:
  - {type: payload_step, onset_s: 3, mass_kg: 0.2}
  - type: uniform_wind
    onset_s: 3
    wind_W_mps: [-4, 0, 0]
    turbulence: {intensity_mps: 0.3, length_scale_m: 2}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
)";

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(ScenarioParameters, NamesAreThePathsInTheFile) {
  const std::vector<std::string> names = parameter_names(parse_scenario_text(kText, "sweep.yaml"));
  for (const char* n : {"duration_s", "initial.position_W_m[2]", "reference.target_W_m[2]", "reference.time_s",
                        "faults[0].onset_s", "faults[0].mass_kg", "faults[0].offset_B_m[0]",
                        "faults[1].wind_W_mps[0]", "faults[1].ramp_s", "faults[1].turbulence.intensity_mps",
                        "metric.step_m", "metric.window_from_s"})
    EXPECT_TRUE(has(names, n)) << n;
  EXPECT_FALSE(has(names, "faults[0].end_s"));   // absent optional
  EXPECT_FALSE(has(names, "metric.step_mps"));
}

TEST(ScenarioParameters, SetThenGetAndTheFlightUsesIt) {
  Scenario s = parse_scenario_text(kText, "sweep.yaml");
  set_parameter(s, "faults[0].mass_kg", 0.3);
  EXPECT_EQ(parameter(s, "faults[0].mass_kg"), 0.3);
  EXPECT_EQ(std::get<PayloadStepParams>(s.faults[0]).mass_kg, 0.3);
  set_parameter(s, "faults[1].wind_W_mps[0]", -8.0);
  EXPECT_EQ(std::get<UniformWindParams>(s.faults[1]).wind_W_mps.x(), -8.0);
  set_parameter(s, "rates.link_delay_s", 0.06);  // absent optional: created
  EXPECT_EQ(s.rates.link_delay_s, 0.06);
  // The flight model made from s: the payload perturbation attaches 0.3 kg from its 3 s onset (none
  // before), and the link runs with the set delay.
  const plant::FlightModel model = make_flight_model(s);
  ASSERT_EQ(model.vehicle_faults.size(), 2u);
  const std::unique_ptr<plant::VehiclePerturbation> payload = model.vehicle_faults[0]();
  EXPECT_EQ(testing::condition_at(*payload, 2.999).attached_count, 0);
  const plant::VehicleCondition loaded = testing::condition_at(*payload, 3.0);
  ASSERT_EQ(loaded.attached_count, 1);
  EXPECT_EQ(loaded.attached[0].mass_kg, 0.3);
  EXPECT_EQ(model.rates.link_delay_s, 0.06);
}

TEST(ScenarioParameters, AValueThatBreaksARuleIsRejectedAndChangesNothing) {
  Scenario s = parse_scenario_text(kText, "sweep.yaml");
  try {
    set_parameter(s, "faults[0].mass_kg", -0.1);
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "sweep.yaml: key 'faults[0].mass_kg': value '-0.1': must be in (0, 5]");
  }
  EXPECT_EQ(std::get<PayloadStepParams>(s.faults[0]).mass_kg, 0.2);
  EXPECT_THROW(set_parameter(s, "faults[0].onset_s", 11.0), ScenarioError);  // after duration_s
  EXPECT_THROW(set_parameter(s, "faults[2].mass_kg", 0.1), ScenarioError);   // no such fault
  EXPECT_THROW(set_parameter(s, "faults[0].mass", 0.1), ScenarioError);
  EXPECT_THROW((void)parameter(s, "faults[0].end_s"), ScenarioError);
}

}  // namespace
}  // namespace quadfault::faults
