// Issue 4: each fault starts at its scheduled time to within one physics step and ends when told.
// Every fault type is built as the plant gets it (install into a FlightModel) and probed one physics
// step before its onset, at it, one step before its end and at it.
#include <gtest/gtest.h>

#include "fault_probe.hpp"
#include "quadfault/faults/invalid_field.hpp"
#include "quadfault/faults/fault_spec.hpp"

namespace quadfault::faults {
namespace {

using testing::condition_at;
using testing::differs_from_nominal;
using testing::kPhysicsDt_s;

constexpr double kOnset_s = 3.0;
constexpr double kEnd_s = 7.5;

std::vector<FaultSpec> one_of_each() {
  Schedule s{kOnset_s, kEnd_s};
  PayloadStepParams payload{s, 0.2, core::Vec3::Zero()};
  RotorDamageParams rotor{s, 1, 0.2, 0.0};
  FanWindParams fan;
  fan.schedule = s;
  DragBoardParams board{s, 2.0};
  UniformWindParams wind{s, core::Vec3(-4.0, 0.0, 0.0), 0.0, std::nullopt};
  DelayJitterParams jitter{s, 0.01, 0.02, 0.0};
  SensorNoiseParams noise{s, 0.001, 0.002};
  return {payload, rotor, fan, board, wind, jitter, noise};
}

/// Whether the single perturbation installed in model acts at t_s (a fresh instance of it).
bool acts_at(const plant::FlightModel& model, double t_s) {
  std::mt19937_64 rng(7);
  if (!model.vehicle_faults.empty())
    return differs_from_nominal(condition_at(*model.vehicle_faults.front()(), t_s, core::Vec3(0.0, 0.0, 0.85)));
  if (!model.link_faults.empty()) return model.link_faults.front()()->extra_delay_s(t_s, rng) > 0.0;
  if (model.sensor_faults.empty()) {
    ADD_FAILURE() << "no perturbation installed";
    return false;
  }
  core::Vec3 pos = core::Vec3::Zero(), euler = core::Vec3::Zero();
  model.sensor_faults.front()()->perturb(t_s, rng, pos, euler);
  return !pos.isZero(0.0) || !euler.isZero(0.0);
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
  ASSERT_EQ(specs.size(), std::variant_size_v<FaultSpec>) << "a fault type is missing from this test";
  for (const FaultSpec& spec : specs) {
    SCOPED_TRACE(std::string(type_of(spec)));
    plant::FlightModel config;
    install(spec, config);
    EXPECT_FALSE(acts_at(config, 0.0));
    EXPECT_FALSE(acts_at(config, kOnset_s - kPhysicsDt_s));
    EXPECT_TRUE(acts_at(config, kOnset_s));
    EXPECT_TRUE(acts_at(config, kEnd_s - kPhysicsDt_s));
    EXPECT_FALSE(acts_at(config, kEnd_s));
  }
}

TEST(Schedule, RejectsImpossibleTimes) {
  EXPECT_THROW((Schedule{-1.0, std::nullopt}.validate(10.0)), InvalidField);
  EXPECT_THROW((Schedule{3.0, 3.0}.validate(10.0)), InvalidField);
  EXPECT_THROW((Schedule{3.0, 2.0}.validate(10.0)), InvalidField);
  EXPECT_THROW((Schedule{11.0, std::nullopt}.validate(10.0)), InvalidField);
  EXPECT_NO_THROW((Schedule{3.0, 4.0}.validate(10.0)));
  try {
    Schedule{3.0, 2.0}.validate(10.0);
  } catch (const InvalidField& e) {
    EXPECT_EQ(e.key(), "end_s");
    EXPECT_EQ(e.value(), "2");
  }
}

}  // namespace
}  // namespace quadfault::faults
