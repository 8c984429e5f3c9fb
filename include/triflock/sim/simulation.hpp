// Stepping a swarm through its world in the fixed order
//   sense -> think -> act (radio) -> integrate -> metrics,
// with the mutable per-UAV data kept as structure of arrays. Metrics observe
// from outside: the controllers never see them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "triflock/core/controller.hpp"
#include "triflock/sim/swarm_controller.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {

// What happened during a step, for events.jsonl and the report.
struct Event {
  enum class Type : std::uint8_t {
    kMode,              // a UAV's mode changed (and held for 0.2 s)
    kWaypoint,          // the team leader reached a waypoint
    kTeamGoal,          // the team leader reached the team goal: the formation dissolves
    kGoalReached,       // a UAV reached its final goal (or its held slot)
    kCollisionObstacle, // a UAV touched an obstacle
    kCollisionUav,      // two UAVs touched
    kNarrowEnter,       // a UAV entered a narrow passage
    kNarrowExit,
    kFailure,           // a UAV failed (faults.uav_failures)
    kRepair,            // a follower re-attached to another leader, or was promoted (other = new leader)
    kGoalUnreachable,   // a UAV's planning map proved its goal unreachable (docs/algorithm.md §12)
  };
  // the types' names in events.jsonl, in the enum's order
  static constexpr std::array<const char*, 11> kTypeNames = {
      "mode",         "waypoint",    "team_goal", "goal_reached", "collision_obstacle", "collision_uav",
      "narrow_enter", "narrow_exit", "failure",   "repair",       "goal_unreachable"};
  static_assert(static_cast<std::size_t>(Type::kGoalUnreachable) + 1 == kTypeNames.size(), "a name for every type");
  // 16 bytes: a swarm-wide mode change is one event per UAV
  std::int32_t step = 0;    // the step whose time() it happened at
  std::int32_t uav = 0;
  std::int32_t other = -1;  // the other UAV of a collision, the new leader of a repair
  Type type = Type::kMode;
  core::Mode mode = core::Mode::kCruise;
  // s, the time() of `step` in a flight of time step dt
  double Time(double dt) const { return static_cast<double>(step) * dt; }
};
static_assert(sizeof(Event) == 16, "an event is 16 bytes");
constexpr const char* EventTypeName(Event::Type type) { return Event::kTypeNames[static_cast<std::size_t>(type)]; }

// The field's swarm metrics (docs/metrics.md): one step's values, or their
// time averages over the flight, over the UAVs still flying.
struct SwarmFigures {
  double safety = 1.0;           // 1 - share of UAV pairs in contact (SwarmLab)
  double order = 1.0;            // mean heading alignment of each UAV with its neighbours', -1 .. 1
  double union_share = 1.0;      // (N - components) / (N - 1) of the neighbour graph
  double connectivity = 0.0;     // λ2 of the neighbour graph's Laplacian / N
  double obstacle_safety = 1.0;  // 1 - share of (UAV, obstacle box) pairs in contact
  double phi_vel = 0.0;          // m/s, mean speed (Vásárhelyi)
  double phi_corr = 0.0;         // mean v̂_i · v̂_j over neighbour pairs
  double phi_coll = 0.0;         // share of UAV pairs in contact
  double phi_wall = 0.0;         // m, mean distance outside the arena
  double phi_disc = 0.0;         // UAVs without a neighbour
  double phi_cluster = 0.0;      // UAVs in the smallest cluster (component)
  double fitness = 0.0;          // the product of Vásárhelyi's F terms, 0 .. 1
};

struct Metrics {
  bool success = false;
  std::int32_t uav_count = 0;
  std::int64_t steps = 0;
  double sim_time_s = 0.0;
  std::optional<double> time_to_goal_s;
  std::optional<double> completion_time_s;
  std::int64_t collisions_uav_obstacle = 0;
  std::int64_t collisions_uav_uav = 0;
  std::optional<double> min_separation_m;  // exact below World::uav_cell_m
  double min_clearance_m = 0.0;            // centre to nearest obstacle or arena face
  double path_length_mean_m = 0.0;
  double path_length_max_m = 0.0;
  double formation_error_rms_m = 0.0;
  double formation_error_max_m = 0.0;
  std::int64_t messages_sent = 0;
  std::int64_t messages_delivered = 0;
  std::int64_t message_bytes = 0;
  double follower_wait_mean_s = 0.0;
  double follower_wait_max_s = 0.0;
  std::optional<double> passage_flow_uavs_per_s;  // UAVs per second through narrow passages
  std::int32_t passage_uavs = 0;                  // UAVs that flew through one
  std::uint64_t nan_readings = 0;      // NaN readings the controllers ignored
  std::int32_t goals_reached = 0;
  std::int32_t uav_failures = 0;        // UAVs that failed in flight
  std::int32_t repairs = 0;             // re-attachments and promotions after failures
  std::int64_t readings_dropped = 0;    // sensor readings lost to faults.sensor_dropout
  bool planning_memory = false;         // planner.memory_kib > 0: metrics.json lists `unreachable`
  std::vector<std::int32_t> unreachable;  // UAVs whose planning map proved their goal unreachable, by id
  std::optional<SwarmFigures> swarm;      // time averages (absent only with the swarm metrics off)
};

