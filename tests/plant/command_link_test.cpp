// CommandLink: transport delay, FIFO order, losses, capacity, and the capacity a fixed delay needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>

#include "quadfault/plant/detail/command_link.hpp"

namespace quadfault::plant {
namespace {

core::AttitudeCommand tagged(double tag) {
  return core::AttitudeCommand::from_euler(core::Vec3(tag, 0.0, 0.0), 0.0);
}

TEST(CommandLink, DeliversAfterExactlyTheDelay) {
  // Sent at 0.10 s with 0.04 s delay: not there at 0.139 s, there at 0.140 s.
  CommandLink link(8);
  link.reset(tagged(-1.0));
  link.send(0.10, 0.04, tagged(1.0));
  link.deliver(0.139);
  EXPECT_EQ(link.current().euler_rad().x(), -1.0);
  link.deliver(0.14);
  EXPECT_EQ(link.current().euler_rad().x(), 1.0);
  EXPECT_EQ(link.in_flight(), 0u);
}

TEST(CommandLink, NewerPacketNeverOvertakesAnOlderOne) {
  // Packet A sent at 0 with 0.10 s delay, B at 0.02 with 0 delay: B would arrive at 0.02, but the
  // link is FIFO, so B arrives with A at 0.10 (arrival = max(send + delay, previous arrival)).
  CommandLink link(8);
  link.reset(tagged(0.0));
  link.send(0.00, 0.10, tagged(1.0));
  link.send(0.02, 0.00, tagged(2.0));
  link.deliver(0.05);
  EXPECT_EQ(link.current().euler_rad().x(), 0.0);
  link.deliver(0.10);
  EXPECT_EQ(link.current().euler_rad().x(), 2.0);  // both arrived; the newest is current
}

TEST(CommandLink, FullBufferDropsAndCounts) {
  CommandLink link(2);
  link.reset(tagged(0.0));
  EXPECT_TRUE(link.send(0.0, 1.0, tagged(1.0)));
  EXPECT_TRUE(link.send(0.1, 1.0, tagged(2.0)));
  EXPECT_FALSE(link.send(0.2, 1.0, tagged(3.0)));
  EXPECT_EQ(link.dropped(), 1u);
  link.deliver(1.1);
  EXPECT_EQ(link.current().euler_rad().x(), 2.0);
  EXPECT_TRUE(link.send(1.2, 0.0, tagged(4.0)));  // ring wraps
  link.deliver(1.2);
  EXPECT_EQ(link.current().euler_rad().x(), 4.0);
}

/// The most packets held at once right after a send, on fly()'s schedule: 1 kHz physics steps, a packet
/// every 20 steps (50 Hz) with the same delay, deliver() every 2 steps (500 Hz), after the send.
std::size_t most_in_flight(CommandLink& link, double delay_s) {
  constexpr double kPhysicsDt_s = 0.001;
  std::size_t most = 0;
  for (long k = 0; k <= 5000; ++k) {
    const double t_s = static_cast<double>(k) * kPhysicsDt_s;
    if (k % 20 == 0) {
      link.send(t_s, delay_s, tagged(t_s));
      most = std::max(most, link.in_flight());
    }
    if (k % 2 == 0) link.deliver(t_s);
  }
  return most;
}

TEST(CommandLink, FixedDelayCapacityHoldsEveryPacketOfAFixedDelay) {
  // At a send at s the link holds the new packet and those sent k = 1, 2, ... periods (0.02 s)
  // before with k 0.02 < delay + 0.002 (not yet delivered at s - 0.002, the last delivery):
  //   delay 0: none, 1 held;  0.02: k = 1, 2;  0.03: k = 1, 2;  0.04: k = 1, 2, 3 held;
  //   0.1: k = 1..5, 6;  0.5: k = 1..25, 26.
  // fixed_delay_capacity gives floor((delay + 0.002) / 0.02) + 2, one more than these.
  const std::pair<double, std::size_t> cases[] = {{0.0, 1}, {0.02, 2}, {0.03, 2}, {0.04, 3}, {0.1, 6}, {0.5, 26}};
  for (const auto& [delay_s, held] : cases) {
    const std::size_t capacity = fixed_delay_capacity(delay_s, 0.02, 0.002);
    EXPECT_EQ(capacity, held + 1) << "delay " << delay_s << " s";
    CommandLink link(capacity);
    link.reset(tagged(-1.0));
    EXPECT_EQ(most_in_flight(link, delay_s), held) << "delay " << delay_s << " s";
    EXPECT_EQ(link.dropped(), 0u) << "delay " << delay_s << " s";
  }
  // The spare is the bound's only slack: at 0.04 s a ring of the 3 packets held drops nothing, of 2 it drops.
  CommandLink short_link(3);
  short_link.reset(tagged(-1.0));
  most_in_flight(short_link, 0.04);
  EXPECT_EQ(short_link.dropped(), 0u);
  CommandLink shorter_link(2);
  shorter_link.reset(tagged(-1.0));
  most_in_flight(shorter_link, 0.04);
  EXPECT_GT(shorter_link.dropped(), 0u);
}

TEST(CommandLink, FixedDelayCapacityOfAnAbsurdDelayIsUnbounded) {
  EXPECT_EQ(fixed_delay_capacity(1e300, 0.02, 0.002), std::numeric_limits<std::size_t>::max());
  EXPECT_EQ(fixed_delay_capacity(std::numeric_limits<double>::infinity(), 0.02, 0.002),
            std::numeric_limits<std::size_t>::max());
}

TEST(CommandLink, ZeroCapacityIsASetupError) { EXPECT_THROW(CommandLink(0), std::invalid_argument); }

}  // namespace
}  // namespace quadfault::plant
