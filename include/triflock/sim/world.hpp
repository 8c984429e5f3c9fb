// The immutable model of one flight, built once from a WorldDef: obstacle
// boxes and their spatial index, every UAV's controller parameters, the
// formation trees and the start positions. Nothing in it changes while flying,
// but the goals SetGoal changes between steps.
//
// A world holds one or more teams. A scenario (format 1) is one team rooted at
// UAV 0; BuildGroupWorld makes many independent teams, each a small formation
// with its own leader and goal (the `triflock bench` world).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "triflock/core/assert.hpp"
#include "triflock/core/controller.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::sim {

class ObstacleIndex;  // the simulator's spatial index of the boxes (src/sim/obstacle_index.hpp)

// Move-only: the parameters handed to the controllers point into `waypoints`,
// `plan_links` and `plan_slots`.
//
// Per UAV it keeps only what is that UAV's alone (its team, whether it has
// its own goal); what every team shares (the formation plan) and what each
// team has (its start, goal, first UAV) is kept once, so a million UAVs in
// small teams cost some 26 bytes each here.
// v rounded to float, component by component, back in double: where a
// controller (in float) holds a position. (Through volatile: g++ 12 at -O3
// vectorises the round trip of a pair of components and drops the rounding.)
inline Vec3 RoundedToFloat(Vec3 v) {
  Vec3 out;
  for (int a = 0; a < 3; ++a) {
    volatile float f = static_cast<float>(v[a]);
    out[a] = f;
  }
  return out;
}

struct World {
  World() = default;
  World(World&&) = default;
  World& operator=(World&&) = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  WorldDef def;
  std::int32_t count = 0;                       // UAVs
  // the formation plan of a team: entry k is the team's k-th UAV (from its
  // first, the team leader), leaders named team-relative (-1 for entry 0). A
  // team of n UAVs flies the first n entries (the lattice layout of a smaller
  // team is a prefix of a larger one's).
  std::vector<core::FormationLink> plan_links;
  std::vector<Vec3> plan_slots;                 // m, entry k's slot relative to entry 0
  std::vector<core::Vec3> core_plan_slots;      // the same, as the controllers get them (float)
  std::vector<float> plan_layer;                // entry k's passage layer (a whole number, exact in a float)
  std::vector<std::int32_t> plan_first_follower;  // lowest entry that follows entry k, -1 for none
  std::vector<Vec3> starts;                     // m, start of each UAV (one team, rounded to float); empty: team_start + slot
  std::vector<Vec3> team_start;                 // m, per team: its leader's start (group worlds)
  std::shared_ptr<const ObstacleIndex> obstacles;  // the boxes (def.obstacles) indexed for the sensors
  struct Failure {
    std::int64_t step;   // the first step the UAV no longer flies
    std::int32_t uav;
  };
  std::vector<Failure> failures;                // faults.uav_failures in time order

  // teams: team t is UAVs team_leader[t] .. team_leader[t] + team size - 1,
  // led by the first, and visits
  // waypoints[team_waypoint_start[t] .. team_waypoint_start[t+1]) in order
  std::vector<std::int32_t> team_of;            // per UAV
  std::vector<std::int32_t> team_leader;        // per team: its first UAV
  std::vector<std::int32_t> team_waypoint_start;
  std::vector<Vec3> waypoints;
  std::vector<core::Vec3> core_waypoints;       // the same, as the controllers get them (float)
  std::vector<double> team_depart_s;            // s, per team: its leader hovers until then (empty: 0)

  // controller parameters: one shared template, completed per UAV by FillParams
  // (a million UAVs need not hold a million copies of the same numbers)
  core::ControllerParams base_params;
  core::Vec3 slot_offset_of_side[2];            // m, a follower's slot relative to its leader
  double layer_m = 0.0;                         // m, one altitude layer of a narrow passage
  std::vector<IndividualGoal> individual;       // sorted by UAV
  std::vector<std::uint8_t> has_individual;     // per UAV (empty: none has an individual goal)

  // derived constants
  double tan_half = 0.0;                        // tan(fov / 2)
  double sin_half = 0.0;
  double cos_half = 0.0;
  std::int64_t max_steps = 0;
  std::int32_t sensor_period_steps = 1;         // sensors sampled every this many steps
  std::int32_t latency_steps = 1;               // a message sent at step k is received at k + this
  std::int32_t beacon_period_steps = 0;         // a UAV beacons every this many steps (0: no beacons)
  // beacons as the algorithm flown hears them: EPBHA's short-range ones (docs/algorithm.md §12),
  // or a baseline's neighbour beacons (docs/baselines.md) through the radio's range, latency and loss
  double beacon_range_m = 1.0;                  // m, heard within this distance
  std::int32_t beacon_capacity = core::kMaxBeacons;  // the nearest beacons a controller gets
  std::int32_t beacon_delay_steps = 1;          // a beacon sent at step k is heard from k + this on
  double beacon_loss = 0.0;                     // probability that one receiver misses one beacon
  std::int32_t beacon_max_age_steps = 0;        // an older last beacon is no longer used (0: kept for ever)
  double uav_cell_m = 1.0;                      // separation is exact below this distance

