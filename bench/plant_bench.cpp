// Plant costs (issue 7): one Bullet plant step (rotor lag, loads, drag, stepSimulation) beside a bare
// one-body btDiscreteDynamicsWorld stepSimulation built the same way (same pool sizes, ground box,
// body shape), the reference plant's RK4 step, and whole 20 s flights in both plants with the items/s
// (physics steps per second), the real-time factor and the flight's heap as counters.
#include <LinearMath/btAlignedAllocator.h>
#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <cstddef>
#include <memory>
#include <optional>

#include "bench_inputs.hpp"
#include "heap_counter.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/plant/bullet_plant.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/plant/reference_plant.hpp"
#include "quadfault/plant/rotor_model.hpp"

namespace qc = quadfault::core;
namespace qp = quadfault::plant;
namespace qb = quadfault::bench;

namespace {

/// Hover speed of the nominal vehicle: (m g / 4 / kF)^(1/eF) = 2784.7 RPM (eq 34).
double hover_rpm(const qp::PlantConfig& c) {
  return c.rotor.hover_speed_rpm(c.vehicle.mass_kg, c.vehicle.gravity_mps2);
}

/// The vehicle hovering at 1 m with rotors at hover speed.
qp::PlantInitialState hover_start(const qp::PlantConfig& c) {
  qp::PlantInitialState s;
  s.pos_W_m = qc::Vec3(0.0, 0.0, 1.0);
  s.rotor_speed_rpm.setConstant(hover_rpm(c));
  return s;
}

/// Bullet's world as BulletPlant builds it (bullet_plant.cpp: pools of 1 manifold and 2
/// algorithms, a 100 m x 100 m x 1 m static ground box with its top at z = 0, the vehicle as a
/// compound of one 0.4 m x 0.4 m x 0.1 m box, no deactivation), driven by a bare force and torque.
struct BareWorld {
  static btDefaultCollisionConstructionInfo pool_sizes() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = 1;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 2;
    return info;
  }
  btDefaultCollisionConfiguration collision_config{pool_sizes()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btBoxShape ground_shape{btVector3(50.0, 50.0, 0.5)};
  btRigidBody ground{btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &ground_shape)};
  btBoxShape body_box{btVector3(0.2, 0.2, 0.05)};
  btCompoundShape body_shape{false, 1};
  btRigidBody body;

  explicit BareWorld(const qc::VehicleParams& v)
      : body(btRigidBody::btRigidBodyConstructionInfo(
            v.mass_kg, nullptr, &body_shape,
            btVector3(v.inertia_kgm2.x(), v.inertia_kgm2.y(), v.inertia_kgm2.z()))) {
    world.setGravity(btVector3(0.0, 0.0, -v.gravity_mps2));
    world.setForceUpdateAllAabbs(false);
    body_shape.addChildShape(btTransform::getIdentity(), &body_box);
    ground.setWorldTransform(btTransform(btMatrix3x3::getIdentity(), btVector3(0.0, 0.0, -0.5)));
    world.addRigidBody(&ground);
    body.setCenterOfMassTransform(btTransform(btMatrix3x3::getIdentity(), btVector3(0.0, 0.0, 1.0)));
    body.setActivationState(DISABLE_DEACTIVATION);
    body.setSleepingThresholds(0.0, 0.0);
    world.addRigidBody(&body);
  }
  ~BareWorld() {
    world.removeRigidBody(&body);
    world.removeRigidBody(&ground);
  }
  BareWorld(const BareWorld&) = delete;
  BareWorld& operator=(const BareWorld&) = delete;
};

constexpr double kPhysicsDt_s = 0.001;
/// Both worlds start again from hover every this many steps (8.2 simulated seconds, outside the
/// timing), so that open loop neither drifts off the ground box nor falls: every timed step is a
/// step of a vehicle in the air near its start, in the bare world and in the plant alike.
constexpr std::size_t kRestartSteps = 8192;

void BM_BareWorldStep(benchmark::State& state) {
  const qp::PlantConfig config;
  const qc::VehicleParams& v = config.vehicle;
  std::optional<BareWorld> world(std::in_place, v);
  const double hover = hover_rpm(config);
  const auto cmds = qb::rotor_commands_rpm(hover);
  std::size_t i = 0;
  for (auto _ : state) {
    if (++i % kRestartSteps == 0) {
      state.PauseTiming();
      world.emplace(v);
      state.ResumeTiming();
    }
    BareWorld& w = *world;
    // The weight and a small torque that changes every step, as the rotor commands would give
    // (1 RPM of difference is about 1e-4 N m at 0.2 m arms).
    const qc::Vec4& c = cmds[i & (qb::kInputCount - 1)];
    w.body.applyCentralForce(btVector3(0.0, 0.0, v.mass_kg * v.gravity_mps2));
    w.body.applyTorque(btVector3(1e-4 * (c[3] - c[1]), 1e-4 * (c[2] - c[0]), 0.0));
    w.world.stepSimulation(kPhysicsDt_s, 1, kPhysicsDt_s);
    benchmark::DoNotOptimize(w.body.getCenterOfMassPosition());
  }
  state.counters["final_z_m"] = world->body.getCenterOfMassPosition().z();
  state.SetItemsProcessed(state.iterations());
}

