// The STM32F405 smoke firmware: flies the smoke flight of smoke_checks.cpp on the target and
// reports through semihosting: "smoke: ok" and exit status 0, or the failed check and status 1
// (tools/firmware.sh runs it under qemu-system-arm -M netduinoplus2).
#include <cstdint>

#include "semihosting.hpp"
#include "stack_paint.hpp"
#include "smoke_checks.hpp"
#include "triflock/core/controller.hpp"

namespace {

void Line(const char* name, long value, const char* unit = "") {
  using namespace triflock::port;
  Write("smoke:   ");
  Write(name);
  Write(" ");
  WriteInt(value);
  Write(unit);
  Write("\n");
}

}  // namespace

int main() {
  using namespace triflock::port;
  Write("smoke: triflock core on a Cortex-M4F, a leader and a follower\n");
  PaintStack();
  const SmokeResult r = RunSmoke();
  const std::uint32_t stack = StackUsed();
  Line("ticks", r.ticks);
  Line("leader x start", r.leader_x_start_mm, " mm");
  Line("  at obstacle", r.leader_x_obstacle_mm, " mm");
  Line("  end", r.leader_x_end_mm, " mm");
  Line("follower x start", r.follower_x_start_mm, " mm");
  Line("  end", r.follower_x_end_mm, " mm");
  Line("front reading from tick", r.obstacle_tick);
  Line("leader avoiding from tick", r.avoid_tick);
  Line("leader cruising again from tick", r.cruise_again_tick);
  Line("position messages in free space", r.positions_free);
  Line("position messages while avoiding", r.positions_avoiding);
  Line("position messages after the obstacle", r.positions_after);
  Line("messages the follower heard", r.follower_heard);
  Line("sizeof(ControllerState)", static_cast<long>(sizeof(triflock::core::ControllerState)), " bytes");
  Line("stack used", static_cast<long>(stack), " bytes");
  Write("smoke:   digest of the outputs ");
  WriteHex(r.digest);
  Write("\n");
  if (r.failed != nullptr) {
    Write("smoke: FAILED: ");
    Write(r.failed);
    if (r.failed_tick >= 0) {
      Write(" (tick ");
      WriteInt(r.failed_tick);
      Write(")");
    }
    Write("\n");
    return 1;
  }
  Write("smoke: ok\n");
  return 0;
}
