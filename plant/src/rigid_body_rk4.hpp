#pragma once
// The reference plant's inner loop: one classic RK4 step of eq 3's 13 rigid-body states under loads
// held over each stage, the stages fused and written in pairs of doubles (GCC/Clang vector
// extensions: two lanes, SSE2 on x86-64, NEON on AArch64; no -march needed). Internal: ReferencePlant
// calls it; tests/plant/rigid_body_rk4_test.cpp checks it against a textbook RK4 of the same equations.
//
// States (detail::RigidBodyState), loads per stage (StageLoads):
//   p' = v,
//   v' = R(q / |q|) f_B / M - g e_z - (k / M) .* v_rel .* |v_rel|,  v_rel = v - wind      (eq 3)
//   q' = q (x) (0, omega_B) / 2,
//   omega_B' = J^-1 (tau_B - omega_B x J omega_B)                                            (eq 3)
// with principal axes J = diag(Jx, Jy, Jz) the last is Euler's equations,
//   omega_x' = tau_x / Jx + (Jy - Jz) / Jx omega_y omega_z  (and cyclically).
// RK4, k_i the stage rates, the loads at the stage times 0, h/2, h/2, h:
//   x2 = x + h/2 k1, x3 = x + h/2 k2, x4 = x + h k3,  x+ = x + h/6 (k1 + 2 k2 + 2 k3 + k4),
// and q+ renormalised.
#include <cmath>
#include <cstdint>

#include "quadfault/plant/detail/rigid_body.hpp"

