#include "quadfault/faults/packet_garbage.hpp"

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"

namespace quadfault::faults {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

void PacketGarbageParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_documented_fields(*this);
}

std::array<double, 2> PacketGarbageParams::range_of(int f) const noexcept {
  switch (f) {
    case pitch: return {-0.5 * kPi, 0.5 * kPi};
    case thrust: return {0.0, max_thrust_N};
    default: return {-kPi, kPi};  // roll, yaw
  }
}

PacketGarbage::PacketGarbage(const PacketGarbageParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void PacketGarbage::corrupt(double send_time_s, std::mt19937_64& rng, core::AttitudeCommand& command) noexcept {
  if (!params_.schedule.active(send_time_s)) return;
  if (params_.probability < 1.0 && !std::bernoulli_distribution(params_.probability)(rng)) return;
  int f = params_.field;
  if (f == PacketGarbageParams::any) f = std::uniform_int_distribution<int>(PacketGarbageParams::roll, PacketGarbageParams::thrust)(rng);
  const auto [lo, hi] = params_.range_of(f);
  const double value = std::uniform_real_distribution<double>(lo, hi)(rng);
  if (f == PacketGarbageParams::thrust) {
    command.thrust_N = value;
    return;
  }
  // An attitude field: the packet's ZYX angles with one replaced, as one rotation again; the
  // thrust and the feed-forward are the packet's.
  core::Vec3 euler_rad = command.euler_rad();
  euler_rad[f == PacketGarbageParams::roll ? 0 : f == PacketGarbageParams::pitch ? 1 : 2] = value;
  core::AttitudeCommand garbled = core::AttitudeCommand::from_euler(euler_rad, command.thrust_N);
  garbled.body_rate_ff_Bd_radps = command.body_rate_ff_Bd_radps;
  garbled.angular_accel_ff_Bd_radps2 = command.angular_accel_ff_Bd_radps2;
  command = garbled;
}

}  // namespace quadfault::faults
