#pragma once
// Seeded inputs the benchmarks cycle through, so that no call sees a constant input and the
// compiler cannot fold a step away.
#include <array>
#include <cstddef>

#include "quadfault/core/types.hpp"

namespace quadfault::bench {

/// Power of two: callers index with (i & (kInputCount - 1)).
inline constexpr std::size_t kInputCount = 64;

struct ControllerInputs {
  core::PositionMeasurement position;
  core::Reference reference;
  core::AttitudeMeasurement attitude;
  /// A command near hover for an attitude step on another input: this input's tilt and heading
  /// (ZYX Euler form, AttitudeCommand::from_euler), thrust within 1 % of m g.
  core::AttitudeCommand attitude_command;
};

/// Near-hover states around a reference at (0, 0, 1) m: position errors within 0.3 m, speeds
/// within 0.5 m/s, tilts within 0.15 rad, any heading. The second half mirrors the position and
/// velocity errors of the first, so a controller's integral of z1 (eq 15) stays bounded however
/// long the benchmark cycles.
[[nodiscard]] const std::array<ControllerInputs, kInputCount>& controller_inputs();

/// Rotor speed commands within 1 RPM of hover_rpm, rotor order of eq 1, in four quarters
/// (+o, -o, -o, +o): the torque of a cycle sums to zero and so does the angular velocity it leaves,
/// so a hovering plant driven open loop by them stays near its start however long it runs.
[[nodiscard]] std::array<core::Vec4, kInputCount> rotor_commands_rpm(double hover_rpm);

}  // namespace quadfault::bench
