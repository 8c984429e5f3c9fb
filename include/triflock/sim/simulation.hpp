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
  double t = 0.0;   // s
  Type type = Type::kMode;
  std::int32_t uav = 0;
  std::int32_t other = -1;  // the other UAV of a collision
  core::Mode mode = core::Mode::kCruise;
};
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

class Simulation {
 public:
  // threads: 0 = every hardware thread. Outputs are identical for any count.
  Simulation(const World& world, int threads, std::unique_ptr<SwarmController> controller = MakeEpbhaSwarm());

  void Step();
  // every UAV reached its goal, or the time is up
  bool Finished() const { return finished_; }
  bool MissionAccomplished() const;

  const World& world() const { return world_; }
  std::int64_t step() const { return step_; }
  double time() const { return static_cast<double>(step_) * world_.def.sim.dt; }

  // hot per-UAV state, structure of arrays (count entries each)
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }
  const std::vector<core::Mode>& modes() const { return mode_; }
  const std::vector<std::uint8_t>& sensor_bits() const { return sensor_bits_; }  // bit d: sensor d active
  const std::vector<std::uint8_t>& following() const { return following_; }    // 1 while in formation
  const std::vector<std::int32_t>& leaders() const { return leader_; }         // followed UAV, -1 for none
  const std::vector<std::uint8_t>& failed() const { return failed_; }
  const std::vector<core::SensorReadings>& readings() const { return readings_; }

  const StepSummary& last_summary() const { return summary_; }
  // events of the last step (cleared by the next one)
  const std::vector<Event>& events() const { return events_; }
  Metrics metrics() const;

 private:
  void Sense();
  void Think();
  void Act();
  void Integrate();
  void Observe();
  void BuildUavGrid();
  template <class Fn>
  void ForNeighbours(std::size_t i, double radius, Fn&& fn) const;

  const World& world_;
  ThreadPool pool_;
  std::unique_ptr<SwarmController> controller_;
  std::int64_t step_ = 0;
  bool finished_ = false;

  // per UAV (structure of arrays)
  std::vector<double> x_, y_, z_;
  std::vector<core::SensorReadings> readings_;
  std::vector<std::uint8_t> sensor_bits_;
  std::vector<core::ControllerInput> inputs_;
  std::vector<core::ControllerOutput> outputs_;
  std::vector<core::Mode> mode_;
  std::vector<std::uint8_t> following_;
  std::vector<std::int32_t> leader_;         // current leader while following, else -1
  std::vector<std::uint8_t> failed_;
  std::vector<double> landing_z_;            // m, where a failed UAV comes to rest
  std::size_t next_failure_ = 0;
  std::vector<std::int32_t> listener_start_; // CSR of who listens to whom (count + 1)
  std::vector<std::int32_t> listener_ids_;
  std::int32_t failed_count_ = 0;
  std::int32_t repairs_ = 0;
  std::vector<std::uint32_t> dropped_;       // readings lost to dropout, per UAV

  // radio
  struct Pending {
    std::int64_t deliver_step;
    std::int32_t receiver;
    core::Message message;
  };
  static constexpr int kInboxCapacity = 4;
  std::vector<Pending> in_flight_;            // FIFO from in_flight_head_ (constant latency keeps it ordered)
  std::size_t in_flight_head_ = 0;
  std::vector<core::Message> inbox_;         // count x kInboxCapacity
  std::vector<std::uint8_t> inbox_count_;
  std::int64_t inbox_overflow_ = 0;

  // UAV hash grid, rebuilt every step
  std::vector<std::int32_t> grid_start_;     // table + 1
  std::vector<std::int32_t> grid_ids_;
  std::vector<std::uint32_t> grid_bucket_;   // per UAV
  std::uint32_t grid_mask_ = 0;

  // metrics accumulators
  std::vector<double> path_length_;
  std::vector<double> wait_time_;
  std::vector<std::uint8_t> touching_obstacle_;
  std::vector<std::uint64_t> touching_pairs_;  // sorted i * count + j, i < j
  std::vector<std::uint64_t> touching_now_;    // this step's pairs (reused storage)
  std::vector<double> narrow_first_, narrow_last_;
  std::vector<std::uint8_t> in_narrow_;
  std::vector<std::uint8_t> goal_reached_;
  std::vector<core::Mode> reported_mode_;    // last mode written as an event
  std::vector<core::Mode> current_mode_;
  std::vector<std::int64_t> mode_since_;     // step the current mode began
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
  bool team_dissolved_ = false;
  std::int32_t reached_count_ = 0;

  StepSummary summary_;
  std::vector<Event> events_;
};

// Counter-based uniform random number in [0, 1) from a seed and three ids:
// the same inputs give the same number on every thread and platform.
double UniformFromIds(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c);

}  // namespace triflock::sim
