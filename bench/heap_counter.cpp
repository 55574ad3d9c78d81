#include "heap_counter.hpp"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::size_t> g_allocations{0};
std::atomic<std::size_t> g_requested_bytes{0};
std::atomic<std::size_t> g_live_bytes{0};
std::atomic<std::size_t> g_peak_live_bytes{0};

void* counted_alloc(std::size_t n, std::size_t alignment) noexcept {
  const std::size_t size = n == 0 ? 1 : n;
  void* p = nullptr;
  if (alignment <= alignof(std::max_align_t)) {
    p = std::malloc(size);
  } else if (posix_memalign(&p, alignment, size) != 0) {
    p = nullptr;
  }
  if (p == nullptr) return nullptr;
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  g_requested_bytes.fetch_add(n, std::memory_order_relaxed);
  const std::size_t live = g_live_bytes.fetch_add(malloc_usable_size(p), std::memory_order_relaxed) +
                           malloc_usable_size(p);
  std::size_t peak = g_peak_live_bytes.load(std::memory_order_relaxed);
  while (live > peak && !g_peak_live_bytes.compare_exchange_weak(peak, live, std::memory_order_relaxed)) {
  }
  return p;
}

void free_counted(void* p) noexcept {
  if (p == nullptr) return;
  g_live_bytes.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
  std::free(p);
}

void* throwing_alloc(std::size_t n, std::size_t alignment) {
  if (void* p = counted_alloc(n, alignment)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t n) { return throwing_alloc(n, alignof(std::max_align_t)); }
void* operator new[](std::size_t n) { return throwing_alloc(n, alignof(std::max_align_t)); }
void* operator new(std::size_t n, std::align_val_t a) { return throwing_alloc(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return throwing_alloc(n, static_cast<std::size_t>(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n, alignof(std::max_align_t)); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n, alignof(std::max_align_t)); }
void operator delete(void* p) noexcept { free_counted(p); }
void operator delete[](void* p) noexcept { free_counted(p); }
void operator delete(void* p, std::size_t) noexcept { free_counted(p); }
void operator delete[](void* p, std::size_t) noexcept { free_counted(p); }
void operator delete(void* p, std::align_val_t) noexcept { free_counted(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free_counted(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { free_counted(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { free_counted(p); }

namespace quadfault::bench {

HeapCounts heap_counts() noexcept {
  return {g_allocations.load(std::memory_order_relaxed), g_requested_bytes.load(std::memory_order_relaxed),
          g_live_bytes.load(std::memory_order_relaxed), g_peak_live_bytes.load(std::memory_order_relaxed)};
}

void* counted_malloc(std::size_t n) noexcept { return counted_alloc(n, alignof(std::max_align_t)); }
void counted_free(void* p) noexcept { free_counted(p); }

void reset_heap_peak() noexcept {
  g_peak_live_bytes.store(g_live_bytes.load(std::memory_order_relaxed), std::memory_order_relaxed);
}

}  // namespace quadfault::bench
