#pragma once
// Counts the heap of the benchmark binary that links heap_counter.cpp: that file replaces operator
// new and delete (all forms) with counting versions over malloc/free; counted_malloc/counted_free
// are the same counters for libraries with their own allocator hook (Bullet's
// btAlignedAllocSetCustom), whose allocations would otherwise bypass operator new.
#include <cstddef>

namespace quadfault::bench {

struct HeapCounts {
  std::size_t allocations = 0;      ///< operator new calls
  std::size_t requested_bytes = 0;  ///< bytes asked of operator new
  std::size_t live_bytes = 0;       ///< usable bytes allocated and not yet freed
  std::size_t peak_live_bytes = 0;  ///< largest live_bytes since the last reset_heap_peak()
};

/// The counts so far (all threads).
[[nodiscard]] HeapCounts heap_counts() noexcept;
/// malloc and free through the counters (never throw; counted_malloc returns nullptr on failure).
[[nodiscard]] void* counted_malloc(std::size_t n) noexcept;
void counted_free(void* p) noexcept;
/// Restarts the peak at the current live bytes.
void reset_heap_peak() noexcept;

}  // namespace quadfault::bench
