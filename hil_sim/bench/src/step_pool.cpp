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
  for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_.store(true);
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void StepPool::run_share(unsigned thread) {
  for (int i = static_cast<int>(thread); i < count_; i += static_cast<int>(threads())) {
    try {
      (*job_)(i);
    } catch (...) {
      errors_[static_cast<size_t>(i)] = std::current_exception();
    }
  }
}

void StepPool::run(int count, const std::function<void(int)>& job) {
  job_ = &job;
  count_ = count;
  errors_.assign(static_cast<size_t>(count), nullptr);
  if (!workers_.empty()) {
    busy_.store(static_cast<unsigned>(workers_.size()));
    {
      std::lock_guard<std::mutex> lock(mutex_);  // a worker about to block sees the change
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
  }
  run_share(0);
  wait_for([this] { return busy_.load(std::memory_order_acquire) == 0; }, false);
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

void StepPool::worker_loop(unsigned index) {
  uint64_t seen = 0;
  for (;;) {
    auto changed = [&] { return generation_.load(std::memory_order_acquire) != seen; };
    if (!wait_for(changed, true)) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, changed);
    }
    const uint64_t now = generation_.load(std::memory_order_acquire);
    seen = now;
    if (stopping_.load()) return;
    run_share(index);
    busy_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace sf::bench
