#include "quadfault/plant/bullet_plant.hpp"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "quadfault/plant/rotor_model.hpp"

namespace quadfault::plant {
namespace {

/// Pools for one body touching one ground box instead of the default 4096 each (about 4 MB and
/// most of the world's creation time): the pair's one contact manifold, and its two algorithms (the
/// compound body's, and its box child's against the ground box). Bullet takes more from the heap if
/// ever needed; one manifold is 1.5 KB of the flight's heap.
constexpr int kManifoldPoolSize = 1;
constexpr int kAlgorithmPoolSize = 2;
/// The ground: a finite static box (an infinite plane costs about 30 % more per step), top at z = 0.
constexpr double kGroundHalfSize_m = 50.0;
constexpr double kGroundHalfThickness_m = 0.5;

btVector3 to_bt(const core::Vec3& v) noexcept { return {v.x(), v.y(), v.z()}; }
core::Vec3 to_eigen(const btVector3& v) noexcept { return {v.x(), v.y(), v.z()}; }
btMatrix3x3 to_bt(const Mat3& m) noexcept {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}
Mat3 to_eigen(const btMatrix3x3& m) noexcept {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m[r][c];
  return out;
}

/// Principal axes (right-handed, columns) and moments of a symmetric inertia tensor; the identity
/// when the tensor is already diagonal, so the nominal vehicle keeps its body axes.
void principal_axes(const Mat3& inertia, Mat3& R_BP, core::Vec3& moments) noexcept {
  const Mat3 off_diagonal = inertia - Mat3(inertia.diagonal().asDiagonal());
  if (off_diagonal.isZero(0.0)) {
    R_BP.setIdentity();
    moments = inertia.diagonal();
    return;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(inertia);
  R_BP = solver.eigenvectors();
  if (R_BP.determinant() < 0.0) R_BP.col(2) = -R_BP.col(2);
  moments = solver.eigenvalues();
}

}  // namespace

struct BulletPlant::World {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world;
  btBoxShape ground_shape;
  btRigidBody ground;
  btBoxShape body_box;
  btCompoundShape body_shape;
  btRigidBody body;

  static btDefaultCollisionConstructionInfo pool_sizes() noexcept {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = kManifoldPoolSize;
    info.m_defaultMaxCollisionAlgorithmPoolSize = kAlgorithmPoolSize;
    return info;
  }