// Per-step values of the swarm as a whole (timeseries.csv, report charts).
struct StepSummary {
  double t = 0.0;
  std::optional<double> min_separation_m;
  double formation_error_rms_m = 0.0;
  double formation_error_max_m = 0.0;
  std::int64_t messages_sent = 0;  // this step
  std::optional<SwarmFigures> swarm;  // this step's (absent only with the swarm metrics off)
};

// Time spent in each part of Simulation::Step, in seconds summed over the
// threads (with one thread: wall time). `index` is the UAV grid rebuilt every
// step, `metrics` everything Observe does besides it and the swarm metrics,
// `swarm` those (docs/metrics.md).
struct PhaseSeconds {
  double index = 0.0;
  double sense = 0.0;
  double control = 0.0;
  double radio = 0.0;
  double integrate = 0.0;
  double metrics = 0.0;
  double swarm = 0.0;
  double total() const { return index + sense + control + radio + integrate + metrics + swarm; }
};

class Simulation {
 public:
  // threads: 0 = every hardware thread. Outputs are identical for any count.
  // controller: null = the one swarm.algorithm names (MakeSwarmController).
  Simulation(const World& world, int threads, std::unique_ptr<SwarmController> controller = nullptr);
  ~Simulation();

  // One step, as its stages (src/sim/): failures start, then per block of
  // UAVs sensing (sensing.hpp) -> the controllers -> radio outbox -> integrate,
  // the radio broadcast (radio.hpp), and at the new positions the UAV grid and
  // pair sweep (uav_grid.hpp) and the observer (observer.hpp).
  void Step();
  // The swarm metrics (docs/metrics.md) are on by default; off, metrics()
  // and last_summary() carry none. Only for measuring their cost (`triflock
  // bench --swarm-metrics`): call before the first Step. The flight is the same.
  void set_swarm_metrics(bool on);
  // Fails UAV `uav` at the next step as faults.uav_failures would: it comes
  // down and stays (the Python module's fail, docs/python.md). A UAV that has
  // failed already stays as it is. Throws std::out_of_range for a bad id.
  void Fail(std::int32_t uav);
  // Keeps the positions and the velocities over the last step in one count x 3
  // block each (x, y, z a row) at a fixed address, written at the end of every
  // step: what the Python module's arrays view (docs/python.md). The per-UAV
  // arrays below are double-buffered and swap every step, so no view of them
  // stays current. Off by default (the step writes nothing more); the flight is
  // the same either way.
  void set_kinematics_record(bool on);
  const double* recorded_positions() const;   // m, count x 3; null unless recording
  const double* recorded_velocities() const;  // m/s, count x 3 (0 before the first step); null unless recording
  // every UAV reached its goal, or the time is up
  bool Finished() const { return finished_; }
  bool MissionAccomplished() const;

  const World& world() const { return world_; }
  std::int64_t step() const { return step_; }
  double time() const { return static_cast<double>(step_) * world_.def.sim.dt; }
  int threads() const;

  // hot per-UAV state, structure of arrays (count entries each)
  const std::vector<double>& x() const;
  const std::vector<double>& y() const;
  const std::vector<double>& z() const;
  const std::vector<core::Mode>& modes() const;
  const std::vector<std::uint8_t>& sensor_bits() const;  // bit d: sensor d active
  const std::vector<std::uint8_t>& following() const;    // 1 while in formation
  // the UAV each one's controller follows now (-1: it leads its team); in
  // formation while following()
  const std::vector<std::int32_t>& leaders() const;

  const StepSummary& last_summary() const;
  // events of the last step (cleared by the next one)
  const std::vector<Event>& events() const;
  Metrics metrics() const;
  // UAV `uav`'s planning map (docs/algorithm.md §12), null when it has none
  const core::PlanMap* plan_map(std::int32_t uav) const { return controller_->PlanMapOf(uav); }
  // time spent so far in each phase of Step
  const PhaseSeconds& phase_seconds() const { return phase_total_; }

 private:
  struct Stages;  // the stages and the data they share (simulation.cpp)
  void StartFailures();
  void SenseThinkIntegrate();
  void RecordKinematics(bool stepped);

  const World& world_;
  std::unique_ptr<SwarmController> controller_;
  std::unique_ptr<Stages> stages_;
  std::int64_t step_ = 0;
  bool finished_ = false;
  PhaseSeconds phase_total_;
};

}  // namespace triflock::sim
