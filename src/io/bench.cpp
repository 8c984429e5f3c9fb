#include "triflock/io/bench.hpp"

#include <chrono>
#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::io {

sim::WorldDef BenchWorld(const BenchOptions& o) {
  sim::WorldDef def;
  def.name = "bench";
  def.seed = o.seed;
  def.swarm.count = static_cast<std::int32_t>(o.uavs);
  // the lattice team is about sqrt(2 N) rows deep and as wide
  const double rows = std::ceil(std::sqrt(2.0 * static_cast<double>(o.uavs))) + 1.0;
  const double depth = rows * def.swarm.spacing;
  const double width = rows * def.swarm.spacing + 4.0;
  def.arena.min = {-depth - 2.0, -width / 2.0, 0.0};
  def.arena.max = {depth + 40.0, width / 2.0, 3.0};
  def.swarm.leader_start = {0.0, 0.0, 1.2};
  def.mission.waypoints = {{depth + 35.0, 0.0, 1.2}};
  def.sim.max_time = 1e6;
  // pillars ahead of the team, seeded, clear of the start rows
  std::mt19937_64 rng(o.seed);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double x0 = 2.0;
  const double x1 = def.arena.max.x - 2.0;
  for (std::int64_t i = 0; i < o.obstacles; ++i) {
    const double x = x0 + (x1 - x0) * uniform();
    const double y = def.arena.min.y + 0.5 + (width - 1.0) * uniform();
    def.obstacles.push_back({{x - 0.1, y - 0.1, 0.0}, {x + 0.1, y + 0.1, 3.0}});
  }
  return def;
}

int RunBench(const BenchOptions& o, std::ostream& out) {
  const sim::World world = sim::BuildWorld(BenchWorld(o));
  sim::Simulation simulation(world, o.threads);
  simulation.Step();  // warm-up: first-touch allocations
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < o.steps; ++s) simulation.Step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double uav_steps = static_cast<double>(o.uavs) * static_cast<double>(o.steps);
  nlohmann::ordered_json j;
  j["uavs"] = o.uavs;
  j["obstacles"] = o.obstacles;
  j["steps"] = o.steps;
  j["threads"] = o.threads;
  j["wall_time_s"] = wall;
  j["uav_steps_per_s"] = uav_steps / wall;
  j["ns_per_uav_step"] = wall * 1e9 / uav_steps;
  out << j.dump() << std::endl;
  return 0;
}

}  // namespace triflock::io
