// Stepping a swarm through its world in the fixed order
//   sense -> think -> act (radio) -> integrate -> metrics,
// with the mutable per-UAV data kept as structure of arrays. Metrics observe
// from outside: the controllers never see them.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "triflock/core/controller.hpp"
#include "triflock/sim/parallel.hpp"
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
  };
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
const char* EventTypeName(Event::Type type);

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
  std::uint64_t sensor_faults = 0;      // NaN readings the controllers ignored
  std::int32_t goals_reached = 0;
  std::int32_t uav_failures = 0;        // UAVs that failed in flight
  std::int32_t repairs = 0;             // re-attachments and promotions after failures
  std::int64_t readings_dropped = 0;    // sensor readings lost to faults.sensor_dropout
};

// Per-step values of the swarm as a whole (timeseries.csv, report charts).
struct StepSummary {
  double t = 0.0;
  std::optional<double> min_separation_m;
  double formation_error_rms_m = 0.0;
  double formation_error_max_m = 0.0;
  std::int64_t messages_sent = 0;  // this step
};

// Time spent in each part of Simulation::Step, in seconds summed over the
// threads (with one thread: wall time). `index` is the UAV grid rebuilt every
// step, `metrics` everything Observe does besides it.
struct PhaseSeconds {
  double index = 0.0;
  double sense = 0.0;
  double control = 0.0;
  double radio = 0.0;
  double integrate = 0.0;
  double metrics = 0.0;
  double total() const { return index + sense + control + radio + integrate + metrics; }
};

class Simulation {
 public:
  // threads: 0 = every hardware thread. Outputs are identical for any count.
  Simulation(const World& world, int threads, std::unique_ptr<SwarmController> controller = MakeEpbhaSwarm());
  ~Simulation();

  void Step();
  // every UAV reached its goal, or the time is up
  bool Finished() const { return finished_; }
  bool MissionAccomplished() const;

  const World& world() const { return world_; }
  std::int64_t step() const { return step_; }
  double time() const { return static_cast<double>(step_) * world_.def.sim.dt; }
  int threads() const { return pool_.size(); }

