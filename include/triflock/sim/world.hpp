// The immutable model of one flight, built once from a WorldDef: obstacle
// boxes and their spatial index, every UAV's controller parameters, the
// formation trees and the start positions. Nothing in it changes while flying.
//
// A world holds one or more teams. A scenario (format 1) is one team rooted at
// UAV 0; BuildGroupWorld makes many independent teams, each a small formation
// with its own leader and goal (the `triflock bench` world).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "triflock/core/controller.hpp"
#include "triflock/sim/config.hpp"
#include "triflock/sim/obstacle_index.hpp"

namespace triflock::sim {

// Move-only: the parameters handed to the controllers point into `waypoints`,
// `links` and `slot_from_team`.
struct World {
  World() = default;
  World(World&&) = default;
  World& operator=(World&&) = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  WorldDef def;
  std::int32_t count = 0;                       // UAVs
  std::vector<core::FormationLink> links;       // count entries; leader -1 for each team's leader
  std::vector<std::int32_t> follower_start;     // CSR: followers of i are
  std::vector<std::int32_t> follower_ids;       //   follower_ids[follower_start[i] .. follower_start[i+1])
  std::vector<Vec3> slot_from_team;             // m, slot of each UAV relative to its team's leader
  std::vector<Vec3> starts;                     // m, start position of each UAV
  ObstacleIndex obstacles;
  struct Failure {
    std::int64_t step;   // the first step the UAV no longer flies
    std::int32_t uav;
  };
  std::vector<Failure> failures;                // faults.uav_failures in time order

  // teams: team t is led by team_leader[t] and visits
  // waypoints[team_waypoint_start[t] .. team_waypoint_start[t+1]) in order
  std::vector<std::int32_t> team_of;            // per UAV
  std::vector<std::int32_t> team_leader;        // per team
  std::vector<std::int32_t> team_waypoint_start;
  std::vector<Vec3> waypoints;
  std::vector<double> team_depart_s;            // s, the team leader hovers until then

  // controller parameters: one shared template, completed per UAV by FillParams
  // (a million UAVs need not hold a million copies of the same numbers)
  core::ControllerParams base_params;
  Vec3 slot_offset_of_side[2];                  // m, a follower's slot relative to its leader
  double layer_m = 0.0;                         // m, one altitude layer of a narrow passage
  std::vector<float> layer_index;               // per UAV: its layer (a whole number, exact in a float)
  std::vector<IndividualGoal> individual;       // sorted by UAV
  std::vector<std::uint8_t> has_individual;     // per UAV

  // derived constants
  double tan_half = 0.0;                        // tan(fov / 2)
  double sin_half = 0.0;
  double cos_half = 0.0;
  std::int64_t max_steps = 0;
  std::int32_t sensor_period_steps = 1;         // sensors sampled every this many steps
  std::int32_t latency_steps = 1;               // a message sent at step k is received at k + this
  double uav_cell_m = 1.0;                      // separation is exact below this distance

  std::int32_t team_count() const { return static_cast<std::int32_t>(team_leader.size()); }
  // The controller parameters of UAV i (the same values for the whole flight).
  void FillParams(std::int32_t i, core::ControllerParams* params) const {
    *params = base_params;
    PatchParams(i, params);
  }
  // Sets the fields that differ between UAVs (id, formation, layer, team,
  // goals); *params must hold base_params or another UAV's parameters.
  void PatchParams(std::int32_t i, core::ControllerParams* params) const;
  core::ControllerParams Params(std::int32_t i) const {
    core::ControllerParams p;
    FillParams(i, &p);
    return p;
  }
};

// Start positions of all UAVs (UAV 0 first): swarm.starts if given, else the
// team leader's start plus each slot's offset.
std::vector<Vec3> StartPositions(const WorldDef& def);

// Builds the model. The WorldDef must be valid (triflock::scenario validates it).
World BuildWorld(const WorldDef& def);

// One independent team of a group world.
struct GroupDef {
  Vec3 leader_start;      // m; the others start on their slots behind it
  Vec3 goal;              // m, the team's goal
  std::int32_t size = 3;  // UAVs, in the lattice layout (3: a triangle)
};

// A world of independent teams, ids group by group, each group's leader first.
// `base` gives everything but the swarm's layout and the mission:
// base.swarm.count, formation, starts and base.mission are ignored.
World BuildGroupWorld(const WorldDef& base, std::span<const GroupDef> groups);

}  // namespace triflock::sim
