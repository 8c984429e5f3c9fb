// A fixed pool of worker threads for data-parallel loops over UAVs. Work is
// split into the same contiguous ranges for a given (n, threads), and every
// range writes only its own elements, so results are bit-identical to one
// thread.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <type_traits>
#include <mutex>
#include <thread>
#include <vector>

namespace triflock::sim {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // 0 = every hardware thread
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls fn(begin, end) over [0, n) in contiguous chunks, on every thread;
  // returns when all chunks are done. Small loops run on the calling thread.
  // Never allocates (the callable is passed by reference, not wrapped).
  template <class Fn>
  void For(std::int64_t n, Fn&& fn) {
    Run(n, [](void* f, std::int64_t b, std::int64_t e) { (*static_cast<std::remove_reference_t<Fn>*>(f))(b, e); },
        static_cast<void*>(&fn));
  }

 private:
  using Job = void (*)(void*, std::int64_t, std::int64_t);
  void Run(std::int64_t n, Job job, void* context);
  void Work(int index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  Job job_ = nullptr;
  void* context_ = nullptr;
  std::int64_t n_ = 0;
  std::uint64_t generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace triflock::sim