  /// T_WB0: the initial pose, set before the body enters the world so that the broadphase never
  /// sees it overlapping the ground (which would make Bullet grow its contact arrays for nothing).
  World(const PlantConfig& config, double mass_kg, const btTransform& T_WB0)
      : collision_config(pool_sizes()),
        dispatcher(&collision_config),
        world(&dispatcher, &broadphase, &solver, &collision_config),
        ground_shape(btVector3(kGroundHalfSize_m, kGroundHalfSize_m, kGroundHalfThickness_m)),
        ground(btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &ground_shape)),
        body_box(btVector3(config.vehicle.arm_m, config.vehicle.arm_m, kBodyHalfHeight_m)),
        body_shape(false, 1),
        body(btRigidBody::btRigidBodyConstructionInfo(mass_kg, nullptr, &body_box)) {
    world.setGravity(btVector3(0.0, 0.0, -config.vehicle.gravity_mps2));
    world.setForceUpdateAllAabbs(false);
    body_shape.addChildShape(btTransform::getIdentity(), &body_box);
    if (config.ground_enabled) {
      ground.setWorldTransform(btTransform(btMatrix3x3::getIdentity(),
                                           btVector3(0.0, 0.0, -kGroundHalfThickness_m)));
      world.addRigidBody(&ground);
    }
    body.setWorldTransform(T_WB0);
    body.setActivationState(DISABLE_DEACTIVATION);
    body.setSleepingThresholds(0.0, 0.0);
    world.addRigidBody(&body);
  }
  ~World() {
    world.removeRigidBody(&body);
    if (ground.isInWorld()) world.removeRigidBody(&ground);
  }
  World(const World&) = delete;
  World& operator=(const World&) = delete;
};

BulletPlant::BulletPlant(const PlantConfig& config, const PlantInitialState& initial)
    : config_((config.validate(), config)), rotors_(config_.rotor) {
  lag_decay_ = std::exp(-config_.dt_s / config_.rotor_time_constant_s);
  lag_mean_ = config_.rotor_time_constant_s / config_.dt_s * (1.0 - lag_decay_);
  state_.pos_W_m = initial.pos_W_m;
  state_.vel_W_mps = initial.vel_W_mps;
  state_.R_WB = rotation_from_euler(core::Vec3(0.0, 0.0, initial.yaw_rad));
  world_ = std::make_unique<World>(config_, config_.vehicle.mass_kg,
                                   btTransform(to_bt(state_.R_WB), to_bt(state_.pos_W_m)));
  state_.omega_B_radps.setZero();
  state_.rotor_speed_rpm = config_.rotor.clamp_rpm(initial.rotor_speed_rpm);
  set_mass_properties(nominal_);
  read_state();
  state_.specific_force_B_mps2 = state_.R_WB.transpose() * core::Vec3(0.0, 0.0, config_.vehicle.gravity_mps2);
}

BulletPlant::~BulletPlant() = default;

int BulletPlant::activation_state() const noexcept { return world_->body.getActivationState(); }
bool BulletPlant::body_active() const noexcept { return world_->body.isActive(); }

void BulletPlant::set_mass_properties(const VehicleCondition& condition) noexcept {
  mass_ = plant::mass_properties(config_.vehicle, condition);
  payloads_.attached = condition.attached;
  payloads_.attached_count = condition.attached_count;
  core::Vec3 moments;
  principal_axes(mass_.inertia_B_kgm2, R_BP_, moments);
  // Keep the rigid velocity field: origin pose, origin velocity and angular velocity unchanged.
  const core::Vec3 omega_W = state_.R_WB * state_.omega_B_radps;
  const core::Vec3 com_offset_W = state_.R_WB * mass_.com_B_m;
  btRigidBody& body = world_->body;
  body.setCenterOfMassTransform(
      btTransform(to_bt(Mat3(state_.R_WB * R_BP_)), to_bt(core::Vec3(state_.pos_W_m + com_offset_W))));
  body.setMassProps(mass_.mass_kg, to_bt(moments));
  body.updateInertiaTensor();
  body.setLinearVelocity(to_bt(core::Vec3(state_.vel_W_mps + omega_W.cross(com_offset_W))));
  body.setAngularVelocity(to_bt(omega_W));
  // The collision box stays on the vehicle. Without payload the body frame is the box's own, so
  // the plain box serves (a compound costs ~20 % more per step); with one, a compound holds the
  // box at T_PB = T_BP^-1 in the principal frame.
  recentred_ = !mass_.com_B_m.isZero(0.0) || !R_BP_.isIdentity(0.0);
  btCollisionShape* shape = &world_->body_box;
  if (recentred_) {
    const Mat3 R_PB = R_BP_.transpose();
    world_->body_shape.updateChildTransform(
        0, btTransform(to_bt(R_PB), to_bt(core::Vec3(-(R_PB * mass_.com_B_m)))));
    shape = &world_->body_shape;
  }
  if (body.getCollisionShape() != shape) {
    body.setCollisionShape(shape);
    world_->world.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
        body.getBroadphaseHandle(), &world_->dispatcher);
  }
  world_->world.updateSingleAabb(&body);
}

void BulletPlant::read_state() noexcept {
  const btRigidBody& body = world_->body;
  const btTransform& T_WP = body.getCenterOfMassTransform();
  state_.R_WB = to_eigen(T_WP.getBasis());
  if (!recentred_) {
    state_.pos_W_m = to_eigen(T_WP.getOrigin());
    state_.vel_W_mps = to_eigen(body.getLinearVelocity());
    state_.omega_B_radps = state_.R_WB.transpose() * to_eigen(body.getAngularVelocity());
    return;
  }
  state_.R_WB *= R_BP_.transpose();
  const core::Vec3 com_offset_W = state_.R_WB * mass_.com_B_m;
  const core::Vec3 omega_W = to_eigen(body.getAngularVelocity());
  state_.pos_W_m = to_eigen(T_WP.getOrigin()) - com_offset_W;
  state_.vel_W_mps = to_eigen(body.getLinearVelocity()) - omega_W.cross(com_offset_W);
  state_.omega_B_radps = state_.R_WB.transpose() * omega_W;
}

void BulletPlant::step(const core::Vec4& rotor_cmd_rpm) noexcept { step(rotor_cmd_rpm, nominal_); }

