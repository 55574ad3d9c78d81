// The hot steps allocate nothing: every global operator new and every Bullet allocation is counted.
#include <gtest/gtest.h>

#include <LinearMath/btAlignedAllocator.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "flight_helpers.hpp"
#include "plant_test_helpers.hpp"
#include "quadfault/plant/bullet_plant.hpp"
#include "quadfault/plant/reference_plant.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<long> g_bytes{0};
std::atomic<long> g_bullet_bytes{0};  ///< the part of g_bytes that came through Bullet's hook

void* counted(std::size_t n) {
  ++g_allocations;
  g_bytes += static_cast<long>(n);
  return std::malloc(n == 0 ? 1 : n);
}
void* bullet_alloc(std::size_t n) {
  g_bullet_bytes += static_cast<long>(n);
  return counted(n);
}
void bullet_free(void* p) { std::free(p); }
}  // namespace

void* operator new(std::size_t n) {
  if (void* p = counted(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = counted(n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace quadfault::plant {
namespace {

using testing::hover_rpm;
using testing::spinning_at;

class Allocations : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { btAlignedAllocSetCustom(bullet_alloc, bullet_free); }
};

/// Steps with varying commands and conditions (payload on and off, wind, imbalance) twice and
/// returns the allocations of the second pass: Bullet's broadphase grows two arrays on its first
/// steps (5 allocations, once), after which nothing may allocate.
template <class Plant>
long allocations_over_steps(Plant& plant, double trim) {
  VehicleCondition loaded;
  loaded.attach(AttachedMass{0.1, core::Vec3(0.05, 0.02, -0.03)});
  loaded.wind_W_mps = core::Vec3(-3.0, 0.0, 0.0);
  loaded.rotor_imbalance_N = {0.2, 0.0, 0.1, 0.0};
  long before = 0;
  for (int pass = 0; pass < 2; ++pass) {
    before = g_allocations;
    for (int k = 0; k < 1000; ++k) {
      const core::Vec4 cmd = core::Vec4::Constant(trim + 50.0 * std::sin(0.01 * k));
      plant.step(cmd, (k / 100) % 2 == 0 ? VehicleCondition{} : loaded);
    }
  }
  return g_allocations - before;
}

TEST_F(Allocations, BulletPlantStepAllocatesNothing) {
  // Open loop the off-centre payload tumbles the vehicle, so fly it in free air here.
  const PlantConfig config = testing::free_air();
  const double trim = hover_rpm(config);
  BulletPlant plant(config, spinning_at(core::Vec4::Constant(trim)));
  EXPECT_EQ(allocations_over_steps(plant, trim), 0);
}

TEST_F(Allocations, BulletPlantRestingOnTheGroundAllocatesNothingAfterFirstContact) {
  // Bullet grows its contact and solver arrays the first time the body touches the ground (a
  // handful of allocations, once); after that, contact steps allocate nothing.
  PlantConfig config;
  BulletPlant plant(config, spinning_at(core::Vec4::Constant(1.0), core::Vec3(0.0, 0.0, kBodyHalfHeight_m)));
  for (int k = 0; k < 10; ++k) plant.step(core::Vec4::Constant(1.0));
  const long before = g_allocations;
  for (int k = 0; k < 2000; ++k) plant.step(core::Vec4::Constant(1000.0 + 500.0 * std::sin(0.01 * k)));
  EXPECT_EQ(g_allocations - before, 0);
}

TEST_F(Allocations, ReferencePlantStepAllocatesNothing) {
  PlantConfig config;
  const double trim = hover_rpm(config);
  ReferencePlant plant(config, spinning_at(core::Vec4::Constant(trim)));
  EXPECT_EQ(allocations_over_steps(plant, trim), 0);
}

TEST_F(Allocations, FlightAllocationsDoNotGrowWithDuration) {
  // A flight allocates at setup (world, trace reserve) only: 2 s and 8 s flights make the same
  // number of allocations (measured 44 each; more than none, so the counter counts). The heap
  // target itself is TwentySecondFlightsStayWithinTheHeapTarget's.
  core::ControllerPair pair = core::make_controller("dob", core::default_gains("dob"), core::VehicleParams{});
  long counts[2] = {0, 0};
  const double durations[2] = {2.0, 8.0};
  for (int i = 0; i < 2; ++i) {
    const FlightModel config = testing::step_flight(core::Vec3(1.0, 0.0, 0.5), durations[i]);
    const long n0 = g_allocations, b0 = g_bytes;
    const FlightResult r = fly(config, *pair.position, *pair.attitude);
    counts[i] = g_allocations - n0;
    const long trace_bytes = static_cast<long>(r.trace.capacity() * sizeof(TraceSample));
    std::printf("%.0f s flight: %ld allocations, %ld bytes (of which trace %ld)\n", durations[i], counts[i],
                g_bytes - b0, trace_bytes);
  }
  EXPECT_GT(counts[0], 0);
  EXPECT_EQ(counts[0], counts[1]);
}

TEST_F(Allocations, TwentySecondFlightsStayWithinTheHeapTarget) {
  // Issue 7's target: the heap of one 20 s flight, trace included, at most 256 KiB = 262,144 B, for
  // the flight bench/plant_bench measures: a 1 m altitude step flown by dob (here at 1 s, not 0.5 s),
  // the default trace decimation 20, so 20 s x 1000 Hz / 20 + 1 = 1001 samples of 224 B. Measured
  // 259,775 B Bullet (2,369 B under the target; 9,599 B of it through Bullet's hook, the positive
  // control that the hook counts) and 224,800 B reference (no Bullet world: 0 B through the hook),
  // the README's 253.7 and 219.5 KiB.
  core::ControllerPair pair = core::make_controller("dob", core::default_gains("dob"), core::VehicleParams{});
  for (const PlantKind kind : {PlantKind::bullet, PlantKind::reference}) {
    SCOPED_TRACE(std::string(to_string(kind)));
    FlightModel config = testing::step_flight(core::Vec3(0.0, 0.0, 1.0), 20.0);
    config.trace_decimation = FlightModel{}.trace_decimation;
    config.plant = kind;
    const long b0 = g_bytes, bullet_b0 = g_bullet_bytes;
    const FlightResult r = fly(config, *pair.position, *pair.attitude);
    const long bytes = g_bytes - b0, bullet_bytes = g_bullet_bytes - bullet_b0;
    std::printf("20 s %s flight: %ld bytes (%ld through Bullet's hook, trace %zu samples)\n",
                std::string(to_string(kind)).c_str(), bytes, bullet_bytes, r.trace.size());
    ASSERT_EQ(r.outcome, FlightOutcome::completed) << r.message;
    EXPECT_EQ(r.trace.size(), 1001u);
    EXPECT_LE(bytes, 256 * 1024);
    if (kind == PlantKind::bullet) EXPECT_GT(bullet_bytes, 0);
    else EXPECT_EQ(bullet_bytes, 0);
  }
}

}  // namespace
}  // namespace quadfault::plant
