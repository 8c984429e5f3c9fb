// The firmware smoke flight (ports/stm32f405/smoke_checks.cpp, docs/firmware.md) on the host: the
// checks tools/firmware.sh runs on the STM32F405 under qemu pass here too.
#include <gtest/gtest.h>

#include "smoke_checks.hpp"

namespace {

TEST(FirmwareSmoke, PassesOnTheHost) {
  const triflock::port::SmokeResult r = triflock::port::RunSmoke();
  EXPECT_EQ(r.failed, nullptr) << r.failed << " (tick " << r.failed_tick << ")";
  EXPECT_EQ(r.ticks, 900);
  EXPECT_GE(r.avoid_tick, r.obstacle_tick);
  EXPECT_GT(r.positions_free, 0);
  EXPECT_EQ(r.positions_avoiding, 0);
  EXPECT_GT(r.positions_after, 0);
}

}  // namespace
