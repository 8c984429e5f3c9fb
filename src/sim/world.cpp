#include "triflock/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "triflock/core/assert.hpp"
#include "triflock/core/rules.hpp"
#include "triflock/sim/baselines.hpp"
#include "obstacle_index.hpp"

namespace triflock::sim {

namespace {

// steps between two events at `hz` (> 0), at least one
std::int32_t StepsPerPeriod(double hz, double dt) {
  const double steps = std::round(1.0 / (hz * dt));
  return static_cast<std::int32_t>(std::clamp(steps, 1.0, 2147483647.0));
}

std::vector<core::FormationLink> FullLinks(const WorldDef& def) {
  if (!def.swarm.formation.empty() && static_cast<std::int32_t>(def.swarm.formation.size()) != def.swarm.count - 1) {
    throw std::invalid_argument("swarm.formation must list UAVs 1..count-1");
  }
  std::vector<core::FormationLink> links = FormationLinks(def.swarm);
  std::vector<std::int32_t> scratch(links.size());
  if (!core::IsFormationTree(def.swarm.count, links.data(), scratch.data())) {
    throw std::invalid_argument("swarm.formation is not a tree rooted at UAV 0");
  }
  return links;
}

// The scenario's values the controller's rules (core/rules.hpp) start from.
core::ScenarioValues RulesValues(const WorldDef& def) {
  core::ScenarioValues v;
  v.step_m = def.planner.step;
  for (int k = 0; k < 3; ++k) v.weights[k] = def.planner.weights[static_cast<std::size_t>(k)];
  v.accuracy_m = def.planner.accuracy;
  v.sensor_range_m = def.sensors.range;
  v.sensor_fov_deg = def.sensors.fov_deg;
  v.uav_radius_m = def.uav.radius;
  v.speed_mps = def.uav.speed;
  v.boost = def.uav.boost;
  v.spacing_m = def.swarm.spacing;
  v.half_angle_deg = def.swarm.half_angle_deg;
  v.slot_tolerance_m = def.swarm.slot_tolerance;
  return v;
}

// Everything that follows from the plan, starts and teams already in `w`.
void FinishWorld(World& w) {
  // every start where its controller, in float, holds it
  for (Vec3& st : w.starts) st = RoundedToFloat(st);
  w.core_waypoints.resize(w.waypoints.size());
  for (std::size_t k = 0; k < w.waypoints.size(); ++k) w.core_waypoints[k] = core::ToCore(w.waypoints[k]);
  const WorldDef& def = w.def;
  const auto plan = w.plan_links.size();

  // the lowest follower of each plan entry (a team of n entries relays from
  // entry k when that follower is below n)
  w.plan_first_follower.assign(plan, -1);
  for (std::size_t k = plan; k-- > 1;) {
    const std::int32_t leader = w.plan_links[k].leader;
    if (leader >= 0) w.plan_first_follower[static_cast<std::size_t>(leader)] = static_cast<std::int32_t>(k);
  }

  const double half = def.sensors.fov_deg * 0.5 * core::kPiD / 180.0;
  w.tan_half = std::tan(half);
  w.sin_half = std::sin(half);
  w.cos_half = std::cos(half);
  w.max_steps = static_cast<std::int64_t>(std::ceil(def.sim.max_time / def.sim.dt - 1e-9));
  w.sensor_period_steps = def.sensors.rate_hz <= 0.0 ? 1 : StepsPerPeriod(def.sensors.rate_hz, def.sim.dt);
  w.latency_steps = std::max<std::int32_t>(
      1, static_cast<std::int32_t>(std::ceil(def.comms.latency / def.sim.dt - 1e-9)));
  w.uav_cell_m = std::max(def.sensors.range + def.uav.radius, def.swarm.spacing);
  w.obstacles = std::make_shared<const ObstacleIndex>(def.obstacles, def.arena, def.sensors.range + def.uav.radius);

  // the parameters every UAV shares: the controller's own rules (core/rules.hpp)
  const core::ScenarioValues rules = RulesValues(def);
  core::ControllerParams& p = w.base_params;
  p = core::DeriveControllerParams(rules);
  // the formation plan, for repairs (moving World keeps the vectors' buffers)
  p.links = w.plan_links.data();
  w.core_plan_slots.resize(w.plan_slots.size());
  for (std::size_t k = 0; k < w.plan_slots.size(); ++k) w.core_plan_slots[k] = core::ToCore(w.plan_slots[k]);
  p.team_slots = w.core_plan_slots.data();
  p.arena_min = core::ToCore(def.arena.min);
  p.arena_max = core::ToCore(def.arena.max);
  // beacons: the period, and the separation they keep (two radii, plus a step
  // for each UAV: the neighbour's beacon is up to a period old)
  w.beacon_period_steps = def.comms.beacon_hz <= 0.0 ? 0 : StepsPerPeriod(def.comms.beacon_hz, def.sim.dt);
  p.separation_m = static_cast<core::Real>(w.beacon_period_steps > 0 ? 2.0 * def.uav.radius + 2.0 * def.planner.step : 0.0);
  if (def.swarm.algorithm != SwarmAlgorithm::kEpbha) {
    // a baseline's neighbour beacons (docs/baselines.md): every step unless comms.beacon_hz says,
    // within the radio's range and the algorithm's, late and lost as the radio's messages
    w.beacon_period_steps = def.comms.beacon_hz <= 0.0 ? 1 : StepsPerPeriod(def.comms.beacon_hz, def.sim.dt);
    w.beacon_range_m = std::min(def.comms.range, BaselineInteractionRange(def));
    w.beacon_capacity = kBaselineBeacons;
    w.beacon_delay_steps = w.latency_steps;
    w.beacon_loss = def.comms.loss;
    w.beacon_max_age_steps = w.beacon_period_steps + w.beacon_delay_steps;  // a silent (failed) neighbour is forgotten
  }
  const double half_angle = def.swarm.half_angle_deg * core::kPiD / 180.0;
  w.slot_offset_of_side[0] = core::ToCore(core::SlotOffset(core::Side::kLeft, def.swarm.spacing, half_angle));
  w.slot_offset_of_side[1] = core::ToCore(core::SlotOffset(core::Side::kRight, def.swarm.spacing, half_angle));

  // altitude layers for narrow passages (core::LayerHeight, core::PlanLayer)
  w.layer_m = core::LayerHeight(rules);
  w.plan_layer.assign(plan, 0.0f);
  for (std::size_t k = 0; k < plan; ++k) w.plan_layer[k] = core::PlanLayer(rules, w.plan_slots[k].y);
  // (none when no UAV has one: a swarm of independent teams)
  w.has_individual.assign(w.individual.empty() ? 0 : static_cast<std::size_t>(w.count), 0);
  for (const IndividualGoal& g : w.individual) w.has_individual[static_cast<std::size_t>(g.uav)] = 1;

  // failures, in time order (ties by UAV id)
  w.failures.clear();
  for (const UavFailure& f : def.faults.uav_failures) {
    w.failures.push_back({static_cast<std::int64_t>(std::ceil(f.at / def.sim.dt - 1e-9)), f.uav});
  }
  std::sort(w.failures.begin(), w.failures.end(),
            [](const auto& a, const auto& b) { return a.step != b.step ? a.step < b.step : a.uav < b.uav; });
}

}  // namespace

void World::PatchParams(std::int32_t i, core::ControllerParams* params) const {
  core::ControllerParams& p = *params;
  const auto k = static_cast<std::size_t>(i);
  // a later member of the team *params was patched for keeps the team's
  // fields (UAVs are patched in id order, team after team)
  std::int32_t entry = i - p.team_first;
  if (entry <= 0 || entry >= p.count) {
    const auto team = static_cast<std::size_t>(team_of[k]);
    p.team_first = team_leader[team];
    p.count = TeamSize(static_cast<std::int32_t>(team));
    p.waypoints = core_waypoints.data() + team_waypoint_start[team];  // moving World keeps the vector's buffer
    p.waypoint_count = team_waypoint_start[team + 1] - team_waypoint_start[team];
    entry = i - p.team_first;
    // the team leader waits for its followers (none of a group world's does)
    p.depart_time_s = entry == 0 && !team_depart_s.empty() ? static_cast<core::Real>(team_depart_s[team]) : 0.0f;
  } else {
    p.depart_time_s = 0.0f;  // a follower in the plan (only entry 0 leads)
  }
  const auto e = static_cast<std::size_t>(entry);
  core::FormationLink link = plan_links[e];
  if (link.leader >= 0) link.leader += p.team_first;
  p.id = i;
  p.leader = link.leader;
  p.slot_offset = link.leader < 0 ? core::Vec3{} : slot_offset_of_side[static_cast<int>(link.side)];
  p.layer_offset_m = static_cast<core::Real>(static_cast<double>(plan_layer[e]) * layer_m);
  p.relays = plan_first_follower[e] >= 0 && plan_first_follower[e] < p.count;
  if (has_individual.empty()) return;  // no UAV has its own goal: *params holds base_params' (none)
  if (has_individual[k]) {
    const auto it = std::lower_bound(individual.begin(), individual.end(), i,
                                     [](const IndividualGoal& g, std::int32_t id) { return g.uav < id; });
    p.has_individual_goal = true;
    p.individual_goal = core::ToCore(it->goal);
  } else {
    p.has_individual_goal = base_params.has_individual_goal;
    p.individual_goal = base_params.individual_goal;
  }
}

std::vector<core::FormationLink> FormationLinks(const SwarmDef& swarm) {
  std::vector<core::FormationLink> links(static_cast<std::size_t>(std::max(swarm.count, 0)));
  if (swarm.formation.empty()) {
    core::LatticeFormation(swarm.count, links.data());
  } else {
    TRIFLOCK_ASSERT(swarm.formation.size() + 1 == links.size());
    links[0] = {-1, core::Side::kLeft};
    std::copy(swarm.formation.begin(), swarm.formation.end(), links.begin() + 1);
  }
  return links;
}

std::vector<Vec3> FormationSlots(const SwarmDef& swarm, const std::vector<core::FormationLink>& links) {
  std::vector<Vec3> slots(links.size());
  std::vector<std::int32_t> scratch(links.size());
  core::SlotPositions(static_cast<std::int32_t>(links.size()), links.data(), swarm.spacing,
                      swarm.half_angle_deg * core::kPiD / 180.0, slots.data(), scratch.data());
  return slots;
}

std::vector<Vec3> StartPositions(const WorldDef& def) {
  if (!def.swarm.starts.empty()) return def.swarm.starts;
  auto slots = FormationSlots(def.swarm, FullLinks(def));
  for (Vec3& s : slots) s = def.swarm.leader_start + s;
  return slots;
}

World BuildWorld(const WorldDef& def) {
  World w;
  w.def = def;
  w.count = def.swarm.count;
  if (w.count <= 0) throw std::invalid_argument("swarm.count must be positive");
  if (def.mission.waypoints.empty()) throw std::invalid_argument("mission needs a goal");
  const auto n = static_cast<std::size_t>(w.count);
  // one team: the plan is the whole swarm's
  w.plan_links = FullLinks(def);
  w.plan_slots = FormationSlots(def.swarm, w.plan_links);
  w.starts = StartPositions(def);
  // a baseline flies no formation: the lattice only places the starts, and nobody follows anybody
  if (def.swarm.algorithm != SwarmAlgorithm::kEpbha) {
    for (core::FormationLink& link : w.plan_links) link.leader = -1;
  }

  // one team, rooted at UAV 0
  w.team_of.assign(n, 0);
  w.team_leader = {0};
  w.waypoints = def.mission.waypoints;
  w.team_waypoint_start = {0, static_cast<std::int32_t>(w.waypoints.size())};
  // the team leader waits for followers to assemble when they start elsewhere
  const double depart = def.swarm.starts.empty() ? 0.0
                                                 : core::TeamDepartTime(RulesValues(def), def.swarm.leader_start,
                                                                        w.plan_slots.data(), w.starts.data(), w.count);
  w.team_depart_s = {depart};
  // individual goals, one per UAV (a later entry for the same UAV wins)
  w.individual = def.mission.individual;
  std::stable_sort(w.individual.begin(), w.individual.end(),
                   [](const IndividualGoal& a, const IndividualGoal& b) { return a.uav < b.uav; });
  std::vector<IndividualGoal> last;
  for (std::size_t k = 0; k < w.individual.size(); ++k) {
    if (k + 1 < w.individual.size() && w.individual[k + 1].uav == w.individual[k].uav) continue;
    last.push_back(w.individual[k]);
  }
  w.individual = std::move(last);
  FinishWorld(w);
  return w;
}

void SetGoal(World& world, std::int32_t uav, Vec3 goal) {
  if (uav < 0 || uav >= world.count) throw std::out_of_range("no UAV " + std::to_string(uav));
  if (world.TeamFirst(uav) == uav) {
    const auto team = static_cast<std::size_t>(world.team_of[static_cast<std::size_t>(uav)]);
    const auto last = static_cast<std::size_t>(world.team_waypoint_start[team + 1] - 1);
    world.waypoints[last] = goal;
    world.core_waypoints[last] = core::ToCore(goal);
    return;
  }
  if (world.has_individual.empty()) world.has_individual.assign(static_cast<std::size_t>(world.count), 0);
  auto it = std::lower_bound(world.individual.begin(), world.individual.end(), uav,
                             [](const IndividualGoal& g, std::int32_t id) { return g.uav < id; });
  if (it != world.individual.end() && it->uav == uav) {
    it->goal = goal;
  } else {
    world.individual.insert(it, IndividualGoal{uav, goal});
  }
  world.has_individual[static_cast<std::size_t>(uav)] = 1;
}

World BuildGroupWorld(const WorldDef& base, std::span<const GroupDef> groups) {
  if (groups.empty()) throw std::invalid_argument("a group world needs a group");
  World w;
  w.def = base;
  w.def.swarm.formation.clear();
  w.def.swarm.starts.clear();
  w.def.mission = MissionDef{};
  std::size_t count = 0;
  std::int32_t largest = 0;
  for (const GroupDef& g : groups) {
    if (g.size <= 0) throw std::invalid_argument("a group needs a UAV");
    count += static_cast<std::size_t>(g.size);
    largest = std::max(largest, g.size);
  }
  if (count > static_cast<std::size_t>(INT32_MAX / 2)) throw std::invalid_argument("too many UAVs");
  w.count = static_cast<std::int32_t>(count);
  w.def.swarm.count = w.count;

  // the lattice layout of the largest group; a smaller group is its prefix
  const auto largest_n = static_cast<std::size_t>(largest);
  std::vector<core::FormationLink> group_links(largest_n);
  core::LatticeFormation(largest, group_links.data());
  std::vector<Vec3> group_slots(largest_n);
  std::vector<std::int32_t> scratch(largest_n);
  core::SlotPositions(largest, group_links.data(), base.swarm.spacing, base.swarm.half_angle_deg * core::kPiD / 180.0,
                      group_slots.data(), scratch.data());

  // every team flies a prefix of the largest one's plan
  w.plan_links = std::move(group_links);
  w.plan_slots = std::move(group_slots);
  w.team_of.resize(count);
  w.team_leader.resize(groups.size());
  w.team_start.resize(groups.size());
  w.team_waypoint_start.resize(groups.size() + 1);
  w.waypoints.resize(groups.size());
  w.team_depart_s.clear();  // every team leaves at once
  std::size_t first = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::fill_n(w.team_of.begin() + static_cast<std::ptrdiff_t>(first), groups[g].size, static_cast<std::int32_t>(g));
    w.team_leader[g] = static_cast<std::int32_t>(first);
    w.team_start[g] = groups[g].leader_start;
    w.team_waypoint_start[g] = static_cast<std::int32_t>(g);
    w.waypoints[g] = groups[g].goal;
    first += static_cast<std::size_t>(groups[g].size);
  }
  w.team_waypoint_start[groups.size()] = static_cast<std::int32_t>(groups.size());
  FinishWorld(w);
  return w;
}

}  // namespace triflock::sim
