// The baselines behind the swarm-controller interface (docs/baselines.md):
// each UAV a velocity-commanded point mass that flies the velocity its
// algorithm asks for (src/sim/baselines.cpp), within uav.accel and uav.speed,
// from what it knows locally: its position, its neighbours' beacons and its
// six proximity readings.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "triflock/sim/baselines.hpp"
#include "triflock/sim/swarm_controller.hpp"

namespace triflock::sim {

namespace {

using core::Mode;

double Norm(Vec3 v) { return std::sqrt(Dot(v, v)); }

class BaselineSwarm final : public SwarmController {
 public:
  explicit BaselineSwarm(SwarmAlgorithm algorithm) : algorithm_(algorithm) {}

  void Init(const World& world) override {
    const WorldDef& def = world.def;
    const auto n = static_cast<std::size_t>(world.count);
    velocity_.assign(n, Vec3{});
    waypoint_.assign(n, 0);
    stage_.assign(n, kToTeamGoal);
    faults_.assign(n, 0);
    reynolds_ = ResolveReynolds(def);
    olfati_saber_ = ResolveOlfatiSaber(def);
    vasarhelyi_ = ResolveVasarhelyi(def);
    lookahead_s_ = BaselineLookahead(def.sim.dt);
    // a reading is a neighbour's sphere when a beacon puts that neighbour's centre within
    // its radius, plus the cone's width at the reading, plus how far it may have flown since
    // the beacon, of the point read on the sensor's axis
    tan_half_ = world.tan_half;
    match_m_ = def.uav.radius + 0.02 +
               def.uav.speed * def.sim.dt * static_cast<double>(world.beacon_delay_steps + world.beacon_period_steps);
  }

  void Step(const World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
            core::ControllerOutput* outputs) override {
    const WorldDef& def = world.def;
    const double dt = def.sim.dt;
    const double dv_max = def.uav.accel * dt;
    std::array<FlockAgent, kBaselineBeacons> neighbours;
    std::array<ProximityPoint, core::kDirCount> obstacles;
    for (std::int32_t i = begin; i < end; ++i) {
      const auto k = static_cast<std::size_t>(i - begin);
      const auto u = static_cast<std::size_t>(i);
      const core::ControllerInput& in = inputs[k];
      core::ControllerOutput& out = outputs[k];
      const FlockAgent self{core::ToWorld(in.position), velocity_[u]};

      // what it hears: a beacon's target is lookahead_s_ ahead along its sender's velocity
      std::size_t heard = 0;
      for (std::int32_t b = 0; b < in.beacon_count && heard < neighbours.size(); ++b) {
        const core::Beacon& beacon = in.beacons[b];
        const Vec3 at = core::ToWorld(beacon.position.ToVec3());
        neighbours[heard++] = {at, (1.0 / lookahead_s_) * (core::ToWorld(beacon.target.ToVec3()) - at)};
      }
      // what it sees
      std::size_t seen = 0;
      for (int d = 0; d < core::kDirCount; ++d) {
        const core::Real reading = in.sensors.range_m[d];
        if (std::isnan(reading)) {
          ++faults_[u];
          continue;
        }
        if (reading < 0) continue;  // nothing in the cone
        const Vec3 axis = core::ToWorld(core::UnitOf(static_cast<core::Dir>(d)));
        if (Explained(self.position + static_cast<double>(reading) * axis, reading, neighbours.data(), heard)) continue;
        obstacles[seen++] = {axis, static_cast<double>(reading)};
      }

      // where it flies: the team's waypoints in turn, then its own goal if it has one
      const auto team = static_cast<std::size_t>(world.team_of[u]);
      const std::int32_t first = world.team_waypoint_start[team];
      const std::int32_t last = world.team_waypoint_start[team + 1] - 1;
      const double radius = BaselineArrivalRadius(def, world.TeamSize(static_cast<std::int32_t>(team)));
      Vec3 goal = world.waypoints[static_cast<std::size_t>(first + waypoint_[u])];
      // a waypoint on the way is passed when the flock this UAV hears (itself and its
      // neighbours, their centre) has arrived: the flock turns together; the team goal is each UAV's own
      Vec3 centre = self.position;
      for (std::size_t n = 0; n < heard; ++n) centre = centre + neighbours[n].position;
      centre = (1.0 / static_cast<double>(heard + 1)) * centre;
      const bool on_the_way = first + waypoint_[u] < last;
      if (stage_[u] == kToTeamGoal && Norm(goal - (on_the_way ? centre : self.position)) <= radius) {
        if (on_the_way) {
          ++waypoint_[u];
        } else {
          stage_[u] = HasIndividual(world, i) ? kToOwnGoal : kArrived;
        }
        goal = world.waypoints[static_cast<std::size_t>(first + waypoint_[u])];
      }
      if (stage_[u] != kToTeamGoal && HasIndividual(world, i)) {
        goal = IndividualGoalOf(world, i);
        if (stage_[u] == kToOwnGoal && Norm(goal - self.position) <= def.planner.accuracy) stage_[u] = kArrived;
      }

      const std::span<const FlockAgent> near(neighbours.data(), heard);
      const std::span<const ProximityPoint> sensed(obstacles.data(), seen);
      Vec3 wanted;
      switch (algorithm_) {
        case SwarmAlgorithm::kReynolds:
          wanted = ReynoldsVelocity(reynolds_, self, near, sensed, goal, dt);
          break;
        case SwarmAlgorithm::kOlfatiSaber:
          wanted = self.velocity + dt * OlfatiSaberAcceleration(olfati_saber_, self, near, sensed, goal);
          break;
        case SwarmAlgorithm::kVasarhelyi:
        default:
          wanted = VasarhelyiVelocity(vasarhelyi_, self, near, sensed, def.arena, goal);
          break;
      }
      // the point mass: at most uav.accel, at most uav.speed (a NaN asks for nothing)
      Vec3 change = wanted - self.velocity;
      if (!std::isfinite(Dot(change, change))) change = Vec3{};
      const double dv = Norm(change);
      if (dv > dv_max) change = (dv_max / dv) * change;
      Vec3 v = self.velocity + change;
      const double speed = Norm(v);
      if (speed > def.uav.speed) v = (def.uav.speed / speed) * v;
      velocity_[u] = v;

      out = core::ControllerOutput{};
      // flown by the simulator as "toward target at speed": one step of v
      out.target = core::ToCore(self.position + lookahead_s_ * v);
      out.speed_mps = static_cast<core::Real>(Norm(v));
      out.mode = stage_[u] == kArrived ? Mode::kDone : (seen > 0 ? Mode::kAvoidEasy : Mode::kCruise);
      out.leader = -1;
      out.dissolved = stage_[u] != kToTeamGoal;
      out.goal_reached = stage_[u] == kArrived;
    }
  }

