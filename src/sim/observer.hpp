// The observer stage of Simulation::Step: the metrics, events and per-step
// summary (metrics.json, events.jsonl, timeseries.csv), measured from outside
// at the positions after each step; the controllers never see them. It also
// leaves the next step's SensingHints (what each UAV's sensors can see).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "parallel.hpp"
#include "sensing.hpp"
#include "swarm_metrics.hpp"
#include "swarm_state.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"
#include "uav_grid.hpp"

namespace triflock::sim {

class Observer {
 public:
  Observer(const World& world, int threads);

  // a new step: the last step's events are cleared
  void BeginStep() { events_.clear(); }
  // UAV i fails at step `step` (a failure event; a reached goal no longer counts)
  void Fail(std::int64_t step, std::size_t i);
  // Everything measured after step `step` (its positions: state.x, y, z, the
  // grid built and swept at them): contacts, clearance, formation error,
  // waiting, passages, goals, mode changes, and hints.near_static for the
  // next step's sensing. `messages` were sent during the step.
  void Observe(ThreadPool& pool, const SwarmState& state, const UavGrid& grid, SensingHints& hints, std::int64_t step,
               std::int64_t messages);

  // the swarm metrics (swarm_metrics.hpp), on unless turned off before the first step
  void set_swarm_metrics(bool on) { swarm_on_ = on; }
  double swarm_seconds() const { return swarm_.seconds(); }

  // the integrate pass adds each UAV's distance flown here
  std::vector<double>& path_length() { return path_length_; }

  const std::vector<Event>& events() const { return events_; }
  const StepSummary& summary() const { return summary_; }
  bool completed() const { return completion_time_.has_value(); }
  // every UAV is at its goal, failed, proved its goal unreachable or follows
  // a team leader that did: nothing more will happen (docs/algorithm.md §12)
  bool ended() const { return ended_; }
  // every surviving UAV at its goal, no collision
  bool MissionAccomplished(const SwarmState& state) const {
    return reached_count_ == world_.count - state.failed_count && collisions_obstacle_ == 0 && collisions_uav_ == 0;
  }
  // the observer's metrics (those of the radio, sensing and controllers
  // are Simulation::metrics's)
  void Fill(const SwarmState& state, Metrics& m) const;
  double seconds() const;

 private:
  // one thread's share of a step's results
  struct alignas(64) Thread {
    std::vector<Event> events;       // per-UAV events of this thread's UAVs, in id order
    std::vector<Event> team_events;
    std::int64_t collisions_obstacle = 0;
    std::int64_t box_contacts = 0;   // (UAV, box) pairs in contact, for the swarm metrics
    std::int64_t followers = 0;
    std::int32_t reached = 0;
    std::int32_t repairs = 0;
    std::vector<std::int32_t> unreachable;  // UAVs reporting an unreachable goal for the first time
    double min_clearance = 0.0;      // m, to the arena's faces
    double min_box_d2 = 0.0;         // m^2, to the boxes
    double formation_max2 = 0.0;     // m^2
    std::int32_t passage_uavs = 0;   // UAVs in a narrow passage for the first time
    bool narrow = false;             // a UAV is in a narrow passage
    double seconds = 0.0;            // since the start
  };
  void NewContacts(const UavGrid& grid, std::int32_t now);
  void ObserveBlock(const SwarmState& state, SensingHints& hints, std::size_t block, std::int64_t step, Thread& s,
                    std::vector<Event>& events);
  void Merge(const SwarmState& state, std::int64_t step, double min_sep2, bool parallel);
  bool NothingMoreHappens(const SwarmState& state) const;

  const World& world_;
  std::vector<double> path_length_;
  std::vector<std::int32_t> wait_steps_;       // steps waited in formation (a step count: exact)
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
  std::optional<double> time_to_goal_;
  std::optional<double> completion_time_;
  std::int32_t teams_at_goal_ = 0;
  std::vector<std::uint8_t> team_at_goal_;   // per team
  std::int32_t reached_count_ = 0;
  std::int32_t repairs_ = 0;
  std::vector<std::int32_t> unreachable_;     // in the order reported (ties by id)
  bool ended_ = false;
  std::vector<Thread> threads_;               // one per thread, merged in thread (= UAV id) order
  SwarmMetrics swarm_;
  bool swarm_on_ = true;
  StepSummary summary_;
  std::vector<Event> events_;
};

}  // namespace triflock::sim
