// Burst loss (Gilbert-Elliott), full outage and corrupted packets on the radio link.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "../plant/fake_controllers.hpp"
#include "quadfault/core/hover_reference.hpp"
#include "quadfault/faults/burst_loss.hpp"
#include "quadfault/faults/fault_spec.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/link_outage.hpp"
#include "quadfault/faults/packet_garbage.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::faults {
namespace {

TEST(BurstLoss, LossRateAndMeanBurstLengthMatchTheirAnalyticMeans) {
  // loss_rate L = 0.2, mean burst B = 5 packets: r = 1/5, p = r L / (1 - L) = 0.05. Over N = 10^6
  // packets the loss share is a Markov-chain mean with variance L (1 - L) (1 + l) / ((1 - l) N),
  // l = 1 - p - r = 0.75: standard error sqrt(0.16 x 7 / 10^6) = 0.00106, tolerance 4 x = 0.0042.
  // Bursts are geometric with mean 1/r = 5 and standard deviation sqrt(1 - r) / r = 4.47; about
  // N L r = 40000 bursts give a standard error of 0.022 packets, tolerance 4 x = 0.09.
  BurstLoss link({Schedule{0.0, std::nullopt}, 0.2, 5.0});
  std::mt19937_64 rng(16);
  constexpr int kPackets = 1000000;
  long lost = 0, bursts = 0;
  bool previous = false;
  for (int k = 0; k < kPackets; ++k) {
    const bool l = link.lost(0.02 * k, rng);
    lost += l ? 1 : 0;
    bursts += l && !previous ? 1 : 0;
    previous = l;
  }
  const double rate = static_cast<double>(lost) / kPackets;
  const double mean_burst = static_cast<double>(lost) / static_cast<double>(bursts);
  EXPECT_NEAR(rate, 0.2, 0.0042);
  EXPECT_NEAR(mean_burst, 5.0, 0.09);
}

TEST(BurstLoss, LosesNothingOutsideItsScheduleAndRejectsAnImpossibleBurst) {
  BurstLoss link({Schedule{1.0, 2.0}, 0.5, 4.0});
  std::mt19937_64 rng(1);
  for (int k = 0; k < 50; ++k) EXPECT_FALSE(link.lost(0.02 * k, rng));
  for (int k = 100; k < 200; ++k) EXPECT_FALSE(link.lost(0.02 * k, rng));
  // L = 0.9 needs bursts of at least L / (1 - L) = 9 packets (else p > 1).
  EXPECT_THROW(BurstLoss({Schedule{0.0, std::nullopt}, 0.9, 5.0}), InvalidParameter);
  EXPECT_THROW(BurstLoss({Schedule{0.0, std::nullopt}, 1.0, 5.0}), InvalidParameter);
}

TEST(LinkOutage, DeliversNothingSentInItsWindowAndTheVehicleKeepsItsLastCommand) {
  // ClockPositionController tags each packet with its send time + 1 (in roll_rad). An outage
  // [1.0, 1.5) s: the packet sent at 0.98 s (the last before it) is the vehicle's command from
  // 1.02 s (0.04 s delay) until the one sent at 1.5 s lands at 1.54 s; no tag in [2.0, 2.5) is seen.
  plant::FlightModel model;
  model.duration_s = 2.0;
  model.plant = plant::PlantKind::reference;
  model.reference = std::make_shared<core::HoverReference>(model.initial.pos_W_m, 0.0);
  install(LinkOutageParams{Schedule{1.0, 1.5}}, model);
  plant::testing::ClockPositionController position(0.547 * 9.81);
  plant::testing::RecordingAttitudeController attitude(core::Vec4::Constant(2790.0));
  const plant::FlightResult r = plant::fly(model, position, attitude);
  ASSERT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
  for (int call = 0; call < attitude.calls(); ++call) {
    const double t_s = call * 0.002, tag_s = attitude.tag(call) - 1.0;
    EXPECT_FALSE(tag_s > 1.0 - 1e-9 && tag_s < 1.5 - 1e-9) << "packet sent at " << tag_s << " arrived at " << t_s;
    if (t_s >= 1.02 - 1e-9 && t_s < 1.54 - 1e-9) {
      EXPECT_NEAR(tag_s, 0.98, 1e-9) << t_s;
    }
  }
}

TEST(PacketGarbage, EveryCorruptedFieldStaysWithinItsTypesRange) {
  // probability 0.3, any field: about 30 % of 10^5 packets corrupted (standard error 0.0014,
  // tolerance 0.006), each in exactly one field, uniform on that field's range: roll, yaw in
  // [-pi, pi], pitch in [-pi/2, pi/2], thrust in [0, 22.76] N; over ~7500 draws per field the
  // extremes come within 0.5 % of the range's ends.
  PacketGarbage garbage({Schedule{0.0, std::nullopt}, 0.3, PacketGarbageParams::any, 22.76});
  std::mt19937_64 rng(7);
  const core::AttitudeCommand clean = core::AttitudeCommand::from_euler(core::Vec3(0.01, -0.02, 0.3), 5.3);
  constexpr int kPackets = 100000;
  int corrupted = 0;
  double lo[4] = {1e9, 1e9, 1e9, 1e9}, hi[4] = {-1e9, -1e9, -1e9, -1e9};
  const double pi = 3.14159265358979323846;
  const double range_lo[4] = {-pi, -pi / 2, -pi, 0.0}, range_hi[4] = {pi, pi / 2, pi, 22.76};
  for (int k = 0; k < kPackets; ++k) {
    core::AttitudeCommand c = clean;
    garbage.corrupt(0.02 * k, rng, c);
    const double now[4] = {c.euler_rad()[0], c.euler_rad()[1], c.euler_rad()[2], c.thrust_N};
    const double was[4] = {clean.euler_rad()[0], clean.euler_rad()[1], clean.euler_rad()[2], clean.thrust_N};
    int changed = 0;
    for (int f = 0; f < 4; ++f) {
      if (now[f] == was[f]) continue;
      ++changed;
      EXPECT_GE(now[f], range_lo[f]);
      EXPECT_LE(now[f], range_hi[f]);
      lo[f] = std::min(lo[f], now[f]);
      hi[f] = std::max(hi[f], now[f]);
    }
    EXPECT_LE(changed, 1);
    corrupted += changed;
  }
  EXPECT_NEAR(corrupted / static_cast<double>(kPackets), 0.3, 0.006);
  for (int f = 0; f < 4; ++f) {
    const double span = range_hi[f] - range_lo[f];
    EXPECT_LT(lo[f] - range_lo[f], 0.005 * span) << f;
    EXPECT_LT(range_hi[f] - hi[f], 0.005 * span) << f;
  }
}

TEST(PacketGarbage, OnlyTheChosenFieldAndOnlyWhileScheduled) {
  PacketGarbage garbage({Schedule{1.0, 2.0}, 1.0, PacketGarbageParams::thrust, 22.76});
  std::mt19937_64 rng(3);
  core::AttitudeCommand c = core::AttitudeCommand::from_euler(core::Vec3(0.01, -0.02, 0.3), 5.3);
  garbage.corrupt(0.5, rng, c);
  EXPECT_EQ(c.thrust_N, 5.3);
  garbage.corrupt(1.5, rng, c);
  EXPECT_NE(c.thrust_N, 5.3);
  EXPECT_EQ(c.euler_rad()[0], 0.01);
  EXPECT_EQ(c.euler_rad()[1], -0.02);
  EXPECT_EQ(c.euler_rad()[2], 0.3);
}

}  // namespace
}  // namespace quadfault::faults
