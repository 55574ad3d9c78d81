// The controller steps allocate nothing: this binary counts every global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "quadfault/core/controller_registry.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace qc = quadfault::core;

TEST(Allocation, CounterSeesAllocations) {
  // The counter itself must work, or the test below proves nothing.
  const long before = g_allocations.load();
  void* volatile p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(g_allocations.load() - before, 1);
}

TEST(Allocation, StepsOfEveryRegisteredControllerAllocateNothing) {
  for (const auto& name : qc::controller_names()) {
    auto ctl = qc::make_controller(name, qc::default_gains(name), qc::VehicleParams{});
    qc::PositionMeasurement pm;
    pm.pos_m = qc::Vec3(0.1, -0.2, 0.9);
    pm.vel_mps = qc::Vec3(0.3, 0.1, -0.2);
    pm.euler_rad = qc::Vec3(0.02, -0.01, 0.1);
    qc::Reference ref;
    ref.pos_m = qc::Vec3(0, 0, 1);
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
    pm.vel_mps.x() = std::nan("");
    EXPECT_FALSE(ctl.position->step(pm, ref, 0.02, cmd));
    EXPECT_EQ(g_allocations.load() - before, 0) << name;
  }
}
