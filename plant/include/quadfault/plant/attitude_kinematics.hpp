#pragma once
// The plant's names for the suite's attitude kinematics (core/attitude_kinematics.hpp, the one
// place they are written).
#include "quadfault/core/attitude_kinematics.hpp"

namespace quadfault::plant {

using core::Mat3;
using core::euler_from_rotation;
using core::euler_rates_from_body_rates;
using core::rotation_from_euler;

}  // namespace quadfault::plant