void BulletPlant::step(const core::Vec4& rotor_cmd_rpm, const VehicleCondition& condition) noexcept {
  const core::Vec3 vel_before_W_mps = state_.vel_W_mps;
  const Mat3 R_WB_before = state_.R_WB;
  if (!same_payloads(condition, payloads_)) set_mass_properties(condition);
  core::Vec4 mean_rpm;
  if (condition.rotor_failures) {
    mean_rpm = failed_rotors_lag(rotor_cmd_rpm, condition);
  } else {
    const core::Vec4 cmd_rpm = config_.rotor.clamp_rpm(rotor_cmd_rpm);
    const core::Vec4 lag_rpm = state_.rotor_speed_rpm - cmd_rpm;
    mean_rpm = cmd_rpm + lag_mean_ * lag_rpm;                 // eq 2, mean over the step
    state_.rotor_speed_rpm = cmd_rpm + lag_decay_ * lag_rpm;  // eq 2, end of the step
  }
  const RotorLoads loads = rotors_.loads(mean_rpm, condition.rotor_efficiency);

  // Eq 1: thrust at each hub (moment arm r_i - c from the combined CoM), drag torques about Z_B.
  // For a force (0, 0, F) at arm a: a x F = (a_y F, -a_x F, 0).
  core::Vec3 force_B(0.0, 0.0, 0.0);
  core::Vec3 torque_B(0.0, 0.0, 0.0);
  for (int i = 0; i < kRotorCount; ++i) {
    const auto r = static_cast<std::size_t>(i);
    const core::Vec3 arm_B = rotor_position_B_m(i, config_.vehicle.arm_m) - mass_.com_B_m;
    const double F = loads.thrust_N[i];
    force_B.z() += F;
    torque_B += core::Vec3(arm_B.y() * F, -arm_B.x() * F, kYawTorqueSign[r] * loads.torque_Nm[i]);
    if (condition.rotor_imbalance_N[r] != 0.0) {
      const double phase = imbalance_phase_rad_[i];
      const core::Vec3 imbalance_B = condition.rotor_imbalance_N[r] *
                                     core::Vec3(std::cos(phase), std::sin(phase), 0.0);
      force_B += imbalance_B;
      torque_B += arm_B.cross(imbalance_B);
    }
    imbalance_phase_rad_[i] =
        wrap_phase_rad(imbalance_phase_rad_[i] + kSpinSign[r] * mean_rpm[i] * kRpmToRadps * config_.dt_s);
  }

  btRigidBody& body = world_->body;
  const core::Vec3 air_vel_mps = to_eigen(body.getLinearVelocity()) - condition.wind_W_mps;
  const core::Vec3 drag_W_N = -condition.drag_multiplier *
      (config_.vehicle.drag_coeff_kgpm.array() * air_vel_mps.array() * air_vel_mps.array().abs()).matrix();
  body.applyCentralForce(to_bt(core::Vec3(state_.R_WB * force_B + drag_W_N)));
  body.applyTorque(to_bt(core::Vec3(state_.R_WB * torque_B)));
  world_->world.stepSimulation(config_.dt_s, 1, config_.dt_s);
  state_.t_s = static_cast<double>(++step_count_) * config_.dt_s;
  read_state();
  // The accelerometer: the origin's velocity change over the step plus g, in the mid-step body
  // frame (PlantState).
  const core::Vec3 accel_W_mps2 = (state_.vel_W_mps - vel_before_W_mps) / config_.dt_s;
  state_.specific_force_B_mps2 = (0.5 * (R_WB_before + state_.R_WB)).transpose() *
                                 (accel_W_mps2 + core::Vec3(0.0, 0.0, config_.vehicle.gravity_mps2));
  state_.ground_contact = config_.ground_enabled && touches_ground();
}

core::Vec4 BulletPlant::failed_rotors_lag(const core::Vec4& rotor_cmd_rpm, const VehicleCondition& condition) noexcept {
  // Per rotor: the command clamped to [min, min(max, ceiling)], replaced by a forced speed (stuck:
  // its speed, off: 0) if any, then eq 2 with the rotor's own time constant tau f.
  const core::RotorCurve& curve = config_.rotor;
  core::Vec4 mean_rpm;
  for (int i = 0; i < kRotorCount; ++i) {
    const auto r = static_cast<std::size_t>(i);
    const double ceiling_rpm = std::min(curve.max_speed_rpm, condition.rotor_max_speed_rpm[r]);
    double cmd_rpm = std::clamp(rotor_cmd_rpm[i], curve.min_speed_rpm, std::max(curve.min_speed_rpm, ceiling_rpm));
    if (!std::isnan(condition.rotor_forced_speed_rpm[r])) {
      cmd_rpm = std::min(condition.rotor_forced_speed_rpm[r], ceiling_rpm);
      if (condition.rotor_forced_at_once[r]) state_.rotor_speed_rpm[i] = cmd_rpm;
    }
    double decay = lag_decay_, mean = lag_mean_;
    if (condition.rotor_lag_factor[r] != 1.0) {
      const double tau_s = config_.rotor_time_constant_s * condition.rotor_lag_factor[r];
      decay = std::exp(-config_.dt_s / tau_s);
      mean = tau_s / config_.dt_s * (1.0 - decay);
    }
    const double lag_rpm = state_.rotor_speed_rpm[i] - cmd_rpm;
    mean_rpm[i] = cmd_rpm + mean * lag_rpm;
    state_.rotor_speed_rpm[i] = cmd_rpm + decay * lag_rpm;
  }
  return mean_rpm;
}

bool BulletPlant::touches_ground() const noexcept {
  btCollisionDispatcher& dispatcher = world_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    // The manifold holds the contacts found at the start of the step; one the solver pushed on
    // (an impact stopped, a weight carried) or one already penetrating is a touch.
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& point = manifold->getContactPoint(c);
      if (point.getAppliedImpulse() > 0.0 || point.getDistance() < 0.0) return true;
    }
  }
  return false;
}

}  // namespace quadfault::plant
