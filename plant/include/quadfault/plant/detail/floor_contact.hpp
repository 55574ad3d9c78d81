#pragma once
// The reference plant's floor (internal, detail/: ReferencePlant holds it; no Bullet, none of
// BulletPlant's code): the vehicle's collision box, half extents (L, L, kBodyHalfHeight_m) about the
// body origin as in BulletPlant, against the level floor z = 0. Its eight corners are the contact
// points, each a unilateral contact with Coulomb friction, solved once per physics step after the
// free RK4 step (a velocity-level time-stepping scheme: Stewart and Trinkle, "An implicit
// time-stepping scheme for rigid body dynamics with inelastic collisions and Coulomb friction",
// IJNME 39 (1996); solved by sequential impulses, projected Gauss-Seidel, as in Catto, "Iterative
// dynamics with temporal coherence", GDC 2005):
//
//   corner k at r_k = R (c_k - c) from the centre of mass, height d_k = p_z + e_z . r_k, velocity
//   u_k = v + omega_W x r_k; a corner below the floor at the end of the free step (d_k < 0) is a
//   contact, one up to 1 mm above it a speculative one. Impulses P_k = (lambda_x, lambda_y,
//   lambda_n) (world) at the contacts make the end velocity
//     v+ = v + sum P_k / M,   omega_B+ = omega_B + J^-1 sum (c_k - c) x R^T P_k,
//   with, per contact, 0 <= lambda_n _|_ u_k,z+ - b_k >= 0 (b_k = 0 below the floor: inelastic, no
//   restitution; above it, the end gap stays >= 0: floor_contact.cpp) and
//   |(lambda_x, lambda_y)| <= mu lambda_n, the tangential impulse opposing the slip, zero slip while
//   inside the cone (Coulomb, isotropic). Each row's impulse is lambda += (target - row velocity) / K
//   with K = 1 / M + (r x e)^T J^-1 (r x e) (Catto's effective mass), clamped, until no row changes
//   (at most 64 sweeps); each step starts from the last step's impulses (warm starting, Catto).
//
// The impulse is a force held over the step (the loads are held too), so the pose moves by half of
// what it adds to the velocity times h: p += h dv / 2, q <- q (x) (1, h domega_B / 4); a body at rest
// then stays exactly where it rests (the free step's drop h^2 g / 2 is undone). A corner still below
// the floor after that (the part of a landing step before the touch) is lifted out by a
// position-only normal projection, the same rows without friction on a pseudo-velocity aimed at
// -d_k / h (Catto's split impulse; no momentum is added, so no bounce).
//
// The friction coefficient is the one BulletPlant's ground contact ends up with: the default
// friction 0.5 of btRigidBodyConstructionInfo for the body and for the ground box (BulletPlant sets
// none), combined as their product (bullet3 btManifoldResult.cpp, calculateCombinedFriction),
// mu = 0.25; its restitution likewise 0 x 0.
#include <array>

#include "quadfault/core/types.hpp"
#include "quadfault/plant/detail/rigid_body.hpp"

namespace quadfault::plant::detail {

class FloorContact {
 public:
  /// The box's half extents about the body origin (m) and the Coulomb coefficient.
  FloorContact(const core::Vec3& half_extents_B_m, double friction) noexcept;

  /// The corners' offsets from the combined centre of mass com_B_m (body frame, from the origin).
  void set_centre_of_mass(const core::Vec3& com_B_m) noexcept;
  /// The farthest corner from the centre of mass plus the speculative margin: with the centre of
  /// mass above this height no corner is a contact (resolve() would change nothing).
  [[nodiscard]] double reach_m() const noexcept { return reach_m_; }

  /// Resolves the floor contact of the state x at the end of a free step of length h_s; returns
  /// whether the floor pushed (a contact impulse or a lift out of the floor).
  bool resolve(RigidBodyState& x, const RigidBodyInertia& inertia, double inv_mass_per_kg, double h_s) noexcept;

  static constexpr int kCorners = 8;

 private:
  std::array<core::Vec3, kCorners> corner_B_m_{};  ///< corner minus the centre of mass, body frame
  /// Last step's impulses at each corner (N s): normal, world X, world Y; 0 where it did not touch.
  std::array<std::array<double, 3>, kCorners> impulse_Ns_{};
  core::Vec3 half_extents_B_m_;
  double friction_;
  double reach_m_ = 0.0;
};

}  // namespace quadfault::plant::detail
