// The sensing stage of Simulation::Step: each UAV's six cone sensors
// (geometry.hpp) against the arena, the boxes and the other UAVs, sampled at
// sensors.rate_hz and held in between, with the sensor faults of docs/
// scenario-format.md (faults.sensor_dropout, faults.sensor_noise).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarm_state.hpp"
#include "triflock/core/controller.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {

class UavGrid;

// UAVs within sensing range of a UAV kept by the pair sweep for the next
// sensing step; with more, that step asks the grid
constexpr int kCloseSlots = 1;
// SensingHints::near_static: an arena face or a box within sensing range
constexpr std::uint8_t kNearFace = 1;
constexpr std::uint8_t kNearBox = 2;

// The workspace the observer leaves for the next step's sensing: what each
// UAV's sensors can see at the positions the observer measured (the next step
// senses at the same positions). Written by Observer::Observe (near_static)
// and UavGrid::SweepPairs (near_uav, close_ids), read by Sensing::Block, which
// skips what cannot be seen. The first step senses everything.
struct SensingHints {
  explicit SensingHints(std::size_t count)
      : near_static(count, kNearFace | kNearBox), near_uav(count, kCloseSlots + 1), close_ids(count * kCloseSlots, 0) {}
  // an arena face or a box within range (kNear* bits)
  std::vector<std::uint8_t> near_static;
  // UAVs within sensing range, counted by the sweep to kCloseSlots + 1 (= more
  // than are kept; set by whichever thread found the pair); cleared by the
  // sensing that read it
  std::vector<std::uint8_t> near_uav;
  std::vector<std::int32_t> close_ids;  // kCloseSlots per UAV: the first of them
};

// The next of a UAV's close slots, counted up to kCloseSlots + 1 (= more than
// fit) by whichever thread finds a pair.
inline int Claim(std::uint8_t& count) {
  std::atomic_ref<std::uint8_t> c(count);
  std::uint8_t v = c.load(std::memory_order_relaxed);
  while (v <= kCloseSlots) {
    if (c.compare_exchange_weak(v, static_cast<std::uint8_t>(v + 1), std::memory_order_relaxed)) return v;
  }
  return kCloseSlots;
}
// Claim for a sweep on one thread: the same count, without the atomic.
inline int ClaimAlone(std::uint8_t& count) {
  if (count > kCloseSlots) return kCloseSlots;
  return count++;
}

class Sensing {
 public:
  Sensing(const World& world, int threads);

  // The readings of UAVs [begin, end) at step `step` into inputs[k].sensors
  // (k = i - begin): sensed at a sample step, else the held ones. Consumes
  // the block's hints.near_uav (the pair sweep finds them again).
  void Block(const SwarmState& state, const UavGrid& grid, SensingHints& hints, std::int64_t step, std::size_t begin,
             std::size_t end, core::ControllerInput* inputs, int thread);

  // bit d: sensor d active, per UAV (of the last sample)
  const std::vector<std::uint8_t>& bits() const { return bits_; }
  // readings lost to faults.sensor_dropout so far
  std::int64_t readings_dropped() const;

 private:
  void Sense(const SwarmState& state, const UavGrid& grid, const SensingHints& hints, std::int64_t step,
             std::size_t begin, std::size_t end, core::ControllerInput* inputs, std::int64_t* dropped);

  const World& world_;
  std::vector<core::SensorReadings> held_;  // readings between samples (sensors.rate_hz > 0 only)
  std::vector<std::uint8_t> bits_;
  struct alignas(64) PerThread {
    std::int64_t dropped = 0;  // readings lost to faults.sensor_dropout
  };
  std::vector<PerThread> threads_;
};

}  // namespace triflock::sim
