// The controller steps allocate nothing: this binary interposes the C allocator (malloc, calloc,
// realloc, aligned_alloc, posix_memalign), under every operator new and Eigen's dynamic-size
// storage alike, and counts the calls. Under AddressSanitizer, which owns the C allocator, it
// counts through the sanitizer's allocation hook instead, which sees the same calls.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "quadfault/core/baselines/indi_attitude.hpp"
#include "quadfault/core/baselines/px4_attitude_control.hpp"
#include "quadfault/core/baselines/px4_position_control.hpp"
#include "quadfault/core/baselines/se3_geometric.hpp"
#include "quadfault/core/circle_reference.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/figure8_reference.hpp"
#include "quadfault/core/hover_reference.hpp"
#include "quadfault/core/min_snap_reference.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define QUADFAULT_ALLOCATOR_IS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define QUADFAULT_ALLOCATOR_IS_ASAN 1
#endif
#endif

#ifdef QUADFAULT_ALLOCATOR_IS_ASAN
#include <sanitizer/allocator_interface.h>
#endif

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

#ifdef QUADFAULT_ALLOCATOR_IS_ASAN
// Interposing malloc here would hand AddressSanitizer memory it did not allocate (its free then
// reports a bad free): its hook runs on every allocation it makes, malloc to operator new.
namespace {
void count_allocation(const volatile void*, std::size_t) { g_allocations.fetch_add(1, std::memory_order_relaxed); }
void ignore_free(const volatile void*) {}
// The runtime installs a pair only (both hooks non-null); CounterSeesAllocations checks it took.
[[maybe_unused]] const int g_hook_installed = __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  *out = __libc_memalign(alignment, n);
  return *out ? 0 : ENOMEM;
}
}
#endif

namespace qc = quadfault::core;

TEST(Allocation, CounterSeesAllocations) {
  // The counter itself must work, or the test below proves nothing: operator new and a
  // dynamic-size Eigen vector both reach the interposed allocator.
  const long before = g_allocations.load();
  void* volatile p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(g_allocations.load() - before, 1);
  const long before_eigen = g_allocations.load();
  Eigen::VectorXd v = Eigen::VectorXd::Ones(8);
  EXPECT_DOUBLE_EQ(v.sum(), 8.0);
  EXPECT_GE(g_allocations.load() - before_eigen, 1);
}

TEST(Allocation, StepsOfEveryRegisteredControllerAllocateNothing) {
  for (const auto& name : qc::controller_names()) {
    auto ctl = qc::make_controller(name, qc::default_gains(name), qc::VehicleParams{});
    qc::PositionMeasurement pm;
    pm.pos_W_m = qc::Vec3(0.1, -0.2, 0.9);
    pm.vel_W_mps = qc::Vec3(0.3, 0.1, -0.2);
    pm.euler_rad = qc::Vec3(0.02, -0.01, 0.1);
    qc::Reference ref;
    ref.pos_W_m = qc::Vec3(0, 0, 1);
    qc::AttitudeMeasurement am;
    am.euler_rad = pm.euler_rad;
    qc::AttitudeCommand cmd;
    qc::RotorSpeedCommand rotors;
    ctl.position->reset(pm);
    const long before = g_allocations.load();
    for (int i = 0; i < 100; ++i) {
      ASSERT_TRUE(ctl.position->step(pm, ref, 0.02, cmd));
      ASSERT_TRUE(ctl.attitude->step(am, cmd, 0.002, rotors));
    }
    pm.vel_W_mps.x() = std::nan("");
    EXPECT_FALSE(ctl.position->step(pm, ref, 0.02, cmd));
    EXPECT_EQ(g_allocations.load() - before, 0) << name;
  }
}

TEST(Allocation, StepsOfTheBaselineLawsAllocateNothing) {
  namespace qb = quadfault::core::baselines;
  const qc::VehicleParams vehicle;
  const qc::RotorCurve rotor;
  qb::Px4PositionControl pid_pos(qb::Px4PositionGains{}, vehicle.mass_kg, 4.0 * rotor.thrust_N(rotor.max_speed_rpm),
                                 vehicle.gravity_mps2);
  qb::Px4AttitudeControl pid_att(qb::Px4AttitudeGains{}, qb::px4_torque_scale_Nm(vehicle, rotor), 0.002);
  const qb::Se3Position se3_pos(qb::Se3Gains{}, vehicle.mass_kg, vehicle.gravity_mps2);
  const qb::Se3Attitude se3_att(qb::Se3Gains{}, vehicle.inertia_kgm2);
  qb::IndiAttitude indi(qb::IndiGains{}, vehicle, rotor, 0.002);
  qb::Px4PositionInput pin;
  pin.pos_sp_W_m = qc::Vec3(1, -1, 1);
  pin.vel_W_mps = qc::Vec3(0.2, 0.1, 0.0);
  qb::Se3PositionInput se3_in;
  se3_in.pos_d_W_m = pin.pos_sp_W_m;
  se3_in.jerk_d_W_mps3 = qc::Vec3(0.1, 0.2, 0.0);
  qb::Px4PositionOutput pout;
  qb::Px4AttitudeOutput aout;
  qb::Se3PositionOutput sout;
  qb::Se3AttitudeOutput satt;
  qb::IndiOutput iout;
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(pid_pos.update(pin, 0.02, pout));
    qb::Px4AttitudeInput ain;
    ain.q_sp_WB = pout.q_sp_WB;
    ain.gyro_B_radps = qc::Vec3(0.01 * i, 0.0, 0.1);
    ASSERT_TRUE(pid_att.update(ain, 0.002, aout));
    ASSERT_TRUE(se3_pos.update(se3_in, sout));
    qb::Se3AttitudeInput sai;
    sai.q_d_WB = sout.q_d_WB;
    sai.thrust_N = sout.thrust_N;
    ASSERT_TRUE(se3_att.update(sai, satt));
    qb::IndiInput iin;
    iin.q_d_WB = sout.q_d_WB;
    iin.thrust_N = sout.thrust_N;
    iin.rotor_speed_rpm.setConstant(2800.0 + i);
    ASSERT_TRUE(indi.update(iin, 0.002, iout));
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(Allocation, EvaluatingEveryTrajectoryReferenceAllocatesNothing) {
  // The loops call at() every control step: built once (min snap allocates its coefficients then),
  // evaluated without touching the heap, before, during and after each trajectory.
  qc::MinSnapParams snap;
  snap.waypoints_W_m = {qc::Vec3(0, 0, 1), qc::Vec3(1, 1, 1.5), qc::Vec3(2, 0, 1)};
  const qc::MinSnapReference min_snap(snap);
  const qc::CircleReference circle(qc::CircleParams{});
  const qc::LissajousReference lissajous(qc::figure8_params(qc::Figure8Params{}));
  const qc::HoverReference hover(qc::Vec3(0, 0, 1));
  const qc::ReferenceTrajectory* refs[] = {&min_snap, &circle, &lissajous, &hover};
  double sink = 0.0;
  const long before = g_allocations.load();
  for (const qc::ReferenceTrajectory* ref : refs)
    for (double t = -1.0; t < 12.0; t += 0.01) sink += ref->at(t).snap_W_mps4.x();
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}
