// The STM32F405 smoke firmware: flies the smoke flight of smoke_checks.cpp on the target and
// reports through semihosting: "smoke: ok" and exit status 0, or the failed check and status 1
// (tools/firmware.sh runs it under qemu-system-arm -M netduinoplus2).
#include <cstdint>

#include "semihosting.hpp"
#include "smoke_checks.hpp"
#include "triflock/core/controller.hpp"

extern "C" std::uint32_t _ebss;   // stm32f405.ld: the end of .bss
extern "C" std::uint32_t _estack;  // the top of RAM, where the stack starts

namespace {

constexpr std::uint32_t kPaint = 0xA5A5A5A5u;

// Paints the free RAM between .bss and the stack pointer (less a margin for this frame) so that
// StackUsed can find the deepest the stack reached.
__attribute__((noinline)) void PaintStack() {
  std::uint32_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = &_ebss; reinterpret_cast<std::uintptr_t>(p) < sp - 64; ++p) *p = kPaint;
}

std::uint32_t StackUsed() {
  const std::uint32_t* p = &_ebss;
  while (p < &_estack && *p == kPaint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&_estack) - reinterpret_cast<std::uintptr_t>(p));
}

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
