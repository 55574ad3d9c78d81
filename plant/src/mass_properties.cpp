#include "quadfault/plant/mass_properties.hpp"

namespace quadfault::plant {
namespace {

/// Inertia of a point mass at offset r about the origin: m (|r|^2 1 - r r^T).
Mat3 point_inertia(double mass_kg, const core::Vec3& r_m) noexcept {
  return mass_kg * (r_m.squaredNorm() * Mat3::Identity() - r_m * r_m.transpose());
}

}  // namespace

MassProperties mass_properties(const core::VehicleParams& vehicle,
                               const VehicleCondition& condition) noexcept {
  MassProperties props;
  props.mass_kg = vehicle.mass_kg;
  Mat3 inertia_origin = vehicle.inertia_kgm2.asDiagonal();
  core::Vec3 first_moment = core::Vec3::Zero();
  for (int j = 0; j < condition.attached_count; ++j) {
    const AttachedMass& payload = condition.attached[static_cast<std::size_t>(j)];
    props.mass_kg += payload.mass_kg;
    first_moment += payload.mass_kg * payload.offset_B_m;
    inertia_origin += point_inertia(payload.mass_kg, payload.offset_B_m);
  }
  props.com_B_m = first_moment / props.mass_kg;
  props.inertia_B_kgm2 = inertia_origin - point_inertia(props.mass_kg, props.com_B_m);
  return props;
}

bool same_payloads(const VehicleCondition& a, const VehicleCondition& b) noexcept {
  if (a.attached_count != b.attached_count) return false;
  for (int j = 0; j < a.attached_count; ++j) {
    const auto i = static_cast<std::size_t>(j);
    if (a.attached[i].mass_kg != b.attached[i].mass_kg ||
        a.attached[i].offset_B_m != b.attached[i].offset_B_m)
      return false;
  }
  return true;
}

}  // namespace quadfault::plant
