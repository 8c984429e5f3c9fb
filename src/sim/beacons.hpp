// The optional position beacons of Simulation::Step (comms.beacon_hz,
// docs/algorithm.md §12): every UAV broadcasts where it is and where it flies
// to, once a beacon period (staggered by id); a UAV within kBeaconRangeM hears
// it and its radio keeps the last beacon of each neighbour, which the
// controller gets with its input (the nearest core::kMaxBeacons). Beacons sent
// during a step are heard from the next step on (double-buffered), so the
// result does not depend on the thread split.
//
// The baselines (docs/baselines.md) beacon every step to the neighbours within
// the world's beacon_range_m (the radio's range and the algorithm's), heard
// beacon_delay_steps later (the radio's latency), each receiver missing each
// beacon with probability beacon_loss (a counter-based draw); a controller
// gets the nearest beacon_capacity.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "parallel.hpp"
#include "swarm_state.hpp"
#include "triflock/core/controller.hpp"
#include "triflock/sim/world.hpp"
#include "uav_grid.hpp"

namespace triflock::sim {

// m: a beacon is a short low-power broadcast, heard within this distance
inline constexpr double kBeaconRangeM = 1.0;

class Beacons {
 public:
  Beacons(const World& world, int threads);
  bool enabled() const { return world_.beacon_period_steps > 0; }

  // the last beacons heard by UAV i at `step`, nearest first (at most core::kMaxBeacons), into
  // out; counts as delivered each beacon sent at the step before that it hears
  std::int32_t Heard(const SwarmState& state, const UavGrid& grid, std::int64_t step, std::size_t i,
                     core::Beacon* out, int thread);
  // UAV i's beacon, when it is due at `step`
  void Send(std::int64_t step, std::size_t i, core::Vec3d position, core::Vec3d target, int thread);
  // after step `step`: the beacons sent beacon_delay_steps - 1 steps before it are heard from the next one on
  void Publish(ThreadPool& pool, std::int64_t step);
  // the most beacons Heard writes
  std::int32_t capacity() const { return world_.beacon_capacity; }

  std::int64_t sent() const;
  std::int64_t delivered() const;

 private:
  struct Entry {
    core::Beacon beacon;
    std::int64_t step = -1;  // when it was sent (-1: never)
  };
  struct alignas(64) Counters {
    std::int64_t sent = 0;
    std::int64_t delivered = 0;
  };
  const World& world_;
  std::vector<Entry> heard_;  // the last beacon of each UAV, as heard this step
  std::vector<Entry> next_;   // with this step's beacons (beacon_delay_steps x count: the last steps')
  std::vector<std::uint8_t> sent_now_;
  std::vector<Counters> threads_;
};

}  // namespace triflock::sim
