#pragma once
// The vehicle of Table 1 and eq 1-4.
#include "quadfault/core/types.hpp"

namespace quadfault::core {

struct VehicleParams {
  double mass_kg = 0.547;                                ///< m, Table 1
  Vec3 inertia_kgm2 = Vec3(0.0033, 0.0033, 0.0058);      ///< (Ixx, Iyy, Izz), Table 1
  double arm_m = 0.2;                                    ///< L, rotor to centre of mass (eq 1)
  Vec3 drag_coeff_kgpm = Vec3(0.017, 0.017, 0.017);      ///< (kx, ky, kz): F = -k .* v .* |v| (eq 3)
  double gravity_mps2 = 9.81;                            ///< g

  /// Throws InvalidParameter naming the field and value when a value is non-finite or out of range.
  void validate() const;
};

}  // namespace quadfault::core
