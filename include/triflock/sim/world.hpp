// The immutable model of one flight, built once from a WorldDef: obstacle
// boxes and their spatial index, every UAV's controller parameters, the
// formation tree and the start positions. Nothing in it changes while flying.
#pragma once

#include <cstdint>
#include <vector>

#include "triflock/core/controller.hpp"
#include "triflock/sim/config.hpp"
#include "triflock/sim/obstacle_index.hpp"

namespace triflock::sim {

// Move-only: params[i].waypoints points into `waypoints`.
struct World {
  World() = default;
  World(World&&) = default;
  World& operator=(World&&) = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  WorldDef def;
  std::int32_t count = 0;                       // UAVs
  std::vector<core::FormationLink> links;       // count entries, links[0].leader = -1
  std::vector<std::int32_t> follower_start;     // CSR: followers of i are
  std::vector<std::int32_t> follower_ids;       //   follower_ids[follower_start[i] .. follower_start[i+1])
  std::vector<Vec3> slot_from_team;             // m, slot of each UAV relative to UAV 0
  std::vector<Vec3> starts;                     // m, start position of each UAV
  std::vector<core::ControllerParams> params;   // per UAV
  std::vector<Vec3> waypoints;                  // storage behind params[i].waypoints
  ObstacleIndex obstacles;
  struct Failure {
    std::int64_t step;   // the first step the UAV no longer flies
    std::int32_t uav;
  };
  std::vector<Failure> failures;                // faults.uav_failures in time order
  // derived constants
  double tan_half = 0.0;                        // tan(fov / 2)
  double sin_half = 0.0;
  double cos_half = 0.0;
  std::int64_t max_steps = 0;
  std::int32_t sensor_period_steps = 1;         // sensors sampled every this many steps
  std::int32_t latency_steps = 1;               // a message sent at step k is received at k + this
  double uav_cell_m = 1.0;                      // cell of the UAV grid
};

// Start positions of all UAVs (UAV 0 first): swarm.starts if given, else the
// team leader's start plus each slot's offset.
std::vector<Vec3> StartPositions(const WorldDef& def);

// Builds the model. The WorldDef must be valid (triflock::scenario validates it).
World BuildWorld(const WorldDef& def);

}  // namespace triflock::sim
