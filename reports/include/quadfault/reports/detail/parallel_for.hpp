#pragma once
// A worker pool for independent jobs: the matrix's cells and the output phase's plots (each plot is
// its own gnuplot process, so drawing them one at a time leaves cores idle).
// Internal (detail/): the matrix runner and the output phases.
#include <cstddef>
#include <functional>

namespace quadfault::reports {

/// The worker count for `threads` (0: the machine's cores), at least 1.
[[nodiscard]] std::size_t worker_count(int threads);

/// Runs job(0) .. job(count - 1) on up to worker_count(threads) threads (the calling thread is one
/// of them), each index exactly once, in no particular order, and returns when all have run. After
/// a job throws, no further job starts; the first exception caught is rethrown once the running
/// jobs have finished. Jobs must not depend on each other's order: a caller that wants
/// deterministic output writes each job's result into its own slot and combines them afterwards.
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& job);

}  // namespace quadfault::reports
