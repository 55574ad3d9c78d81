#include "quadfault/plant/detail/rotor_telemetry.hpp"

#include <cmath>

namespace quadfault::plant {

RotorTelemetry::RotorTelemetry(double time_constant_s, double dt_s, const core::Vec4& initial_rpm) noexcept
    : gain_(time_constant_s > 0.0 ? -std::expm1(-dt_s / time_constant_s) : 1.0), speed_rpm_(initial_rpm) {}

}  // namespace quadfault::plant
