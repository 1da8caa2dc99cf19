// Runs the same small set of independent jobs once per physics step on a few threads. Within
// one step the four emulated feet do not see each other (their frames meet only on the bus,
// after the step), so they can run at once, in any order and on any thread: each job's
// result depends only on its own inputs, so the bench's outputs do not depend on the thread
// count or on which thread ran what.
//
// Jobs are taken one at a time from a shared ticket, so a thread that is descheduled (the
// machine may be shared) does not hold the step up: the others take its jobs. A step is
// ~100 us of work, thousands per second, so the hand-off is an atomic generation counter;
// a waiting thread spins a few tens of microseconds, then yields, and a worker blocks on a
// condition variable when no step comes for ~2 ms (a futex wake-up alone costs tens of
// microseconds).
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sf::bench {

class StepPool {
 public:
  // threads >= 1 (1: everything on the caller, no worker threads).
  explicit StepPool(unsigned threads);
  ~StepPool();
  StepPool(const StepPool &) = delete;
  StepPool &operator=(const StepPool &) = delete;

  // Runs job(0) .. job(count - 1) and returns when all are done; rethrows the first
  // exception a job threw (by job index).
  void run(int count, std::function<void(int)> job);
  // The same in two halves: start() hands the jobs to the workers and returns at once (the
  // caller may do other work meanwhile), wait() runs what the workers have not taken yet
  // and returns when all are done. With one thread, wait() runs them all.
  void start(int count, std::function<void(int)> job);
  void wait();
  unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }

 private:
  void worker_loop();
  void take_jobs(uint64_t generation, int count);

  std::vector<std::thread> workers_;
  std::atomic<uint64_t> generation_{0};
  std::atomic<uint64_t> ticket_{0};  // generation << 32 | next job index
  std::atomic<int> done_{0};
  std::atomic<bool> stopping_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::function<void(int)> job_;
  uint64_t running_ = 0;       // generation of the started, not yet waited for, step (0: none)
  std::atomic<int> count_{0};  // read by workers that may still hold the previous step
  std::vector<std::exception_ptr> errors_;
};

}  // namespace sf::bench
