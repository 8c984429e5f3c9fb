// `triflock bench`: simulation speed on a documented synthetic world
// (docs/benchmarks.md). The last stdout line is one JSON object.
#pragma once

#include <cstdint>
#include <ostream>

#include "triflock/sim/config.hpp"

namespace triflock::io {

struct BenchOptions {
  std::int64_t uavs = 1000;
  std::int64_t obstacles = 1000;
  std::int64_t steps = 200;
  int threads = 1;
  std::uint64_t seed = 1;
};

// The synthetic world: a lattice team flying across a seeded pillar forest.
sim::WorldDef BenchWorld(const BenchOptions& options);

// Runs the benchmark; returns the process exit status.
int RunBench(const BenchOptions& options, std::ostream& out);

}  // namespace triflock::io
