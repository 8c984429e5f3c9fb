#include "triflock/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace triflock::sim {

namespace {

std::vector<core::FormationLink> FullLinks(const WorldDef& def) {
  const std::int32_t n = def.swarm.count;
  std::vector<core::FormationLink> links(static_cast<std::size_t>(n));
  if (def.swarm.formation.empty()) {
    core::LatticeFormation(n, links.data());
  } else {
    if (static_cast<std::int32_t>(def.swarm.formation.size()) != n - 1) {
      throw std::invalid_argument("swarm.formation must list UAVs 1..count-1");
    }
    links[0] = {-1, core::Side::kLeft};
    std::copy(def.swarm.formation.begin(), def.swarm.formation.end(), links.begin() + 1);
  }
  std::vector<std::int32_t> scratch(static_cast<std::size_t>(n));
  if (!core::IsFormationTree(n, links.data(), scratch.data())) {
    throw std::invalid_argument("swarm.formation is not a tree rooted at UAV 0");
  }
  return links;
}

std::vector<Vec3> SlotsFromTeam(const WorldDef& def, const std::vector<core::FormationLink>& links) {
  const std::int32_t n = def.swarm.count;
  std::vector<Vec3> slots(static_cast<std::size_t>(n));
  std::vector<std::int32_t> scratch(static_cast<std::size_t>(n));
  core::SlotPositions(n, links.data(), def.swarm.spacing, def.swarm.half_angle_deg * core::kPi / 180.0, slots.data(),
                      scratch.data());
  return slots;
}

}  // namespace

std::vector<Vec3> StartPositions(const WorldDef& def) {
  if (!def.swarm.starts.empty()) return def.swarm.starts;
  const auto links = FullLinks(def);
  auto slots = SlotsFromTeam(def, links);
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
  w.links = FullLinks(def);
  w.slot_from_team = SlotsFromTeam(def, w.links);
  w.starts = StartPositions(def);

  // followers of each UAV (CSR, in id order)
  w.follower_start.assign(n + 1, 0);
  for (std::size_t i = 1; i < n; ++i) ++w.follower_start[static_cast<std::size_t>(w.links[i].leader) + 1];
  for (std::size_t i = 1; i <= n; ++i) w.follower_start[i] += w.follower_start[i - 1];
  w.follower_ids.resize(n > 0 ? n - 1 : 0);
  {
    std::vector<std::int32_t> fill(w.follower_start.begin(), w.follower_start.end() - 1);
    for (std::size_t i = 1; i < n; ++i) {
      w.follower_ids[static_cast<std::size_t>(fill[static_cast<std::size_t>(w.links[i].leader)]++)] =
          static_cast<std::int32_t>(i);
    }
  }

  const double half = def.sensors.fov_deg * 0.5 * core::kPi / 180.0;
  w.tan_half = std::tan(half);
  w.sin_half = std::sin(half);
  w.cos_half = std::cos(half);
  w.max_steps = static_cast<std::int64_t>(std::ceil(def.sim.max_time / def.sim.dt - 1e-9));
  w.sensor_period_steps =
      def.sensors.rate_hz <= 0.0
          ? 1
          : std::max<std::int32_t>(1, static_cast<std::int32_t>(std::lround(1.0 / (def.sensors.rate_hz * def.sim.dt))));
  w.latency_steps = std::max<std::int32_t>(
      1, static_cast<std::int32_t>(std::ceil(def.comms.latency / def.sim.dt - 1e-9)));
  w.uav_cell_m = std::max(def.sensors.range + def.uav.radius, def.swarm.spacing);
  w.obstacles = ObstacleIndex(def.obstacles, def.arena, def.sensors.range + def.uav.radius);
  w.waypoints = def.mission.waypoints;

  // altitude layers for narrow passages: adjacent slots of a row differ by one
  // layer; a layer is a whole number of lattice steps of at least 1.5 radii
  const double half_angle = def.swarm.half_angle_deg * core::kPi / 180.0;
  const double row_pitch = 2.0 * def.swarm.spacing * std::sin(half_angle);
  const double layer = def.planner.step * std::ceil(1.5 * def.uav.radius / def.planner.step - 1e-9);

  // the team leader waits for followers to assemble when they start elsewhere
  double depart = 0.0;
  if (!def.swarm.starts.empty()) {
    for (std::size_t i = 1; i < n; ++i) {
      const Vec3 d = (def.swarm.leader_start + w.slot_from_team[i]) - w.starts[i];
      const double manhattan = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
      depart = std::max(depart, 2.0 * manhattan / def.uav.speed + 2.0);
    }
  }

  w.params.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    core::ControllerParams& p = w.params[i];
    p.id = static_cast<std::int32_t>(i);
    p.step_m = def.planner.step;
    for (int k = 0; k < 3; ++k) p.weights[k] = def.planner.weights[static_cast<std::size_t>(k)];
    p.accuracy_m = def.planner.accuracy;
    p.sensor_range_m = def.sensors.range;
    p.clearance_m = 1.5 * def.uav.radius;
    // blocked below the distance at which a seen point could pass closer than
    // the clearance: on the axis after one step, or at the cone's edge abeam
    p.block_distance_m = std::max(def.planner.step + p.clearance_m, p.clearance_m / w.sin_half);
    p.keep_out_m = p.clearance_m;
    p.speed_mps = def.uav.speed;
    p.boost = def.uav.boost;
    p.leader = w.links[i].leader;
    p.slot_offset = i == 0 ? Vec3{} : core::SlotOffset(w.links[i].side, def.swarm.spacing, half_angle);
    p.spacing_m = def.swarm.spacing;
    p.slot_tolerance_m = def.swarm.slot_tolerance;
    p.layer_offset_m = row_pitch > 0.0 ? std::round(2.0 * w.slot_from_team[i].y / row_pitch) * layer : 0.0;
    p.relays = w.follower_start[i + 1] > w.follower_start[i];
    p.waypoints = w.waypoints.data();  // moving World keeps the vector's buffer
    p.waypoint_count = static_cast<std::int32_t>(w.waypoints.size());
    p.depart_time_s = i == 0 ? depart : 0.0;
    p.links = w.links.data();  // moving World keeps the vectors' buffers
    p.team_slots = w.slot_from_team.data();
    p.count = w.count;
  }
  // failures, in time order (ties by UAV id)
  for (const UavFailure& f : def.faults.uav_failures) {
    w.failures.push_back({static_cast<std::int64_t>(std::ceil(f.at / def.sim.dt - 1e-9)), f.uav});
  }
  std::sort(w.failures.begin(), w.failures.end(),
            [](const auto& a, const auto& b) { return a.step != b.step ? a.step < b.step : a.uav < b.uav; });
  for (const IndividualGoal& g : def.mission.individual) {
    core::ControllerParams& p = w.params[static_cast<std::size_t>(g.uav)];
    p.has_individual_goal = true;
    p.individual_goal = g.goal;
  }
  return w;
}

}  // namespace triflock::sim
