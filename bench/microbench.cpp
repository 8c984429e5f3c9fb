// Google Benchmark microbenchmarks of the hot paths (docs/benchmarks.md):
// one controller decision, the six-sensor query against the obstacle index,
// and one simulation step of the `triflock bench` world.
//   build/bench/triflock_microbench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "triflock/core/controller.hpp"
#include "triflock/io/bench.hpp"
#include "triflock/sim/geometry.hpp"
#include "triflock/sim/random.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"
#include "sim/obstacle_index.hpp"  // an internal of the simulator, measured here

namespace {

using namespace triflock;

// --- a controller decision ---------------------------------------------------------
// The UAV always stands on its commanded coordinate, so every tick decides a
// new one: free space (cost descent), or an obstacle ahead (EPBHA).
void ControllerDecision(benchmark::State& state, bool obstacle) {
  const core::Vec3 goal{1000, 3, 1.2};
  core::ControllerParams params;
  params.waypoints = &goal;
  params.waypoint_count = 1;
  core::ControllerState s;
  core::ControllerInit(params, {0, 0, 1.2}, &s);
  core::ControllerInput in;
  core::ControllerOutput out;
  if (obstacle) in.sensors.range_m[static_cast<int>(core::Dir::kFront)] = 0.3;
  std::int64_t decisions = 0;
  for (auto _ : state) {
    in.position = s.target;
    in.time_s += 0.02;
    core::ControllerStep(params, &s, in, &out);
    decisions += out.decided ? 1 : 0;
    benchmark::DoNotOptimize(out);
  }
  state.counters["decided"] = benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kAvgIterations);
}
BENCHMARK_CAPTURE(ControllerDecision, free_space, false);
BENCHMARK_CAPTURE(ControllerDecision, obstacle_ahead, true);

// A controller tick between lattice points (the common case: nine ticks in ten).
void ControllerFlying(benchmark::State& state) {
  const core::Vec3 goal{1000, 3, 1.2};
  core::ControllerParams params;
  params.waypoints = &goal;
  params.waypoint_count = 1;
  core::ControllerState s;
  core::ControllerInit(params, {0, 0, 1.2}, &s);
  core::ControllerInput in;
  core::ControllerOutput out;
  in.position = s.target;
  core::ControllerStep(params, &s, in, &out);  // decides: the target moves on
  in.position = {s.target.x - 0.05f, s.target.y, s.target.z};
  for (auto _ : state) {
    core::ControllerStep(params, &s, in, &out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(ControllerFlying);

// --- the six-sensor query ------------------------------------------------------------
// Six exact cones against the arena and every box the obstacle index lists
// near a UAV, at random points of the bench world's forest.
void SixSensorQuery(benchmark::State& state) {
  io::BenchOptions options;
  options.uavs = 30000;
  options.obstacles = state.range(0);
  const io::BenchWorldDef def = io::MakeBenchWorld(options);
  const sim::ObstacleIndex index(def.base.obstacles, def.base.arena, def.base.sensors.range + def.base.uav.radius);
  const double half = def.base.sensors.fov_deg * 0.5 * core::kPiD / 180.0;
  const double tan_half = std::tan(half);
  const double sin_half = std::sin(half);
  const double range = def.base.sensors.range;
  // points near the pillars (within 1 m), where the sensors see something
  std::mt19937_64 rng(5);
  std::vector<sim::Vec3> points;
  const sim::Vec3 size = def.base.arena.max - def.base.arena.min;
  while (points.size() < 4096) {
    const sim::Box& b = def.base.obstacles[rng() % def.base.obstacles.size()];
    const double u = sim::UnitFromBits(rng());
    const double v = sim::UnitFromBits(rng());
    const sim::Vec3 p{b.min.x - 1.0 + (b.max.x - b.min.x + 2.0) * u, b.min.y - 1.0 + (b.max.y - b.min.y + 2.0) * v,
                       1.5};
    if (p.x > def.base.arena.min.x && p.x < def.base.arena.min.x + size.x && !sim::Contains(b, p)) points.push_back(p);
  }
  std::size_t k = 0;
  std::int64_t boxes = 0;
  for (auto _ : state) {
    const sim::Vec3 p = points[k++ & 4095];
    double best[core::kDirCount];
    sim::SenseArena(def.base.arena, p, sin_half, best);
    const auto near = index.Near(p);
    boxes += static_cast<std::int64_t>(near.size());
    for (std::int32_t id : near) sim::SenseBox(def.base.obstacles[static_cast<std::size_t>(id)], p, tan_half, range, best);
    benchmark::DoNotOptimize(best);
  }
  state.counters["boxes_listed"] = benchmark::Counter(static_cast<double>(boxes), benchmark::Counter::kAvgIterations);
}
BENCHMARK(SixSensorQuery)->Arg(1000)->Arg(10000)->Arg(100000);

// --- one step ------------------------------------------------------------------------
// One Simulation::Step of the bench world (everything a run does), one thread;
// items per second = UAV-steps per second.
void SimulationStep(benchmark::State& state) {
  io::BenchOptions options;
  options.uavs = state.range(0);
  options.obstacles = state.range(0) / 10;
  const sim::World world = io::BuildBenchWorld(options);
  sim::Simulation simulation(world, 1);
  simulation.Step();
  for (auto _ : state) simulation.Step();
  state.SetItemsProcessed(state.iterations() * world.count);
  // seconds per UAV-step (shown with an SI prefix: "95n" = 95 ns)
  state.counters["per_uav_step"] = benchmark::Counter(
      static_cast<double>(world.count) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(SimulationStep)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
