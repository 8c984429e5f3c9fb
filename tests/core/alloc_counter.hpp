// Counting replacements of the global operator new / delete (alloc_counter.cpp)
// for the tests that prove a hot path allocates nothing.
#pragma once

#include <cstdint>

namespace triflock::testing {

// Counts heap allocations made on any thread while it lives.
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  std::int64_t allocations() const;  // operator new calls since construction
  std::int64_t bytes() const;        // bytes they asked for

 private:
  std::int64_t start_count_;
  std::int64_t start_bytes_;
};

}  // namespace triflock::testing
