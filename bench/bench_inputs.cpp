#include "bench_inputs.hpp"

#include <random>

#include "quadfault/core/attitude_kinematics.hpp"

namespace quadfault::bench {


const std::array<ControllerInputs, kInputCount>& controller_inputs() {
  static const std::array<ControllerInputs, kInputCount> table = [] {
    std::array<ControllerInputs, kInputCount> t{};
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> pos_W_m(-0.3, 0.3), vel_W_mps(-0.5, 0.5), tilt_rad(-0.15, 0.15),
        rate_radps(-1.0, 1.0), yaw_rad(-3.0, 3.0);
    constexpr std::size_t kHalf = kInputCount / 2;
    for (std::size_t i = 0; i < kInputCount; ++i) {
      ControllerInputs& in = t[i];
      in.reference.pos_W_m = core::Vec3(0.0, 0.0, 1.0);
      in.reference.yaw_rad = yaw_rad(rng);
      if (i < kHalf) {
        in.position.pos_W_m = in.reference.pos_W_m + core::Vec3(pos_W_m(rng), pos_W_m(rng), pos_W_m(rng));
        in.position.vel_W_mps = core::Vec3(vel_W_mps(rng), vel_W_mps(rng), vel_W_mps(rng));
      } else {
        in.position.pos_W_m = 2.0 * in.reference.pos_W_m - t[i - kHalf].position.pos_W_m;
        in.position.vel_W_mps = -t[i - kHalf].position.vel_W_mps;
      }
      in.position.euler_rad = core::Vec3(tilt_rad(rng), tilt_rad(rng), yaw_rad(rng));
      in.attitude.euler_rad = in.position.euler_rad;
      in.attitude.euler_rate_radps = core::Vec3(rate_radps(rng), rate_radps(rng), rate_radps(rng));
      // The same attitude and rates as the vehicle's sensors give them; telemetry near hover.
      in.attitude.q_WB = core::quaternion_from_euler(in.attitude.euler_rad);
      in.attitude.gyro_B_radps = core::body_rates_from_euler_rates(in.attitude.euler_rad, in.attitude.euler_rate_radps);
      in.attitude.specific_force_B_mps2 = core::rotation_from_euler(in.attitude.euler_rad).row(2).transpose() * 9.81;
      in.attitude_command = core::AttitudeCommand::from_euler(
          core::Vec3(in.attitude.euler_rad.x(), in.attitude.euler_rad.y(), in.reference.yaw_rad),
          5.366 + 0.05 * in.position.vel_W_mps.x());
      in.attitude.rotor_speed_rpm = core::Vec4::Constant(2784.7) + 20.0 * in.attitude.euler_rate_radps.x() * core::Vec4(1.0, -1.0, 1.0, -1.0);
    }
    return t;
  }();
  return table;
}

std::array<core::Vec4, kInputCount> rotor_commands_rpm(double hover_rpm) {
  std::array<core::Vec4, kInputCount> t{};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> offset_rpm(-1.0, 1.0);
  constexpr std::size_t kQuarter = kInputCount / 4;
  for (std::size_t i = 0; i < kQuarter; ++i) {
    const core::Vec4 offset(offset_rpm(rng), offset_rpm(rng), offset_rpm(rng), offset_rpm(rng));
    t[i] = core::Vec4::Constant(hover_rpm) + offset;
    t[i + kQuarter] = core::Vec4::Constant(hover_rpm) - offset;
    t[i + 2 * kQuarter] = core::Vec4::Constant(hover_rpm) - offset;
    t[i + 3 * kQuarter] = core::Vec4::Constant(hover_rpm) + offset;
  }
  return t;
}

}  // namespace quadfault::bench
