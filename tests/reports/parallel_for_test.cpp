// The worker pool of the cells and the plots (reports::parallel_for): every index exactly once on
// any number of threads, the jobs really run at once, and a failing job stops the rest.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "quadfault/reports/detail/parallel_for.hpp"

namespace quadfault::reports {
namespace {

TEST(ParallelFor, RunsEveryIndexExactlyOnceOnAnyThreadCount) {
  for (const int threads : {0, 1, 2, 7, 200}) {
    std::vector<std::atomic<int>> runs(100);
    parallel_for(runs.size(), threads, [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].load(), 1) << "index " << i << ", threads " << threads;
  }
  bool ran = false;
  parallel_for(0, 4, [&](std::size_t) { ran = true; });
  EXPECT_FALSE(ran);
}

TEST(ParallelFor, ZeroThreadsMeansTheMachinesCores) {
  EXPECT_EQ(worker_count(3), 3u);
  EXPECT_EQ(worker_count(0), std::max(1u, std::thread::hardware_concurrency()));
}

TEST(ParallelFor, TwoThreadsRunTwoJobsAtOnce) {
  // Each job waits until both have started: on one thread this would never finish, so the second
  // job gives up after 10 s (a deadlock would show as a failure, not a hung test).
  std::atomic<int> started{0};
  std::atomic<int> met{0};
  parallel_for(2, 2, [&](std::size_t) {
    ++started;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (started.load() < 2 && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
    if (started.load() == 2) ++met;
  });
  EXPECT_EQ(met.load(), 2);
}

TEST(ParallelFor, AFailingJobStopsTheRestAndItsErrorIsRethrown) {
  // One thread: the jobs run in index order, so exactly the indices up to the failing one run.
  std::vector<int> ran;
  try {
    parallel_for(10, 1, [&](std::size_t i) {
      ran.push_back(static_cast<int>(i));
      if (i == 3) throw std::runtime_error("job 3 failed");
    });
    FAIL() << "the error was swallowed";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 3 failed");
  }
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace quadfault::reports
