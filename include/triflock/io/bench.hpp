// `triflock bench`: simulation speed on a documented synthetic world
// (docs/benchmarks.md). The last stdout line is one JSON object.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "triflock/sim/config.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::io {

// `--swarm-metrics`: fly with the swarm metrics (docs/metrics.md), without,
// or compare both: two simulations of the same world flown in interleaved
// rounds of the same steps, each round timed (docs/benchmarks.md)
enum class SwarmMetricsMode { kOn, kOff, kCompare };

struct BenchOptions {
  std::int64_t uavs = 1000;
  std::int64_t obstacles = 1000;
  std::int64_t steps = 200;
  std::int64_t warmup = 1;   // steps flown before the timed ones (the first touches every page)
  int threads = 0;  // 0 = every hardware thread
  std::uint64_t seed = 1;
  // m, side of every pillar; 0: the M pillars fill 5% of the swarm's square
  // (their size follows from N and M). Given, they fill 5% of a square of their
  // own, centred on the swarm's, and the arena is the larger of the two.
  double pillar_size_m = 0.0;
  std::int32_t memory_kib = 8;  // planner.memory_kib of every UAV (0: the paper's memoryless rules)
  SwarmMetricsMode swarm_metrics = SwarmMetricsMode::kOn;
  std::int64_t rounds = 5;      // kCompare: the timed steps are flown in this many rounds on each
};

// The synthetic world: independent triangle groups of three, each with its own
// goal, on a jittered square lattice in a seeded forest of full-height square
// pillars filling 5% of the volume (docs/benchmarks.md).
struct BenchWorldDef {
  sim::WorldDef base;                  // arena, obstacles, every default of scenario format 1
  std::vector<sim::GroupDef> groups;   // ceil(uavs / 3) groups; the last has the remainder
  double pillar_size_m = 0.0;          // side of every pillar
};
BenchWorldDef MakeBenchWorld(const BenchOptions& options);
sim::World BuildBenchWorld(const BenchOptions& options);

// Runs the benchmark and writes its JSON line to `out` (named "stdout" in
// errors); returns the process exit status. Throws OutputError if `out` fails.
int RunBench(const BenchOptions& options, std::ostream& out);

}  // namespace triflock::io