template <typename Plant>
void plant_step(benchmark::State& state) {
  qp::PlantConfig config;
  config.dt_s = kPhysicsDt_s;
  std::optional<Plant> plant(std::in_place, config, hover_start(config));
  const auto cmds = qb::rotor_commands_rpm(hover_rpm(config));
  std::size_t i = 0;
  for (auto _ : state) {
    if (++i % kRestartSteps == 0) {
      state.PauseTiming();
      plant.emplace(config, hover_start(config));
      state.ResumeTiming();
    }
    plant->step(cmds[i & (qb::kInputCount - 1)]);
    benchmark::DoNotOptimize(plant->state());
  }
  // Where the hovering vehicle ended: a fall onto the ground would change what a step costs.
  state.counters["final_z_m"] = plant->state().pos_W_m.z();
  state.counters["final_tilt"] = 1.0 - plant->state().R_WB(2, 2);
  state.SetItemsProcessed(state.iterations());
}

void BM_BulletPlantStep(benchmark::State& state) { plant_step<qp::BulletPlant>(state); }
void BM_ReferencePlantStep(benchmark::State& state) { plant_step<qp::ReferencePlant>(state); }

/// The reference and duration of catalog scenario fig7a (a 1 m altitude step at 0.5 s from 1 m,
/// 20 s, in the air), without its payload: the nominal flight, in either plant.
qp::FlightModel step_flight(qp::PlantKind plant) {
  qp::FlightModel config;
  config.duration_s = 20.0;
  config.initial.pos_W_m = qc::Vec3(0.0, 0.0, 1.0);
  config.reference = std::make_shared<qc::StepReference>(qc::Vec3(0.0, 0.0, 1.0), qc::Vec3(0.0, 0.0, 2.0), 0.5);
  config.plant = plant;
  return config;
}

void flight(benchmark::State& state, qp::PlantKind plant) {
  const qp::FlightModel config = step_flight(plant);
  auto controller = qc::make_controller("dob", qc::default_gains("dob"), qc::VehicleParams{});
  std::size_t heap_bytes = 0, heap_allocations = 0, heap_peak_bytes = 0, trace_bytes = 0;
  bool completed = true;
  for (auto _ : state) {
    const qb::HeapCounts before = qb::heap_counts();
    qb::reset_heap_peak();
    const qp::FlightResult result = qp::fly(config, *controller.position, *controller.attitude);
    const qb::HeapCounts after = qb::heap_counts();
    heap_bytes = after.requested_bytes - before.requested_bytes;
    heap_allocations = after.allocations - before.allocations;
    heap_peak_bytes = after.peak_live_bytes - before.live_bytes;
    trace_bytes = result.trace.capacity() * sizeof(qp::TraceSample);
    completed = completed && result.outcome == qp::FlightOutcome::completed;
    benchmark::DoNotOptimize(result.trace.data());
  }
  if (!completed) state.SkipWithError("the flight did not complete");
  const double physics_steps = config.duration_s * config.rates.physics_hz;
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(physics_steps));
  // Simulated seconds per wall-clock second: duration / wall time per flight.
  state.counters["real_time_factor"] = benchmark::Counter(
      config.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["heap_bytes"] = static_cast<double>(heap_bytes);
  state.counters["heap_allocations"] = static_cast<double>(heap_allocations);
  state.counters["heap_peak_bytes"] = static_cast<double>(heap_peak_bytes);
  state.counters["heap_bytes_without_trace"] = static_cast<double>(heap_bytes - trace_bytes);
}

void BM_FlightBullet(benchmark::State& state) { flight(state, qp::PlantKind::bullet); }
void BM_FlightReference(benchmark::State& state) { flight(state, qp::PlantKind::reference); }

}  // namespace

BENCHMARK(BM_BareWorldStep);
BENCHMARK(BM_BulletPlantStep);
BENCHMARK(BM_ReferencePlantStep);
BENCHMARK(BM_FlightBullet)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FlightReference)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  // Bullet allocates through btAlignedAlloc (malloc), not operator new: count it too.
  btAlignedAllocSetCustom([](std::size_t n) { return qb::counted_malloc(n); }, [](void* p) { qb::counted_free(p); });
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
