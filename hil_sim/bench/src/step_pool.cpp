#include "step_pool.hpp"

#include <chrono>
#include <stdexcept>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define SF_CPU_RELAX() _mm_pause()
#else
#define SF_CPU_RELAX() std::this_thread::yield()
#endif

namespace sf::bench {

namespace {
// Waiting: spin briefly (a step's hand-off is a few microseconds when both threads have a
// core), then yield (the core may be shared with other processes: the thread we wait for
// may need this one), then, for a worker, block until the next step.
constexpr auto kSpinFor = std::chrono::microseconds(50);
constexpr auto kYieldFor = std::chrono::microseconds(2000);

// Waits until done() holds; false if it gave up after the yield phase (only with give_up).
template <typename Done>
bool wait_for(Done done, bool give_up) {
  const auto start = std::chrono::steady_clock::now();
  for (unsigned i = 0; !done(); ++i) {
    if ((i & 63u) != 0u) {
      SF_CPU_RELAX();
      continue;
    }
    const auto waited = std::chrono::steady_clock::now() - start;
    if (waited < kSpinFor) continue;
    if (give_up && waited > kYieldFor) return false;
    std::this_thread::yield();
  }
  return true;
}
}  // namespace

StepPool::StepPool(unsigned threads) {
  if (threads == 0) throw std::invalid_argument("step pool: at least one thread");
  for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_.store(true);
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  for (std::thread &t : workers_) t.join();
}

void StepPool::take_jobs(uint64_t generation, int count) {
  for (;;) {
    uint64_t t = ticket_.load(std::memory_order_seq_cst);
    // A thread still holding an older step's generation takes nothing from this one (and
    // compares with its own step's count: count_ may already be the next step's).
    if ((t >> 32) != (generation & 0xFFFFFFFFu) || static_cast<int>(t & 0xFFFFFFFFu) >= count) return;
    if (!ticket_.compare_exchange_weak(t, t + 1, std::memory_order_acq_rel)) continue;
    const int i = static_cast<int>(t & 0xFFFFFFFFu);
    try {
      job_(i);
    } catch (...) {
      errors_[static_cast<size_t>(i)] = std::current_exception();
    }
    done_.fetch_add(1, std::memory_order_acq_rel);
  }
}

void StepPool::start(int count, std::function<void(int)> job) {
  if (running_ != 0) throw std::logic_error("step pool: start() before the last step's wait()");
  running_ = generation_.load() + 1;
  // The new step's ticket goes out before its count: a worker still holding the previous
  // step that reads the new count then sees the new ticket too, and takes nothing.
  ticket_.store((running_ & 0xFFFFFFFFu) << 32, std::memory_order_seq_cst);
  job_ = std::move(job);
  count_.store(count, std::memory_order_seq_cst);
  errors_.assign(static_cast<size_t>(count), nullptr);
  done_.store(0, std::memory_order_relaxed);
  {
    std::lock_guard<std::mutex> lock(mutex_);  // a worker about to block sees the change
    generation_.store(running_, std::memory_order_release);
  }
  if (!workers_.empty()) wake_.notify_all();
}

void StepPool::wait() {
  if (running_ == 0) return;
  const int count = count_.load(std::memory_order_relaxed);  // this thread wrote it
  take_jobs(running_, count);
  wait_for([&] { return done_.load(std::memory_order_acquire) == count; }, false);
  running_ = 0;
  for (const std::exception_ptr &e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

void StepPool::run(int count, std::function<void(int)> job) {
  start(count, std::move(job));
  wait();
}

void StepPool::worker_loop() {
  uint64_t seen = 0;
  for (;;) {
    auto changed = [&] { return generation_.load(std::memory_order_acquire) != seen; };
    if (!wait_for(changed, true)) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, changed);
    }
    seen = generation_.load(std::memory_order_acquire);
    if (stopping_.load()) return;
    take_jobs(seen, count_.load(std::memory_order_seq_cst));  // see start()
  }
}

}  // namespace sf::bench
