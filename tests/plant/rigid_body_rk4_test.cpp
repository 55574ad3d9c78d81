// The reference plant's fused, paired RK4 kernel (plant/src/rigid_body_rk4.hpp) against a textbook
// RK4 of the same equations written here with Eigen's own quaternion, rotation and cross product:
// one 13-state vector, f(t, x) evaluated four times, x + h/6 (k1 + 2 k2 + 2 k3 + k4), q renormalised.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <random>

#include "rigid_body_rk4.hpp"

namespace quadfault::plant::detail {
namespace {

using Vec13 = Eigen::Matrix<double, 13, 1>;
using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

/// Eq 3 at one stage: p' = v, v' = R f / M - g e_z - k/M v_rel |v_rel|, q' = q (0, w) / 2,
/// w' = J^-1 (tau - w x J w); R of the normalised q.
Vec13 textbook_rates(const Vec13& x, const Mat3& J, const StageLoads& l, double g) {
  const Eigen::Quaterniond q(x[6], x[7], x[8], x[9]);
  const Vec3 v = x.segment<3>(3), w = x.segment<3>(10);
  const Vec3 f_B(l.force_B_per_kg[0], l.force_B_per_kg[1], l.force_B_per_kg[2]);
  const Vec3 tau(l.torque_B_Nm[0], l.torque_B_Nm[1], l.torque_B_Nm[2]);
  const Vec3 air = v - Vec3(l.wind_W_mps[0], l.wind_W_mps[1], l.wind_W_mps[2]);
  const Vec3 drag = Vec3(l.drag_per_m[0], l.drag_per_m[1], l.drag_per_m[2]).cwiseProduct(air).cwiseProduct(air.cwiseAbs());
  const Eigen::Quaterniond q_dot = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  Vec13 k;
  k.segment<3>(0) = v;
  k.segment<3>(3) = q.normalized().toRotationMatrix() * f_B - drag - Vec3(0.0, 0.0, g);
  k.segment<4>(6) = 0.5 * Eigen::Vector4d(q_dot.w(), q_dot.x(), q_dot.y(), q_dot.z());
  k.segment<3>(10) = J.inverse() * (tau - w.cross(J * w));
  return k;
}

Vec13 textbook_rk4(const Vec13& x, const Mat3& J, const StageLoads (&l)[3], double g, double h) {
  const Vec13 k1 = textbook_rates(x, J, l[0], g);
  const Vec13 k2 = textbook_rates(x + 0.5 * h * k1, J, l[1], g);
  const Vec13 k3 = textbook_rates(x + 0.5 * h * k2, J, l[1], g);
  const Vec13 k4 = textbook_rates(x + h * k3, J, l[2], g);
  Vec13 next = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  next.segment<4>(6).normalize();
  return next;
}

RigidBodyInertia inertia_of(const Mat3& J) {
  RigidBodyInertia body;
  const Mat3 Ji = J.inverse();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      body.inertia_B_kgm2[i][j] = J(i, j);
      body.inertia_inv_B[i][j] = Ji(i, j);
    }
  }
  body.set_derived();
  return body;
}

/// A random state (tilted, turning at up to 3 rad/s, moving at up to 5 m/s) and loads (thrust about
/// 1 g, torques up to 0.05 N m, wind up to 4 m/s): with in_plane, three different stage loads with
/// in-plane force components (the turning-loads overload), otherwise one load held.
struct Case {
  Vec13 x;
  StageLoads loads[3];
};

Case random_case(std::mt19937_64& rng, bool in_plane) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Case c;
  for (int i = 0; i < 3; ++i) {
    c.x[i] = 2.0 * u(rng);
    c.x[3 + i] = 5.0 * u(rng);
    c.x[10 + i] = 3.0 * u(rng);
  }
  Eigen::Vector4d q(1.0, 0.3 * u(rng), 0.3 * u(rng), u(rng));
  c.x.segment<4>(6) = q.normalized();
  for (auto& l : c.loads) {
    l.force_B_per_kg[2] = 9.81 + u(rng);
    if (in_plane) {
      l.force_B_per_kg[0] = 0.5 * u(rng);
      l.force_B_per_kg[1] = 0.5 * u(rng);
    }
    for (int i = 0; i < 3; ++i) {
      l.torque_B_Nm[i] = 0.05 * u(rng);
      l.drag_per_m[i] = 0.03 * (1.0 + 0.5 * u(rng));
      l.wind_W_mps[i] = 4.0 * u(rng);
    }
  }
  if (!in_plane) c.loads[1] = c.loads[2] = c.loads[0];  // the held-loads overload
  return c;
}

/// Largest difference over 1000 steps of 1 ms (the loads held), per state, of kernel and textbook.
double worst_difference(const Mat3& J, bool in_plane, unsigned seed) {
  std::mt19937_64 rng(seed);
  const RigidBodyInertia body = inertia_of(J);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Case c = random_case(rng, in_plane);
    RigidBodyState x;
    for (int i = 0; i < 13; ++i) x[static_cast<std::size_t>(i)] = c.x[i];
    Vec13 reference = c.x;
    for (int step = 0; step < 1000; ++step) {
      RigidBodyState next;
      if (in_plane)
        rigid_body_rk4_step(x, body, c.loads[0], c.loads[1], c.loads[2], 9.81, 1e-3, next);
      else
        rigid_body_rk4_step(x, body, c.loads[0], 9.81, 1e-3, next);
      x = next;
      reference = textbook_rk4(reference, J, c.loads, 9.81, 1e-3);
    }
    for (int i = 0; i < 13; ++i) worst = std::max(worst, std::abs(x[static_cast<std::size_t>(i)] - reference[i]));
  }
  return worst;
}

// The two compute the same RK4 in another order of operations (the kernel folds q's half into the
// step sizes, divides the drag by the mass beforehand, uses Euler's equations on principal axes),
// so they differ by rounding only: over 1000 steps of states of order 1-10, measured at most
// 2.9e-14 (seeds 1-6). Tolerance 1e-12 in every state; one sign flipped in v' or omega' of
// the kernel makes it 10 or more (tried).
TEST(RigidBodyRk4, PrincipalAxesMatchTheTextbookRk4) {
  const Mat3 J = Vec3(0.0033, 0.0033, 0.0058).asDiagonal();
  EXPECT_LT(worst_difference(J, false, 1), 1e-12);
  EXPECT_LT(worst_difference(J, true, 2), 1e-12);
}

TEST(RigidBodyRk4, ProductsOfInertiaMatchTheTextbookRk4) {
  // A payload 5 cm off the centre gives products of inertia of this order.
  Mat3 J;
  J << 0.0041, -0.0002, 0.0003, -0.0002, 0.0038, 0.0001, 0.0003, 0.0001, 0.0064;
  ASSERT_FALSE(inertia_of(J).principal_axes);
  EXPECT_LT(worst_difference(J, false, 3), 1e-12);
  EXPECT_LT(worst_difference(J, true, 4), 1e-12);
}

TEST(RigidBodyRk4, UnequalPrincipalMomentsMatchTheTextbookRk4) {
  // Jx != Jy: every coupling term of Euler's equations is non-zero.
  const Mat3 J = Vec3(0.0029, 0.0041, 0.0063).asDiagonal();
  ASSERT_TRUE(inertia_of(J).principal_axes);
  EXPECT_LT(worst_difference(J, false, 5), 1e-12);
  EXPECT_LT(worst_difference(J, true, 6), 1e-12);
}

}  // namespace
}  // namespace quadfault::plant::detail