  std::uint64_t FaultCount() const override {
    std::uint64_t total = 0;
    for (std::uint32_t f : faults_) total += f;
    return total;
  }

 private:
  enum Stage : std::uint8_t { kToTeamGoal, kToOwnGoal, kArrived };

  // the obstacle point `at` (read at `reading` on a sensor's axis) is one of the neighbours heard:
  // the neighbour is not an obstacle (sensors.detect_uavs sees UAVs too)
  bool Explained(Vec3 at, double reading, const FlockAgent* neighbours, std::size_t count) const {
    const double within = match_m_ + reading * tan_half_;
    for (std::size_t n = 0; n < count; ++n) {
      const Vec3 e = neighbours[n].position - at;
      if (Dot(e, e) <= within * within) return true;
    }
    return false;
  }

  static bool HasIndividual(const World& world, std::int32_t i) {
    return !world.has_individual.empty() && world.has_individual[static_cast<std::size_t>(i)];
  }
  static Vec3 IndividualGoalOf(const World& world, std::int32_t i) {
    const auto it = std::lower_bound(world.individual.begin(), world.individual.end(), i,
                                     [](const IndividualGoal& g, std::int32_t id) { return g.uav < id; });
    return it->goal;
  }

  SwarmAlgorithm algorithm_;
  ReynoldsParams reynolds_;
  OlfatiSaberParams olfati_saber_;
  VasarhelyiParams vasarhelyi_;
  double lookahead_s_ = 1.0;
  double tan_half_ = 0.0;  // tan(sensors.fov_deg / 2)
  double match_m_ = 0.0;   // m
  // per UAV (Step writes only its range's)
  std::vector<Vec3> velocity_;           // m/s, flown this step
  std::vector<std::int32_t> waypoint_;   // index in its team's waypoints
  std::vector<Stage> stage_;
  std::vector<std::uint32_t> faults_;    // NaN readings ignored
};

}  // namespace

double BaselineLookahead(double dt) { return std::max(1.0, 2.0 * dt); }

std::unique_ptr<SwarmController> MakeBaselineSwarm(SwarmAlgorithm algorithm) {
  return std::make_unique<BaselineSwarm>(algorithm);
}

}  // namespace triflock::sim
