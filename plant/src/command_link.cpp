#include "quadfault/plant/detail/command_link.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace quadfault::plant {
namespace {
constexpr double kArrivalTolerance_s = 1e-9;
}

std::size_t fixed_delay_capacity(double delay_s, double send_period_s, double deliver_period_s) noexcept {
  const double earlier = std::floor((delay_s + deliver_period_s) / send_period_s);
  // Beyond 2^31 packets (or not a number) as good as unbounded, and within a 32-bit size_t's range.
  if (!(earlier < 0x1p31)) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(std::max(0.0, earlier)) + 2;
}

CommandLink::CommandLink(std::size_t capacity) : ring_(capacity) {
  if (capacity == 0) throw std::invalid_argument("CommandLink: capacity = 0, must be >= 1");
}

void CommandLink::reset(const core::AttitudeCommand& initial) noexcept {
  head_ = 0;
  count_ = 0;
  dropped_ = 0;
  last_arrival_s_ = 0.0;
  current_ = initial;
}

bool CommandLink::send(double send_time_s, double delay_s, const core::AttitudeCommand& command) noexcept {
  if (count_ == ring_.size()) {
    ++dropped_;
    return false;
  }
  const double arrival_s = std::max(send_time_s + delay_s, last_arrival_s_);
  last_arrival_s_ = arrival_s;
  ring_[(head_ + count_) % ring_.size()] = Packet{arrival_s, command};
  ++count_;
  return true;
}

void CommandLink::deliver(double now_s) noexcept {
  while (count_ > 0 && ring_[head_].arrival_s <= now_s + kArrivalTolerance_s) {
    current_ = ring_[head_].command;
    head_ = (head_ + 1) % ring_.size();
    --count_;
  }
}

}  // namespace quadfault::plant
