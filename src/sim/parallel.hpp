// A fixed pool of worker threads for data-parallel loops over UAVs. Work is
// split into the same contiguous ranges for a given (n, threads), and every
// range writes only its own elements, so results are bit-identical to one
// thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <thread>
#include <type_traits>
#include <vector>

namespace triflock::sim {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // 0 = every hardware thread
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls fn(begin, end, thread) over [0, n) in contiguous chunks, one per
  // thread (thread 0 is the caller); returns when all chunks are done. Loops
  // shorter than `min_per_thread` items a thread run on the calling thread
  // alone. Never allocates (the callable is passed by reference).
  template <class Fn>
  void ForThreads(std::int64_t n, std::int64_t min_per_thread, Fn&& fn) {
    Run(n, min_per_thread,
        [](void* f, std::int64_t b, std::int64_t e, int t) { (*static_cast<std::remove_reference_t<Fn>*>(f))(b, e, t); },
        static_cast<void*>(&fn));
  }

  // How many chunks a loop of n items is split into (1 = serial).
  int ChunksFor(std::int64_t n, std::int64_t min_per_thread) const {
    return (size() == 1 || n < min_per_thread * 2) ? 1 : size();
  }

  static constexpr std::int64_t kMinPerThread = 256;  // below this, threading costs more than it saves

 private:
  using Job = void (*)(void*, std::int64_t, std::int64_t, int);
  void Run(std::int64_t n, std::int64_t min_per_thread, Job job, void* context);
  void Work(int index);

  std::vector<std::thread> workers_;
  // the job being run: written by the caller before `generation_` is bumped
  Job job_ = nullptr;
  void* context_ = nullptr;
  std::int64_t n_ = 0;
  int chunks_ = 1;
  // workers spin briefly on `generation_`, then sleep on it (futex)
  alignas(64) std::atomic<std::uint64_t> generation_{0};
  alignas(64) std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace triflock::sim
