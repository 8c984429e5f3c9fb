// The per-UAV state of a flight that every stage of Simulation::Step reads,
// as structure of arrays (count entries each). The step writes it: the think
// pass (modes, flags, leaders, slots), the integrate pass (next positions,
// following) and the failures (failed, landing heights).
#pragma once

#include <cstdint>
#include <vector>

#include "triflock/core/controller.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {

// flags: what the last controller output said
constexpr std::uint8_t kFlagNarrow = 1;
constexpr std::uint8_t kFlagGoal = 2;
constexpr std::uint8_t kFlagDissolved = 4;
constexpr std::uint8_t kFlagRepaired = 8;
constexpr std::uint8_t kFlagUnreachable = 16;  // the planning map proved the goal unreachable
// slot_side: the slot of a follower is neither side's offset of the plan
constexpr std::uint8_t kSlotFromPlan = 2;
// failed: failed at an earlier step, or failing at this one
constexpr std::uint8_t kFailed = 1;
constexpr std::uint8_t kFailing = 2;

struct SwarmState {
  explicit SwarmState(const World& world);

  // positions are double-buffered: the next positions are written while every
  // sensor still sees this step's (between steps, the next-position buffers
  // hold the UAV grid's cell-order copy of the positions: UavGrid::Build)
  std::vector<double> x, y, z;
  std::vector<double> next_x, next_y, next_z;
  std::vector<core::Mode> mode;
  std::vector<std::uint8_t> following;  // 1 while in formation
  std::vector<std::uint8_t> flags;      // kFlag* bits of the last controller output
  std::vector<std::int32_t> leader;     // the last output's leader (-1: leads its team)
  // the slot a follower holds relative to leader: 0, 1 the plan's side offset
  // (World::slot_offset_of_side), kSlotFromPlan after a repair (World::SlotOffset);
  // found again only when the leader changes
  std::vector<std::uint8_t> slot_side;
  std::vector<std::uint8_t> failed;     // kFailed once failed (faults.uav_failures): lands and stays
  std::vector<double> landing_z;        // m, where a failed UAV comes to rest (worlds with failures)
  std::int32_t failed_count = 0;
  std::int32_t follower_count = 0;      // UAVs in formation at the start
};

}  // namespace triflock::sim
