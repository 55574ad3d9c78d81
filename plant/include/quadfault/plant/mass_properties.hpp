#pragma once
// Mass, centre of mass and inertia of the vehicle with the payloads of a VehicleCondition attached
// (the payload studies of Fig 7a and Fig 10 change m and I of eq 3 during a flight).
#include "quadfault/core/vehicle_params.hpp"
#include "quadfault/plant/attitude_kinematics.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::plant {

struct MassProperties {
  double mass_kg = 0.0;                         ///< total mass
  core::Vec3 com_B_m = core::Vec3::Zero();      ///< combined centre of mass, from the body origin (nominal CoM)
  Mat3 inertia_B_kgm2 = Mat3::Zero();           ///< full inertia tensor about com_B_m, body axes
};

/// The vehicle of Table 1 (a rigid body, diagonal inertia about its own CoM, the body origin) plus
/// the point masses of condition.attached: M = m + sum m_j, c = sum m_j o_j / M,
/// J_c = diag(I) + sum m_j (|o_j|^2 1 - o_j o_j^T) - M (|c|^2 1 - c c^T) (parallel-axis theorem).
[[nodiscard]] MassProperties mass_properties(const core::VehicleParams& vehicle,
                                             const VehicleCondition& condition) noexcept;

/// True when the two conditions carry the same payloads (so the mass properties are unchanged).
[[nodiscard]] bool same_payloads(const VehicleCondition& a, const VehicleCondition& b) noexcept;

}  // namespace quadfault::plant
