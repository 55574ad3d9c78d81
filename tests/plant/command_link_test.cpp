// CommandLink: transport delay, FIFO order, losses, capacity.
#include <gtest/gtest.h>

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

TEST(CommandLink, ZeroCapacityIsASetupError) { EXPECT_THROW(CommandLink(0), std::invalid_argument); }

}  // namespace
}  // namespace quadfault::plant
