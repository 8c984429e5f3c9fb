// Hand-built worlds for simulator tests (no scenario files).
#pragma once

#include <cstdint>
#include <vector>

#include "triflock/sim/config.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim::testing {

// A single UAV in a 12 x 10 x 3 m arena flying from `start` to `goal`.
inline WorldDef SoloWorld(Vec3 start, Vec3 goal, std::vector<Box> obstacles, double max_time = 200) {
  WorldDef def;
  def.name = "solo";
  def.arena = {{-2, -5, 0}, {10, 5, 3}};
  def.sim.max_time = max_time;
  def.swarm.count = 1;
  def.swarm.leader_start = start;
  def.mission.waypoints = {goal};
  def.obstacles = std::move(obstacles);
  return def;
}

struct Flight {
  Metrics metrics;
  bool finished = false;
  std::int64_t steps = 0;
  std::vector<Vec3> path;  // UAV 0, every step
  std::uint32_t modes_seen = 0;  // UAV 0: bit m set when it flew in core::Mode m
  double max_z = -1e300;         // UAV 0
  bool Saw(core::Mode m) const { return (modes_seen >> static_cast<int>(m)) & 1u; }
};

inline Flight Fly(const WorldDef& def, int threads = 1) {
  const World world = BuildWorld(def);
  Simulation sim(world, threads);
  Flight f;
  while (!sim.Finished()) {
    sim.Step();
    f.path.push_back({sim.x()[0], sim.y()[0], sim.z()[0]});
    f.modes_seen |= 1u << static_cast<int>(sim.modes()[0]);
    if (sim.z()[0] > f.max_z) f.max_z = sim.z()[0];
  }
  f.finished = sim.Finished();
  f.steps = sim.step();
  f.metrics = sim.metrics();
  return f;
}

}  // namespace triflock::sim::testing
