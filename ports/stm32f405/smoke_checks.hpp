// The firmware smoke flight (ports/stm32f405, docs/firmware.md): a team leader and one follower
// stepped by core::ControllerStep through free space and past a hand-fed obstacle reading, with
// concrete checks of what they do. Freestanding like the core (no heap, no I/O), so the same code
// runs on the STM32F405 (smoke.cpp, under qemu) and on the host (tests/core/firmware_smoke_test.cpp).
#pragma once

#include <cstdint>

namespace triflock::port {

struct SmokeResult {
  const char* failed = nullptr;     // the first check that failed; nullptr: every check passed
  std::int32_t failed_tick = -1;    // the tick it failed at (-1: a check of the whole flight)
  std::int32_t ticks = 0;           // ticks flown
  std::int32_t obstacle_tick = -1;  // the tick the front reading appeared
  std::int32_t avoid_tick = -1;     // the first tick the leader's mode was an avoid mode
  std::int32_t cruise_again_tick = -1;  // the first tick in cruise after the reading went away
  std::int32_t positions_free = 0;  // position messages the leader sent before the reading
  std::int32_t positions_avoiding = 0;  // ... while its mode was an avoid mode (must be 0)
  std::int32_t positions_after = 0; // ... after the reading went away
  std::int32_t follower_heard = 0;  // messages delivered to the follower
  // mm, the leader's commanded x at the start, when the reading appeared, at the end; the
  // follower's at the start and the end
  std::int32_t leader_x_start_mm = 0, leader_x_obstacle_mm = 0, leader_x_end_mm = 0;
  std::int32_t follower_x_start_mm = 0, follower_x_end_mm = 0;
  std::uint32_t digest = 0;         // FNV-1a over every tick's outputs (targets' bits, modes, sends)
};

// Flies the smoke flight and checks it.
SmokeResult RunSmoke();

}  // namespace triflock::port
