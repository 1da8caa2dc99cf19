// StepPool: every job of a step runs exactly once, on any thread count, the caller may work
// between start() and wait(), and a job's exception reaches the caller.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <stdexcept>
#include <thread>

#include "step_pool.hpp"

using sf::bench::StepPool;

TEST(StepPool, EveryJobRunsOncePerStepOnAnyThreadCount) {
  for (unsigned threads : {1u, 2u, 4u}) {
    StepPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    std::array<std::atomic<int>, 4> runs{};
    for (int step = 0; step < 2000; ++step) {
      pool.run(4, [&](int job) { runs[static_cast<size_t>(job)].fetch_add(1); });
    }
    for (const auto &r : runs) EXPECT_EQ(r.load(), 2000) << threads << " threads";
  }
}

TEST(StepPool, StepsWithDifferentJobCountsRunEachJobOnce) {
  StepPool pool(4);
  for (int step = 0; step < 3000; ++step) {
    const int count = step % 2 == 0 ? 1 : 4;
    std::array<std::atomic<int>, 4> runs{};
    pool.run(count, [&](int job) { runs[static_cast<size_t>(job)].fetch_add(1); });
    for (int job = 0; job < 4; ++job) ASSERT_EQ(runs[static_cast<size_t>(job)].load(), job < count ? 1 : 0);
  }
}

TEST(StepPool, CallerWorksBetweenStartAndWait) {
  StepPool pool(2);
  std::array<int, 4> result{};
  int caller_steps = 0;
  for (int step = 0; step < 500; ++step) {
    pool.start(4, [&result, step](int job) { result[static_cast<size_t>(job)] = step * 10 + job; });
    ++caller_steps;  // e.g. the next physics step
    pool.wait();
    for (int job = 0; job < 4; ++job) ASSERT_EQ(result[static_cast<size_t>(job)], step * 10 + job);
  }
  EXPECT_EQ(caller_steps, 500);
  pool.wait();  // nothing started: returns at once
}

TEST(StepPool, AJobsExceptionReachesTheCallerAndThePoolGoesOn) {
  StepPool pool(2);
  EXPECT_THROW(pool.run(4,
                        [](int job) {
                          if (job == 2) throw std::runtime_error("foot 2 failed");
                        }),
               std::runtime_error);
  std::atomic<int> runs{0};
  pool.run(4, [&](int) { runs.fetch_add(1); });
  EXPECT_EQ(runs.load(), 4);
  EXPECT_THROW(StepPool(0), std::invalid_argument);
}

TEST(StepPool, StartTwiceWithoutWaitIsRefused) {
  StepPool pool(2);
  pool.start(1, [](int) {});
  EXPECT_THROW(pool.start(1, [](int) {}), std::logic_error);
  pool.wait();
}