  // hot per-UAV state, structure of arrays (count entries each)
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }
  const std::vector<core::Mode>& modes() const { return mode_; }
  const std::vector<std::uint8_t>& sensor_bits() const { return sensor_bits_; }  // bit d: sensor d active
  const std::vector<std::uint8_t>& following() const { return following_; }    // 1 while in formation
  // the UAV each one's controller follows now (-1: it leads its team); in
  // formation while following()
  const std::vector<std::int32_t>& leaders() const { return leader_; }
  const std::vector<std::uint8_t>& failed() const { return failed_; }

  const StepSummary& last_summary() const { return summary_; }
  // events of the last step (cleared by the next one)
  const std::vector<Event>& events() const { return events_; }
  Metrics metrics() const;
  // time spent so far in each phase of Step
  const PhaseSeconds& phase_seconds() const { return phase_total_; }

 private:
  struct ThreadScratch;
  void StartFailures();
  void SenseThinkIntegrate();
  void Radio();
  void Observe();
  void SweepPairs();
  void PlanUavGrid();
  void BuildUavGrid();
  void SenseBlock(std::size_t begin, std::size_t end, core::ControllerInput* inputs, std::int64_t* dropped);
  template <class Fn>
  void ForNeighbours(std::size_t i, double radius, Fn&& fn) const;

  const World& world_;
  ThreadPool pool_;
  std::unique_ptr<SwarmController> controller_;
  std::int64_t step_ = 0;
  bool finished_ = false;

  // per UAV (structure of arrays); positions are double-buffered: the next
  // positions are written while every sensor still sees this step's
  std::vector<double> x_, y_, z_;
  std::vector<double> next_x_, next_y_, next_z_;
  std::vector<core::SensorReadings> held_;   // readings between samples (sensors.rate_hz > 0 only)
  std::vector<std::uint8_t> sensor_bits_;
  std::vector<core::Mode> mode_;
  std::vector<std::uint8_t> following_;
  std::vector<std::uint8_t> flags_;          // kFlag* bits of the last controller output
  std::vector<std::int32_t> leader_;         // the last output's leader (-1: leads its team)
  // the slot a follower holds relative to leader_: 0, 1 the plan's side offset
  // (World::slot_offset_of_side), kSlotFromPlan after a repair (World::SlotOffset);
  // found again only when the leader changes
  std::vector<std::uint8_t> slot_side_;
  std::vector<std::uint8_t> failed_;         // 1 once failed (faults.uav_failures): lands and stays
  std::vector<std::int32_t> failing_now_;    // UAVs failing at this step (their outputs are replaced)
  std::vector<double> landing_z_;            // m, where a failed UAV comes to rest (worlds with failures)
  std::size_t next_failure_ = 0;
  std::int32_t failed_count_ = 0;
  std::int32_t repairs_ = 0;
  std::int64_t readings_dropped_ = 0;
  std::vector<ThreadScratch> scratch_;       // one per thread

  // radio: this step's outgoing message of each UAV, and each UAV's mailbox
  // for the next latency_steps steps (slot = delivery step mod latency_steps):
  // a UAV listens to one leader, which sends at most once a step, so it
  // receives at most one message a step
  // (byte flags say which hold a message: the think and radio passes stream
  // them, not the 24-byte messages)
  std::vector<std::uint8_t> sending_;
  std::vector<core::Message> outbox_;
  std::vector<core::Message> mailbox_;       // latency_steps x count
  std::vector<std::uint8_t> mail_full_;      // latency_steps x count

  // UAV grid, rebuilt every step: dense over the swarm's bounding box, cells
  // sorted row-major
  Vec3 grid_origin_;
  double grid_inv_cell_[3] = {1.0, 1.0, 1.0};  // 0 for an axis that is not divided
  std::int32_t grid_dims_[3] = {1, 1, 1};
  std::int64_t grid_budget_ = 0;             // most cells
  std::size_t grid_cells_ = 0;               // cells now
  Vec3 swarm_lo_, swarm_hi_;                 // m, bounding box of the positions
  std::vector<std::int32_t> grid_start_;     // budget + 1 (cells + 1 used)
  std::vector<std::int32_t> grid_ids_;       // UAV ids by cell
  std::vector<std::uint32_t> grid_cell_;     // the cell of each UAV (the build's scratch)

  // what each UAV's sensors can see at the positions the metrics measured
  // last (the next step senses at the same positions): an arena face or a
  // box within range (kNear* bits, its own), another UAV within range (set by
  // whichever thread found the pair). Sensing skips what cannot be seen.
  std::vector<std::uint8_t> near_static_;
  std::vector<std::uint8_t> near_uav_;       // UAVs within sensing range (counted by the sweep, to kCloseSlots + 1 = more than are kept)
  std::vector<std::int32_t> close_ids_;      // kCloseSlots per UAV: the first of them

  // metrics accumulators
  std::vector<double> path_length_;
  std::vector<std::int32_t> wait_steps_;     // steps waited in formation (a step count: exact)
  std::vector<std::uint64_t> touching_pairs_;  // sorted i * count + j, i < j
  std::vector<std::uint64_t> touching_now_;    // this step's pairs (reused storage)
  // narrow passages: the first and last step any UAV was in one (-1: none
  // yet) and how many UAVs ever were (each counted once, Watch::seen)
  std::int64_t narrow_first_ = -1, narrow_last_ = -1;
  std::int32_t passage_uavs_ = 0;
  // what the metrics remember of each UAV between steps (one 8-byte record)
  struct Watch {
    std::int32_t mode_since = 0;             // step the current mode began
    core::Mode current = core::Mode::kWait;  // mode of the last step
    core::Mode reported = core::Mode::kWait; // last mode written as an event
    std::uint8_t seen = 0;                   // kSeen* bits: in a passage (now, ever), goal reached, touching an obstacle
  };
  std::vector<Watch> watch_;
  std::vector<double> formation_block_sq_;   // per fixed block of UAVs: sums independent of the threads
  std::optional<double> min_separation_;
  double min_clearance_ = 1e300;
  double formation_sq_sum_ = 0.0;
  std::int64_t formation_samples_ = 0;
  double formation_max_ = 0.0;
  std::int64_t collisions_obstacle_ = 0;
  std::int64_t collisions_uav_ = 0;
  std::int64_t messages_sent_ = 0;
  std::int64_t messages_delivered_ = 0;
  std::int64_t step_messages_ = 0;
  std::optional<double> time_to_goal_;
  std::optional<double> completion_time_;
  std::int32_t teams_at_goal_ = 0;
  std::vector<std::uint8_t> team_at_goal_;   // per team
  std::int32_t reached_count_ = 0;
  std::int32_t follower_count_ = 0;

  StepSummary summary_;
  std::vector<Event> events_;
  PhaseSeconds phase_total_;
};

// Counter-based uniform random number in [0, 1) from a seed and three ids:
// the same inputs give the same number on every thread and platform.
double UniformFromIds(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c);

}  // namespace triflock::sim
