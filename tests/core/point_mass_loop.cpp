#include "point_mass_loop.hpp"

#include <cmath>

namespace quadfault::core::testing {

std::vector<LoopSample> PointMassLoop::run(PositionController& ctl, const ReferenceTrajectory& ref,
                                           double duration_s, const Vec3& start_W_m) const {
  std::vector<LoopSample> out;
  PositionMeasurement meas;
  meas.pos_W_m = start_W_m;
  ctl.reset(meas);
  Vec3 pos = start_W_m, vel = Vec3::Zero();
  const double h = control_dt_s / substeps;
  const auto steps = static_cast<int>(std::lround(duration_s / control_dt_s));
  for (int k = 0; k < steps; ++k) {
    const double t = k * control_dt_s;
    meas.pos_W_m = pos;
    meas.vel_W_mps = vel;
    AttitudeCommand cmd;
    if (!ctl.step(meas, ref.at(t), control_dt_s, cmd)) break;
    meas.euler_rad = cmd.euler_rad();  // ideal attitude loop
    const Vec3 w = disturbance(t);
    out.push_back({t, pos, vel, ctl.disturbance_estimate_W_mps2(), w});
    const Vec3& q_d = cmd.euler_rad();
    const double cp = std::cos(q_d.x()), sp = std::sin(q_d.x());
    const double ct = std::cos(q_d.y()), st = std::sin(q_d.y());
    const double cy = std::cos(q_d.z()), sy = std::sin(q_d.z());
    // Eq 4: body Z axis of the ZYX rotation times U1 / m.
    const Vec3 thrust_acc = cmd.thrust_N / vehicle.mass_kg *
                            Vec3(cp * st * cy + sp * sy, cp * st * sy - sp * cy, cp * ct);
    for (int i = 0; i < substeps; ++i) {
      const Vec3 drag = -(vehicle.drag_coeff_kgpm.array() * vel.array() * vel.array().abs()).matrix() /
                        vehicle.mass_kg;
      const Vec3 acc = thrust_acc + drag - Vec3(0, 0, vehicle.gravity_mps2) + w;
      pos += h * vel + 0.5 * h * h * acc;
      vel += h * acc;
    }
  }
  return out;
}

}  // namespace quadfault::core::testing
