#pragma once
// The reference plant's rigid body as its RK4 kernel (plant/src/rigid_body_rk4.hpp) reads it: the
// 13 states, their rotation R(q) and the inertia. Internal (detail/): ReferencePlant holds them.
#include <Eigen/Core>
#include <array>

namespace quadfault::plant::detail {

/// Where each block of RigidBodyState starts: position p_W (m) and velocity v_W (m/s) of the
/// combined centre of mass, world frame; q_WB = (w, x, y, z), unit between steps; omega_B (rad/s).
/// Each block starts where the last ends (p 3, v 3, q 4, omega 3).
inline constexpr int kPos = 0, kVel = kPos + 3, kQuat = kVel + 3, kOmega = kQuat + 4, kStates = kOmega + 3;

/// The 13 states, laid out as above.
using RigidBodyState = std::array<double, kStates>;

/// R_WB of the state's q_WB = (w, a, b, c), unit between steps: R = 1 + 2 (w [v]x + [v]x^2),
/// v = (a, b, c). The plant's step and its floor both read the attitude through this one function.
[[nodiscard]] inline Eigen::Matrix3d rotation_W_B(const RigidBodyState& x) noexcept {
  const double w = x[kQuat], a = x[kQuat + 1], b = x[kQuat + 2], c = x[kQuat + 3];
  Eigen::Matrix3d R;
  R << 1.0 - 2.0 * (b * b + c * c), 2.0 * (a * b - w * c), 2.0 * (a * c + w * b),
       2.0 * (a * b + w * c), 1.0 - 2.0 * (a * a + c * c), 2.0 * (b * c - w * a),
       2.0 * (a * c - w * b), 2.0 * (b * c + w * a), 1.0 - 2.0 * (a * a + b * b);
  return R;
}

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
