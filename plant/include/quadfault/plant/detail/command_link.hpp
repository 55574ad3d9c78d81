#pragma once
// The radio link from the ground station to the vehicle (section 5.3.1, model.md section 3): each
// packet of the position controller arrives after a transport delay, in order.
// Internal (detail/): the flight's data (plant/src/flight_data.hpp).
#include <cstddef>
#include <vector>

#include "quadfault/core/types.hpp"

namespace quadfault::plant {

/// The most packets a link holds at once when every packet has the same delay_s, one packet is sent
/// every send_period_s and deliver() runs every deliver_period_s (after the send when both fall on one
/// instant, as in fly()). A packet sent k periods before a send arrives at s - k send_period_s + delay_s;
/// it is still held if no delivery since has reached that time, and the last one was at most
/// deliver_period_s before s: k send_period_s < delay_s + deliver_period_s. So at most
/// floor((delay_s + deliver_period_s) / send_period_s) earlier packets, the new one, and one more
/// for the rounding of the send times. SIZE_MAX when that count is beyond 2^31 or not a number.
[[nodiscard]] std::size_t fixed_delay_capacity(double delay_s, double send_period_s, double deliver_period_s) noexcept;

/// A FIFO of packets in a ring buffer preallocated at construction; send() and deliver() allocate
/// nothing and never throw.
///
/// Ordering: the link delivers in order, so a packet never overtakes an earlier one:
/// arrival = max(send_time + delay, arrival of the previous packet). (A radio with a serial
/// receive queue behaves so; a jittered delay therefore bunches packets rather than reordering them.)
/// A packet arrives at the first deliver() whose time is >= its arrival time (tolerance 1e-9 s, so
/// that a delay that is a whole number of steps is not lost to rounding).
class CommandLink {
 public:
  /// capacity: packets in flight at once; a packet sent when the buffer is full is dropped.
  explicit CommandLink(std::size_t capacity);

  /// Empties the link; the vehicle holds `initial` until the first packet arrives.
  void reset(const core::AttitudeCommand& initial) noexcept;
  /// Queues a packet. Returns false (and drops it) when the buffer is full.
  bool send(double send_time_s, double delay_s, const core::AttitudeCommand& command) noexcept;
  /// Delivers every packet that has arrived by now_s; the newest becomes current().
  void deliver(double now_s) noexcept;

  /// The command the vehicle last received (or the initial one).
  [[nodiscard]] const core::AttitudeCommand& current() const noexcept { return current_; }
  [[nodiscard]] std::size_t in_flight() const noexcept { return count_; }
  /// Packets send() dropped for want of room.
  [[nodiscard]] std::size_t dropped() const noexcept { return dropped_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return ring_.size(); }

 private:
  struct Packet {
    double arrival_s = 0.0;
    core::AttitudeCommand command;
  };
  std::vector<Packet> ring_;
  std::size_t head_ = 0;   ///< oldest packet
  std::size_t count_ = 0;
  std::size_t dropped_ = 0;
  double last_arrival_s_ = 0.0;
  core::AttitudeCommand current_;
};

}  // namespace quadfault::plant
