#include "parallel.hpp"

#include <algorithm>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define TRIFLOCK_PAUSE() _mm_pause()
#else
#define TRIFLOCK_PAUSE() std::this_thread::yield()
#endif

namespace triflock::sim {

namespace {
// A simulation step runs a few parallel loops back to back: workers spin this
// many pause instructions (tens of microseconds) for the next one before they
// sleep, so a loop does not pay a futex wake-up per thread.
constexpr int kSpinIterations = 20000;
}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { Work(i); });
}

ThreadPool::~ThreadPool() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::Run(std::int64_t n, std::int64_t min_per_thread, Job job, void* context) {
  const int chunks = ChunksFor(n, min_per_thread);
  if (chunks == 1) {
    if (n > 0) job(context, 0, n, 0);
    return;
  }
  job_ = job;
  context_ = context;
  n_ = n;
  chunks_ = chunks;
  pending_.store(chunks - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  // the calling thread takes chunk 0
  const std::int64_t chunk = (n + chunks - 1) / chunks;
  job(context, 0, std::min(n, chunk), 0);
  for (int spin = 0; pending_.load(std::memory_order_acquire) != 0; ++spin) {
    if (spin < kSpinIterations) {
      TRIFLOCK_PAUSE();
    } else {
      const int left = pending_.load(std::memory_order_acquire);
      if (left != 0) pending_.wait(left, std::memory_order_acquire);
    }
  }
}

void ThreadPool::Work(int index) {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t now = generation_.load(std::memory_order_acquire);
    for (int spin = 0; now == seen; ++spin) {
      if (spin < kSpinIterations) {
        TRIFLOCK_PAUSE();
      } else {
        generation_.wait(seen, std::memory_order_acquire);
      }
      now = generation_.load(std::memory_order_acquire);
    }
    seen = now;
    if (stop_.load(std::memory_order_relaxed)) return;
    const std::int64_t n = n_;
    const int chunks = chunks_;
    const std::int64_t chunk = (n + chunks - 1) / chunks;
    const std::int64_t begin = std::min(n, chunk * index);
    const std::int64_t end = std::min(n, begin + chunk);
    if (index < chunks && begin < end) job_(context_, begin, end, index);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace triflock::sim
