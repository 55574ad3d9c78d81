#pragma once
// The clock around each timed step: the time-stamp counter on x86-64 (rdtsc fenced by lfence on
// both sides, so the step's instructions neither start before the first read nor finish after the
// second), calibrated against std::chrono::steady_clock; elsewhere steady_clock itself.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string_view>
#include <thread>

#if defined(__x86_64__)
#include <x86intrin.h>
#endif

namespace quadfault::bench {

#if defined(__x86_64__)
inline constexpr std::string_view kClockName = "TSC (lfence; rdtsc; lfence), calibrated against steady_clock";
[[gnu::always_inline]] inline std::uint64_t ticks() noexcept {
  _mm_lfence();
  const std::uint64_t t = __rdtsc();
  _mm_lfence();
  return t;
}
#else
inline constexpr std::string_view kClockName = "std::chrono::steady_clock";
[[gnu::always_inline]] inline std::uint64_t ticks() noexcept {
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
}
#endif

/// Nanoseconds per tick: ticks over steady_clock across a sleep of `span` (the TSC of a modern
/// x86 runs at a constant rate: constant_tsc, nonstop_tsc).
inline double ns_per_tick(std::chrono::milliseconds span = std::chrono::milliseconds(200)) {
  const auto wall0 = std::chrono::steady_clock::now();
  const std::uint64_t t0 = ticks();
  std::this_thread::sleep_for(span);
  const std::uint64_t t1 = ticks();
  const auto wall1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(wall1 - wall0).count() / static_cast<double>(t1 - t0);
}

/// The clock's resolution in ticks: the smallest non-zero difference of back-to-back reads (a
/// virtual machine may advance its TSC in steps of many ticks).
inline std::uint64_t resolution_ticks(int reads = 100000) noexcept {
  std::uint64_t smallest = ~std::uint64_t{0};
  for (int i = 0; i < reads; ++i) {
    const std::uint64_t t0 = ticks(), t1 = ticks();
    if (t1 > t0) smallest = std::min(smallest, t1 - t0);
  }
  return smallest;
}

}  // namespace quadfault::bench
