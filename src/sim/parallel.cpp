#include "triflock/sim/parallel.hpp"

#include <algorithm>

namespace triflock::sim {

namespace {
constexpr std::int64_t kMinPerThread = 256;  // below this, threading costs more than it saves
}

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { Work(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::Run(std::int64_t n, Job job, void* context) {
  const int threads = size();
  if (threads == 1 || n < kMinPerThread * 2) {
    if (n > 0) job(context, 0, n);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    job_ = job;
    context_ = context;
    n_ = n;
    pending_ = threads - 1;
    ++generation_;
  }
  wake_.notify_all();
  // the calling thread takes chunk 0
  const std::int64_t chunk = (n + threads - 1) / threads;
  job(context, 0, std::min(n, chunk));
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
  context_ = nullptr;
}

void ThreadPool::Work(int index) {
  std::uint64_t seen = 0;
  for (;;) {
    Job job;
    void* context;
    std::int64_t n;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
      context = context_;
      n = n_;
    }
    const std::int64_t chunk = (n + size() - 1) / size();
    const std::int64_t begin = std::min(n, chunk * index);
    const std::int64_t end = std::min(n, begin + chunk);
    if (begin < end) job(context, begin, end);
    {
      std::lock_guard lock(mutex_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

}  // namespace triflock::sim