namespace quadfault::plant::detail {

/// What stays fixed over one RK4 stage, divided by the mass where eq 3 divides.
struct StageLoads {
  double force_B_per_kg[3] = {0.0, 0.0, 0.0};  ///< f_B / M (m/s^2), about the centre of mass
  double torque_B_Nm[3] = {0.0, 0.0, 0.0};     ///< tau_B about the centre of mass
  double drag_per_m[3] = {0.0, 0.0, 0.0};      ///< k .* drag multiplier / M (1/m)
  double wind_W_mps[3] = {0.0, 0.0, 0.0};
};

namespace rk4_detail {

using d2 = double __attribute__((vector_size(16)));  ///< two doubles, lane 0 and lane 1
using i2 = std::int64_t __attribute__((vector_size(16)));

inline d2 splat(double x) noexcept { return d2{x, x}; }
inline d2 swapped(d2 x) noexcept { return __builtin_shufflevector(x, x, 1, 0); }
inline d2 abs2(d2 x) noexcept { return (d2)((i2)x & i2{INT64_MAX, INT64_MAX}); }
/// x with lane 0's sign flipped.
inline d2 negate_lane0(d2 x) noexcept { return (d2)((i2)x ^ i2{INT64_MIN, 0}); }

/// The states in pairs; the second lane of p2, v2 and w2 is 0 and stays 0.
struct Packed {
  d2 p01, p2, v01, v2, q01, q23, w01, w2;  ///< (px, py), (pz, 0), ..., q01 = (w, x), q23 = (y, z)
};

/// The stage rates of (v, q, omega), and q' doubled: dq = 2 q' (the half is in the step sizes).
struct Rates {
  d2 v01, v2, q01, q23, w01, w2;
};

/// One stage's loads in pairs, tau / J for Euler's equations included.
struct PackedLoads {
  double fx, fy, fz;  ///< f_B / M
  d2 tJ01, tJ2;       ///< tau_B / J per axis (principal axes)
  d2 drag01, drag2, wind01, wind2;
  const double* torque_B_Nm;
};

inline PackedLoads packed(const StageLoads& l, const RigidBodyInertia& body) noexcept {
  const auto& Ji = body.inertia_inv_B;
  return {l.force_B_per_kg[0],
          l.force_B_per_kg[1],
          l.force_B_per_kg[2],
          d2{l.torque_B_Nm[0] * Ji[0][0], l.torque_B_Nm[1] * Ji[1][1]},
          d2{l.torque_B_Nm[2] * Ji[2][2], 0.0},
          d2{l.drag_per_m[0], l.drag_per_m[1]},
          d2{l.drag_per_m[2], 0.0},
          d2{l.wind_W_mps[0], l.wind_W_mps[1]},
          d2{l.wind_W_mps[2], 0.0},
          l.torque_B_Nm};
}

/// Eq 3's rates at one stage. kInPlane: f_B has X or Y components (otherwise only f_z is read).
/// kPrincipal: Euler's equations (RigidBodyInertia::principal_axes).
template <bool kInPlane, bool kPrincipal>
[[gnu::always_inline]] inline Rates rates(const Packed& x, const PackedLoads& l, const RigidBodyInertia& body,
                                          double gravity_mps2) noexcept {
  Rates k;
  // R(q / |q|) = 1 + s (w [u]x + [u]x^2), u = (x, y, z) of q (here a, b, c), s = 2 / |q|^2.
  const d2 sq01 = x.q01 * x.q01, sq23 = x.q23 * x.q23, sum = sq01 + sq23;
  const double s = 2.0 / (sum[0] + sum[1]);
  const d2 wb_ac = x.q01 * x.q23;  // (w b, a c)
  const d2 wa_bc = __builtin_shufflevector(x.q01, x.q23, 0, 2) * __builtin_shufflevector(x.q01, x.q23, 1, 3);
  const double sfz = s * l.fz;
  // R's third column times f_z: s (ac + wb), s (bc - wa), 1 - s (a^2 + b^2).
  d2 f01 = splat(sfz) * d2{wb_ac[0] + wb_ac[1], wa_bc[1] - wa_bc[0]};
  double f2 = l.fz - sfz * (sq01[1] + sq23[0]);
  if constexpr (kInPlane) {
    const double w = x.q01[0], a = x.q01[1], b = x.q23[0], c = x.q23[1];
    const double sfx = s * l.fx, sfy = s * l.fy;
    f01 += d2{(l.fx - sfx * (sq23[0] + sq23[1])) + sfy * (a * b - w * c),
              sfx * (a * b + w * c) + (l.fy - sfy * (sq01[1] + sq23[1]))};
    f2 += sfx * (wb_ac[1] - wb_ac[0]) + sfy * (wa_bc[1] + wa_bc[0]);
  }
  const d2 air01 = x.v01 - l.wind01, air2 = x.v2 - l.wind2;
  k.v01 = f01 - l.drag01 * air01 * abs2(air01);
  k.v2 = d2{f2 - gravity_mps2, 0.0} - l.drag2 * air2 * abs2(air2);
  // 2 q' = q (x) (0, omega):  (w', a') = p (-a, w) + q (-b, -c) + r (-c, b),
  //                           (b', c') = r (-a, w) + q (w, a) - p (-c, b).
  const d2 P = splat(x.w01[0]), Q = splat(x.w01[1]), R = splat(x.w2[0]);
  const d2 A = negate_lane0(swapped(x.q01)), C = negate_lane0(swapped(x.q23));
  k.q01 = P * A - Q * x.q23 + R * C;
  k.q23 = R * A + Q * x.q01 - P * C;
  if constexpr (kPrincipal) {
    // (p', q') = tau/J + coupling .* (q r, r p), r' = tau_z/Jz + coupling_z p q.
    const d2 qr_rp = __builtin_shufflevector(x.w01, x.w2, 1, 2) * __builtin_shufflevector(x.w2, x.w01, 0, 2);
    k.w01 = l.tJ01 + d2{body.euler_coupling[0], body.euler_coupling[1]} * qr_rp;
    k.w2 = l.tJ2 + d2{body.euler_coupling[2] * (x.w01[0] * x.w01[1]), 0.0};
  } else {
    const auto& J = body.inertia_B_kgm2;
    const auto& Ji = body.inertia_inv_B;
    const double p = x.w01[0], q = x.w01[1], r = x.w2[0];
    const double hx = J[0][0] * p + J[0][1] * q + J[0][2] * r;
    const double hy = J[1][0] * p + J[1][1] * q + J[1][2] * r;
    const double hz = J[2][0] * p + J[2][1] * q + J[2][2] * r;
    const double nx = l.torque_B_Nm[0] - (q * hz - r * hy);
    const double ny = l.torque_B_Nm[1] - (r * hx - p * hz);
    const double nz = l.torque_B_Nm[2] - (p * hy - q * hx);
    k.w01 = d2{Ji[0][0] * nx + Ji[0][1] * ny + Ji[0][2] * nz, Ji[1][0] * nx + Ji[1][1] * ny + Ji[1][2] * nz};
    k.w2 = d2{Ji[2][0] * nx + Ji[2][1] * ny + Ji[2][2] * nz, 0.0};
  }
  return k;
}

/// x + c k for the states a stage reads (p is not read: its rate is the stage's v).
[[gnu::always_inline]] inline Packed advanced(const Packed& x, double c, const Rates& k) noexcept {
  const d2 cv = splat(c), cq = splat(0.5 * c);
  return {x.p01, x.p2, x.v01 + cv * k.v01, x.v2 + cv * k.v2, x.q01 + cq * k.q01, x.q23 + cq * k.q23,
          x.w01 + cv * k.w01, x.w2 + cv * k.w2};
}

/// Running sums of the weighted stage rates, k1 + 2 k2 + 2 k3 + k4, with p's rates the stage v.
struct RateSum {
  d2 p01, p2, v01, v2, q01, q23, w01, w2;
  void add(double weight, const Packed& stage, const Rates& k) noexcept {
    const d2 wt = splat(weight);
    p01 += wt * stage.v01;
    p2 += wt * stage.v2;
    v01 += wt * k.v01;
    v2 += wt * k.v2;
    q01 += wt * k.q01;
    q23 += wt * k.q23;
    w01 += wt * k.w01;
    w2 += wt * k.w2;
  }
};

template <bool kInPlane, bool kPrincipal>
[[gnu::always_inline]] inline void step(const RigidBodyState& in, const RigidBodyInertia& body, const PackedLoads& l0,
                                        const PackedLoads& l1, const PackedLoads& l2, double gravity_mps2, double h,
                                        RigidBodyState& out) noexcept {
  static_assert(kPos == 0 && kVel == 3 && kQuat == 6 && kOmega == 10 && kStates == 13,
                "out below lists the states in this order");
  const Packed x{{in[kPos], in[kPos + 1]},   {in[kPos + 2], 0.0},         {in[kVel], in[kVel + 1]},
                 {in[kVel + 2], 0.0},        {in[kQuat], in[kQuat + 1]},  {in[kQuat + 2], in[kQuat + 3]},
                 {in[kOmega], in[kOmega + 1]}, {in[kOmega + 2], 0.0}};
  const Rates k1 = rates<kInPlane, kPrincipal>(x, l0, body, gravity_mps2);
  RateSum sum{x.v01, x.v2, k1.v01, k1.v2, k1.q01, k1.q23, k1.w01, k1.w2};
  const Packed x2 = advanced(x, 0.5 * h, k1);
  const Rates k2 = rates<kInPlane, kPrincipal>(x2, l1, body, gravity_mps2);
  sum.add(2.0, x2, k2);
  const Packed x3 = advanced(x, 0.5 * h, k2);
  const Rates k3 = rates<kInPlane, kPrincipal>(x3, l1, body, gravity_mps2);
  sum.add(2.0, x3, k3);
  const Packed x4 = advanced(x, h, k3);
  const Rates k4 = rates<kInPlane, kPrincipal>(x4, l2, body, gravity_mps2);
  sum.add(1.0, x4, k4);
  const d2 h6 = splat(h / 6.0), h12 = splat(h / 12.0);  // dq is 2 q'
  const d2 p01 = x.p01 + h6 * sum.p01, p2 = x.p2 + h6 * sum.p2, v01 = x.v01 + h6 * sum.v01,
           v2 = x.v2 + h6 * sum.v2, w01 = x.w01 + h6 * sum.w01, w2 = x.w2 + h6 * sum.w2;
  d2 q01 = x.q01 + h12 * sum.q01, q23 = x.q23 + h12 * sum.q23;
  // Renormalised: 1 / |q| by one Newton step from 1, (3 - |q|^2) / 2, whose relative error
  // 3/8 (|q|^2 - 1)^2 is below 4e-17 while ||q|^2 - 1| < 1e-8 (RK4's error in the norm is about
  // (h |omega|)^5, 1e-10 at 100 rad/s); beyond that 1 / sqrt(|q|^2). No square root or division on
  // the chain from one step's q to the next.
  const d2 norm2 = q01 * q01 + q23 * q23;
  const double n2 = norm2[0] + norm2[1];
  const d2 inv_norm = splat(std::abs(n2 - 1.0) < 1e-8 ? 0.5 * (3.0 - n2) : 1.0 / std::sqrt(n2));
  q01 *= inv_norm;
  q23 *= inv_norm;
  out = {p01[0], p01[1], p2[0], v01[0], v01[1], v2[0], q01[0], q01[1], q23[0], q23[1], w01[0], w01[1], w2[0]};
}

template <bool kPrincipal>
void step_held(const RigidBodyState& in, const RigidBodyInertia& body, const StageLoads& loads, double gravity_mps2,
               double h, RigidBodyState& out) noexcept {
  const PackedLoads l = packed(loads, body);
  step<false, kPrincipal>(in, body, l, l, l, gravity_mps2, h, out);
}

template <bool kPrincipal>
void step_turning(const RigidBodyState& in, const RigidBodyInertia& body, const StageLoads& start,
                  const StageLoads& middle, const StageLoads& end, double gravity_mps2, double h,
                  RigidBodyState& out) noexcept {
  step<true, kPrincipal>(in, body, packed(start, body), packed(middle, body), packed(end, body), gravity_mps2, h, out);
}

}  // namespace rk4_detail

/// One RK4 step h of eq 3 from `in` to `out` under loads held over the step, with no in-plane force.
inline void rigid_body_rk4_step(const RigidBodyState& in, const RigidBodyInertia& body, const StageLoads& loads,
                                double gravity_mps2, double h, RigidBodyState& out) noexcept {
  if (body.principal_axes) return rk4_detail::step_held<true>(in, body, loads, gravity_mps2, h, out);
  rk4_detail::step_held<false>(in, body, loads, gravity_mps2, h, out);
}

/// The same with the loads as they are at the stage times 0, h/2 (the second and third stages) and
/// h, in-plane force components included (a rotor imbalance turning).
inline void rigid_body_rk4_step(const RigidBodyState& in, const RigidBodyInertia& body, const StageLoads& start,
                                const StageLoads& middle, const StageLoads& end, double gravity_mps2, double h,
                                RigidBodyState& out) noexcept {
  if (body.principal_axes) return rk4_detail::step_turning<true>(in, body, start, middle, end, gravity_mps2, h, out);
  rk4_detail::step_turning<false>(in, body, start, middle, end, gravity_mps2, h, out);
}

}  // namespace quadfault::plant::detail