  std::int32_t team_count() const { return static_cast<std::int32_t>(team_leader.size()); }
  std::int32_t TeamSize(std::int32_t team) const {
    const auto t = static_cast<std::size_t>(team);
    return (t + 1 < team_leader.size() ? team_leader[t + 1] : count) - team_leader[t];
  }
  // the id of UAV i's team's first UAV (entry 0 of the plan)
  std::int32_t TeamFirst(std::int32_t i) const {
    TRIFLOCK_ASSERT(i >= 0 && i < count);
    return team_leader[static_cast<std::size_t>(team_of[static_cast<std::size_t>(i)])];
  }
  // UAV i's link of the plan, with its leader's id (-1: it leads its team)
  core::FormationLink Link(std::int32_t i) const {
    const std::int32_t first = TeamFirst(i);
    TRIFLOCK_ASSERT(static_cast<std::size_t>(i - first) < plan_links.size());
    core::FormationLink link = plan_links[static_cast<std::size_t>(i - first)];
    if (link.leader >= 0) link.leader += first;
    return link;
  }
  // m, UAV i's slot relative to its team's leader
  Vec3 Slot(std::int32_t i) const { return plan_slots[static_cast<std::size_t>(i - TeamFirst(i))]; }
  // m, where UAV i starts
  // (where its controller, in float, holds it: the start rounded to float)
  Vec3 Start(std::int32_t i) const {
    if (!starts.empty()) return starts[static_cast<std::size_t>(i)];
    return RoundedToFloat(team_start[static_cast<std::size_t>(team_of[static_cast<std::size_t>(i)])] + Slot(i));
  }
  // UAV i leads followers of its own in the plan
  bool Relays(std::int32_t i) const {
    const std::int32_t f = plan_first_follower[static_cast<std::size_t>(i - TeamFirst(i))];
    return f >= 0 && f < TeamSize(team_of[static_cast<std::size_t>(i)]);
  }
  // m, the slot of follower i relative to `leader`, the UAV it follows now:
  // the controller's own rule (core::SlotOffsetTo) on UAV i's parameters, so
  // the formation error is measured from the slot the controller flies to
  Vec3 SlotOffset(std::int32_t i, std::int32_t leader) const {
    return core::ToWorld(core::SlotOffsetTo(Params(i), leader));
  }
  // The controller parameters of UAV i (the same values for the whole flight).
  void FillParams(std::int32_t i, core::ControllerParams* params) const {
    *params = base_params;
    PatchParams(i, params);
  }
  // Sets the fields that differ between UAVs (id, formation, layer, team,
  // goals); *params must hold base_params or another UAV's parameters of
  // this world (a team's fields are kept from one member to the next).
  void PatchParams(std::int32_t i, core::ControllerParams* params) const;
  core::ControllerParams Params(std::int32_t i) const {
    core::ControllerParams p;
    FillParams(i, &p);
    return p;
  }
};

// The formation tree of the whole swarm, UAV 0 first (links[0].leader = -1):
// swarm.formation when listed (it must name UAVs 1..count-1), else the lattice
// layout. Not checked: the loader validates it (core::CheckFormationTree).
std::vector<core::FormationLink> FormationLinks(const SwarmDef& swarm);
// m, every UAV's slot relative to UAV 0 in that tree (swarm.spacing and
// half_angle_deg), UAV 0 first ({0, 0, 0}).
std::vector<Vec3> FormationSlots(const SwarmDef& swarm, const std::vector<core::FormationLink>& links);
inline std::vector<Vec3> FormationSlots(const SwarmDef& swarm) { return FormationSlots(swarm, FormationLinks(swarm)); }

// Start positions of all UAVs (UAV 0 first): swarm.starts if given, else the
// team leader's start plus each slot's offset. Requires a valid world (as loaded).
std::vector<Vec3> StartPositions(const WorldDef& def);

// Builds the model. The WorldDef must be valid (triflock::scenario validates it).
World BuildWorld(const WorldDef& def);

// Changes UAV `uav`'s goal between two steps (the Python module's set_goal,
// docs/python.md): the team goal (its team's last waypoint) when `uav` leads
// its team in the plan, else its individual goal (as mission.individual),
// flown to once the formation dissolves. The controllers read goals from the
// world at every tick. world.def keeps the scenario's goals. Throws
// std::out_of_range for a bad id.
void SetGoal(World& world, std::int32_t uav, Vec3 goal);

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
