#pragma once
// The reference plant's rigid body as its RK4 kernel (plant/src/rigid_body_rk4.hpp) reads it: the
// 13 states and the inertia. Internal (detail/): ReferencePlant holds them.
#include <array>

namespace quadfault::plant::detail {

/// Position (0-2, m) and velocity (3-5, m/s) of the combined centre of mass in the world frame,
/// q_WB = (w, x, y, z) (6-9, unit between steps), omega_B (10-12, rad/s).
using RigidBodyState = std::array<double, 13>;

/// The inertia about the combined centre of mass, body axes, and its inverse.
struct RigidBodyInertia {
  double inertia_B_kgm2[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  double inertia_inv_B[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  /// Both tensors diagonal (exactly: no products of inertia); then Euler's equations apply with
  /// euler_coupling = ((Jy - Jz) / Jx, (Jz - Jx) / Jy, (Jx - Jy) / Jz).
  bool principal_axes = true;
  double euler_coupling[3] = {0.0, 0.0, 0.0};

  /// Sets principal_axes and euler_coupling from the two tensors.
  void set_derived() noexcept {
    principal_axes = true;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != j && (inertia_B_kgm2[i][j] != 0.0 || inertia_inv_B[i][j] != 0.0)) principal_axes = false;
    const double Jx = inertia_B_kgm2[0][0], Jy = inertia_B_kgm2[1][1], Jz = inertia_B_kgm2[2][2];
    euler_coupling[0] = (Jy - Jz) / Jx;
    euler_coupling[1] = (Jz - Jx) / Jy;
    euler_coupling[2] = (Jx - Jy) / Jz;
  }
};

}  // namespace quadfault::plant::detail
