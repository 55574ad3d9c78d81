#include "quadfault/plant/detail/floor_contact.hpp"

#include <algorithm>
#include <cmath>

namespace quadfault::plant::detail {
namespace {

using Matrix3 = Eigen::Matrix3d;

/// Sequential-impulse sweeps at most, and the impulse change (N s) below which a sweep ends them:
/// 1e-8 N s is 2e-6 of the weight's impulse over a 1 ms step (5.4e-3 N s), a velocity of ~5e-8
/// m/s at a corner. A box resting on four corners (a support the impulses share in no unique way)
/// converges slowly: fig10a dob sits 1 s in 15 sweeps a step on average (26 at 1e-10 N s, with the
/// same trace to 1e-10 m).
constexpr int kMaxSweeps = 64;
constexpr double kConverged_Ns = 1e-8;
/// Corners up to this far above the floor at the end of the free step are candidate contacts
/// (speculative: the impulses at the others may bring them down within the step).
constexpr double kSpeculative_m = 1e-3;
/// Penetration (m) the position projection leaves alone: rounding of a body at rest.
constexpr double kPenetrationSlop_m = 1e-12;

/// One constraint row: a world direction e at a corner r (body frame, from the centre of mass):
/// r x e (body frame), J^-1 (r x e) and 1 / K, K = 1 / M + (r x e) . J^-1 (r x e).
struct Row {
  core::Vec3 arm_cross_dir_B;
  core::Vec3 angular_response_B;
  double inv_effective_mass = 0.0;
  void set(const core::Vec3& r_B, const core::Vec3& dir_B, const Matrix3& inertia_inv_B, double inv_mass) noexcept {
    arm_cross_dir_B = r_B.cross(dir_B);
    angular_response_B = inertia_inv_B * arm_cross_dir_B;
    inv_effective_mass = 1.0 / (inv_mass + arm_cross_dir_B.dot(angular_response_B));
  }
};

/// The body's velocity while the impulses are applied: v (world) and omega_B.
struct Twist {
  core::Vec3 vel_W_mps;
  core::Vec3 omega_B_radps;
  /// The row's velocity e . (v + omega x r) = e_W . v + omega_B . (r x e)_B.
  [[nodiscard]] double along(int axis, const Row& row) const noexcept {
    return vel_W_mps[axis] + omega_B_radps.dot(row.arm_cross_dir_B);
  }
  void apply(int axis, const Row& row, double impulse_Ns, double inv_mass) noexcept {
    vel_W_mps[axis] += impulse_Ns * inv_mass;
    omega_B_radps += impulse_Ns * row.angular_response_B;
  }
};

/// q (x) (1, theta_B / 2), renormalised: q turned by the small body-frame angle theta_B.
void turn(RigidBodyState& x, const core::Vec3& theta_B_rad) noexcept {
  const Eigen::Quaterniond q(x[kQuat], x[kQuat + 1], x[kQuat + 2], x[kQuat + 3]);
  const Eigen::Quaterniond dq(1.0, 0.5 * theta_B_rad.x(), 0.5 * theta_B_rad.y(), 0.5 * theta_B_rad.z());
  const Eigen::Quaterniond turned = (q * dq).normalized();
  x[kQuat] = turned.w();
  x[kQuat + 1] = turned.x();
  x[kQuat + 2] = turned.y();
  x[kQuat + 3] = turned.z();
}

}  // namespace

FloorContact::FloorContact(const core::Vec3& half_extents_B_m, double friction) noexcept
    : half_extents_B_m_(half_extents_B_m), friction_(friction) {
  set_centre_of_mass(core::Vec3::Zero());
}

void FloorContact::set_centre_of_mass(const core::Vec3& com_B_m) noexcept {
  reach_m_ = 0.0;
  for (int k = 0; k < kCorners; ++k) {
    const core::Vec3 sign((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
    corner_B_m_[static_cast<std::size_t>(k)] = sign.cwiseProduct(half_extents_B_m_) - com_B_m;
    reach_m_ = std::max(reach_m_, corner_B_m_[static_cast<std::size_t>(k)].norm() + kSpeculative_m);
  }
}

bool FloorContact::resolve(RigidBodyState& x, const RigidBodyInertia& inertia, double inv_mass, double h) noexcept {
  Matrix3 inertia_inv_B;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) inertia_inv_B(i, j) = inertia.inertia_inv_B[i][j];
  const Twist free{core::Vec3(x[kVel], x[kVel + 1], x[kVel + 2]), core::Vec3(x[kOmega], x[kOmega + 1], x[kOmega + 2])};
  Matrix3 R_WB = rotation_W_B(x);
  // Candidates: the corners below the floor, or near it, at the end of the free step (gap d, normal
  // velocity u). The impulse acts as a force held over the step, so it moves the corner by
  // h (u+ - u) / 2: the end gap is d + h (u+ - u) / 2. Each one's normal target b (u+ >= b):
  //  - below (d < 0, it touched within the step): b = 0, inelastic (Stewart and Trinkle's
  //    0 <= lambda_n _|_ u+ >= 0). A body at rest (u = -g h, d = -g h^2 / 2) gets du = g h, which
  //    moves it back up by exactly g h^2 / 2: it stays. A landing corner ends at most |u| h / 2
  //    above the floor; one still below is lifted out by the position projection further down;
  //  - above (d >= 0, speculative): no penetration by the end of the step, end gap >= 0, i.e.
  //    b = u - 2 d / h, which only bites when the other corners' impulses push this one down
  //    (without it a box held level by its corners chatters between touching sets).
  constexpr int kAxis[3] = {2, 0, 1};  // rows: normal (world Z), then the tangents world X, Y
  int contact[kCorners];
  double target_mps[kCorners];
  Row rows[kCorners][3];
  int count = 0;
  const core::Vec3 up_B = R_WB.row(2).transpose();
  for (int k = 0; k < kCorners; ++k) {
    const core::Vec3& r_B = corner_B_m_[static_cast<std::size_t>(k)];
    const double height_m = x[kPos + 2] + up_B.dot(r_B);
    const double normal_mps = free.vel_W_mps.z() + free.omega_B_radps.dot(r_B.cross(up_B));
    if (height_m >= kSpeculative_m && height_m + h * normal_mps >= 0.0) {
      impulse_Ns_[static_cast<std::size_t>(k)] = {0.0, 0.0, 0.0};
      continue;
    }
    for (int i = 0; i < 3; ++i) rows[count][i].set(r_B, R_WB.row(kAxis[i]).transpose(), inertia_inv_B, inv_mass);
    target_mps[count] = height_m < 0.0 ? 0.0 : normal_mps - 2.0 * height_m / h;
    contact[count++] = k;
  }
  if (count == 0) return false;

  // Velocity level: inelastic normal impulses and Coulomb friction, warm-started.
  Twist twist = free;
  for (int c = 0; c < count; ++c) {
    const auto& warm = impulse_Ns_[static_cast<std::size_t>(contact[c])];
    for (int i = 0; i < 3; ++i) twist.apply(kAxis[i], rows[c][i], warm[static_cast<std::size_t>(i)], inv_mass);
  }
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double largest_change_Ns = 0.0;
    for (int c = 0; c < count; ++c) {
      auto& impulse = impulse_Ns_[static_cast<std::size_t>(contact[c])];
      // Normal: 0 <= lambda_n _|_ u_z+ - b >= 0.
      const Row& normal = rows[c][0];
      const double normal_Ns =
          std::max(0.0, impulse[0] + (target_mps[c] - twist.along(2, normal)) * normal.inv_effective_mass);
      twist.apply(2, normal, normal_Ns - impulse[0], inv_mass);
      largest_change_Ns = std::max(largest_change_Ns, std::abs(normal_Ns - impulse[0]));
      impulse[0] = normal_Ns;
      // Friction: the impulse that stops the slip, cut back to the cone |lambda_t| <= mu lambda_n.
      double tx_Ns = impulse[1] - twist.along(0, rows[c][1]) * rows[c][1].inv_effective_mass;
      double ty_Ns = impulse[2] - twist.along(1, rows[c][2]) * rows[c][2].inv_effective_mass;
      const double limit_Ns = friction_ * normal_Ns;
      const double magnitude2_Ns2 = tx_Ns * tx_Ns + ty_Ns * ty_Ns;
      if (magnitude2_Ns2 > limit_Ns * limit_Ns) {
        const double scale = limit_Ns > 0.0 ? limit_Ns / std::sqrt(magnitude2_Ns2) : 0.0;
        tx_Ns *= scale;
        ty_Ns *= scale;
      }
      twist.apply(0, rows[c][1], tx_Ns - impulse[1], inv_mass);
      twist.apply(1, rows[c][2], ty_Ns - impulse[2], inv_mass);
      largest_change_Ns = std::max({largest_change_Ns, std::abs(tx_Ns - impulse[1]), std::abs(ty_Ns - impulse[2])});
      impulse[1] = tx_Ns;
      impulse[2] = ty_Ns;
    }
    if (largest_change_Ns < kConverged_Ns) break;
  }
  bool pushed = false;
  for (int c = 0; c < count; ++c) pushed = pushed || impulse_Ns_[static_cast<std::size_t>(contact[c])][0] > 0.0;
  if (!pushed) return false;  // speculative candidates only, none touched: the free step stands

  // The impulse as a force held over the step: the pose moves by h/2 of the velocity it adds.
  const core::Vec3 dv_W = twist.vel_W_mps - free.vel_W_mps;
  const core::Vec3 domega_B = twist.omega_B_radps - free.omega_B_radps;
  for (int i = 0; i < 3; ++i) {
    x[kPos + i] += 0.5 * h * dv_W[i];
    x[kVel + i] = twist.vel_W_mps[i];
    x[kOmega + i] = twist.omega_B_radps[i];
  }
  turn(x, 0.5 * h * domega_B);

  // Position level: lift what is still below the floor out of it (normal rows, no friction).
  R_WB = rotation_W_B(x);
  double depth_m[kCorners];
  count = 0;
  for (int k = 0; k < kCorners; ++k) {
    const double height_m = x[kPos + 2] + R_WB.row(2).dot(corner_B_m_[static_cast<std::size_t>(k)]);
    if (height_m < -kPenetrationSlop_m) {
      rows[count][0].set(corner_B_m_[static_cast<std::size_t>(k)], R_WB.row(2).transpose(), inertia_inv_B,
                         inv_mass);
      depth_m[count++] = -height_m;
    }
  }
  if (count == 0) return true;
  Twist pseudo{core::Vec3::Zero(), core::Vec3::Zero()};
  double lift_Ns[kCorners] = {};
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double largest_change_Ns = 0.0;
    for (int c = 0; c < count; ++c) {
      const Row& normal = rows[c][0];
      const double lift =
          std::max(0.0, lift_Ns[c] + (depth_m[c] / h - pseudo.along(2, normal)) * normal.inv_effective_mass);
      pseudo.apply(2, normal, lift - lift_Ns[c], inv_mass);
      largest_change_Ns = std::max(largest_change_Ns, std::abs(lift - lift_Ns[c]));
      lift_Ns[c] = lift;
    }
    if (largest_change_Ns < kConverged_Ns) break;
  }
  for (int i = 0; i < 3; ++i) x[kPos + i] += h * pseudo.vel_W_mps[i];
  turn(x, h * pseudo.omega_B_radps);
  return true;
}

}  // namespace quadfault::plant::detail
