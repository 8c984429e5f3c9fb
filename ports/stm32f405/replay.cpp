// The STM32F405 trace replayer (docs/onboard.md, "Trace and replay"): reads
// trace.bin (a `triflock run --trace` file, in qemu's working folder) through
// semihosting, replays every tick with the same core and the same replayer as
// the host (src/trace/replay.cpp), and reports the first field that differs
// (exit status 1) or "replay: identical" (0). Each ControllerStep is timed by
// TIM2: under qemu-system-arm -icount shift=0 it counts one a guest
// instruction (the cost of reading it, calibrated, is subtracted); a real
// board counts cycles of its timer clock.
#include <cstdint>

#include "semihosting.hpp"
#include "stack_paint.hpp"
#include "triflock/trace/trace.hpp"

namespace {

using namespace triflock;

// TIM2 (APB1): its counter free-running from 0 to 0xFFFFFFFF
volatile std::uint32_t& Reg(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }
constexpr std::uintptr_t kRccApb1Enr = 0x40023840u;
constexpr std::uintptr_t kTim2 = 0x40000000u;
constexpr std::uintptr_t kCr1 = 0x00u, kEgr = 0x14u, kCnt = 0x24u, kPsc = 0x28u, kArr = 0x2Cu;

void StartTimer() {
  Reg(kRccApb1Enr) |= 1u;  // TIM2EN
  Reg(kTim2 + kPsc) = 0;
  Reg(kTim2 + kArr) = 0xFFFFFFFFu;
  Reg(kTim2 + kEgr) = 1u;  // UG: load the prescaler
  Reg(kTim2 + kCr1) = 1u;  // CEN
}
inline std::uint32_t Now() { return Reg(kTim2 + kCnt); }

// decisions' instructions: buckets of 8 up to 32,768, the rest counted over
constexpr std::uint32_t kBucket = 8;
constexpr std::uint32_t kBuckets = 4096;
struct Costs {
  std::uint32_t overhead = 0;
  std::uint32_t start = 0;
  std::uint32_t histogram[kBuckets] = {};
  std::uint32_t over = 0;
  std::uint32_t decisions = 0;
  std::uint32_t worst = 0;       // a decision
  std::uint32_t worst_tick = 0;  // any tick
  std::uint64_t total = 0;
};
Costs g_costs;  // (the firmware's, not the core's: the core keeps no globals)

// the arena: every UAV's parameters, state, workspace and map
alignas(8) std::uint8_t g_arena[64 * 1024];

// the core's own stack: before each tick the window below the replayer's
// stack pointer is painted, after it the lowest word overwritten is found
// (the whole firmware's high-water mark, replayer included, is StackUsed)
constexpr std::uint32_t kCoreStackWindow = 4096;  // bytes, far more than the core needs
std::uint32_t g_call_sp = 0;
std::uint32_t g_core_stack = 0;  // the deepest a tick went below g_call_sp

void Before(void*) {
  std::uint32_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  g_call_sp = sp;
  // (volatile: a loop the compiler made a memset call would paint over that call's own frame)
  auto* p = reinterpret_cast<volatile std::uint32_t*>(sp - kCoreStackWindow);
  for (; reinterpret_cast<std::uintptr_t>(p) < sp; ++p) *p = port::kStackPaint;
  g_costs.start = Now();
}
void After(void*, std::uint32_t, bool decided) {
  const std::uint32_t end = Now();
  {
    const auto* p = reinterpret_cast<const volatile std::uint32_t*>(g_call_sp - kCoreStackWindow);
    while (reinterpret_cast<std::uintptr_t>(p) < g_call_sp && *p == port::kStackPaint) ++p;
    const auto used = static_cast<std::uint32_t>(g_call_sp - reinterpret_cast<std::uintptr_t>(p));
    if (used > g_core_stack) g_core_stack = used;
  }
  std::uint32_t n = end - g_costs.start;
  n = n > g_costs.overhead ? n - g_costs.overhead : 0;
  if (n > g_costs.worst_tick) g_costs.worst_tick = n;
  if (!decided) return;
  ++g_costs.decisions;
  g_costs.total += n;
  if (n > g_costs.worst) g_costs.worst = n;
  if (n / kBucket < kBuckets) {
    ++g_costs.histogram[n / kBucket];
  } else {
    ++g_costs.over;
  }
}

// the smallest count with at least `share` (per mille) of the decisions at or below it
std::uint32_t Quantile(std::uint32_t per_mille) {
  const std::uint64_t want = (std::uint64_t{g_costs.decisions} * per_mille + 999) / 1000;
  std::uint64_t seen = 0;
  for (std::uint32_t b = 0; b < kBuckets; ++b) {
    seen += g_costs.histogram[b];
    if (seen >= want && want > 0) return b * kBucket + kBucket / 2;
  }
  return g_costs.worst;
}

void Line(const char* name, unsigned long value) {
  port::Write("replay:   ");
  port::Write(name);
  port::Write(" ");
  port::WriteInt(static_cast<long>(value));
  port::Write("\n");
}

}  // namespace

int main() {
  using namespace triflock::port;
  const int handle = OpenForReading("trace.bin");
  if (handle < 0) {
    Write("replay: cannot open trace.bin\n");
    return 2;
  }
  StartTimer();
  {  // the cost of the two reads round an empty interval
    const std::uint32_t a = Now();
    const std::uint32_t b = Now();
    g_costs.overhead = b - a;
  }
  std::uint32_t loop_counts = 0;
  {  // the timer's rate: a loop of 2,000 instructions (subs, bne a turn)
    const std::uint32_t a = Now();
    std::uint32_t n = 1000;
    asm volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n) : : "cc");
    loop_counts = Now() - a - g_costs.overhead;
  }
  trace::Source source;
  source.read = [](void* context, std::uint8_t* buffer, std::size_t n) -> std::size_t {
    return Read(*static_cast<int*>(context), buffer, n);
  };
  int h = handle;
  source.context = &h;
  trace::ReplayHooks hooks;
  hooks.before = Before;
  hooks.after = After;
  PaintStack();
  const trace::ReplayResult r = trace::Replay(source, g_arena, sizeof g_arena, hooks);
  // (Before repaints the window under the call: the deepest of the whole run is the deeper of
  // what is left overwritten now and the core's deepest below the call)
  const std::uint32_t at_call =
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&_estack) - g_call_sp) + g_core_stack;
  const std::uint32_t left = StackUsed();
  const std::uint32_t stack = left > at_call ? left : at_call;
  Line("UAVs", r.uavs);
  Line("planning maps", r.maps);
  Line("ticks", static_cast<unsigned long>(r.tick));
  Line("decisions", g_costs.decisions);
  Line("instructions a decision, median", Quantile(500));
  Line("instructions a decision, p99", Quantile(990));
  Line("instructions a decision, worst", g_costs.worst);
  Line("instructions a decision, mean", g_costs.decisions ? static_cast<unsigned long>(g_costs.total / g_costs.decisions) : 0);
  Line("instructions a tick, worst", g_costs.worst_tick);
  Line("instructions, all decisions", static_cast<unsigned long>(g_costs.total));
  // every bucket that holds a decision (its first count, then how many; "over" for
  // those past the last), for figures over several traces (tools/firmware.sh)
  Write("replay:   histogram of 8-instruction buckets");
  for (std::uint32_t b = 0; b < kBuckets; ++b) {
    if (g_costs.histogram[b] == 0) continue;
    Write(" ");
    WriteInt(static_cast<long>(b * kBucket));
    Write(":");
    WriteInt(static_cast<long>(g_costs.histogram[b]));
  }
  if (g_costs.over > 0) {
    Write(" over:");
    WriteInt(static_cast<long>(g_costs.over));
  }
  Write("\n");
  Line("timer read overhead", g_costs.overhead);
  Line("timer counts for 2000 instructions", loop_counts);
  Line("stack used (bytes)", stack);
  Line("stack used by the core (bytes)", g_core_stack);
  Line("sizeof(ControllerState)", sizeof(core::ControllerState));
  switch (r.status) {
    case trace::ReplayStatus::kIdentical: Write("replay: identical\n"); return 0;
    case trace::ReplayStatus::kMismatch:
      Write("replay: MISMATCH: UAV ");
      WriteInt(static_cast<long>(r.uav));
      Write(", tick ");
      WriteInt(static_cast<long>(r.tick));
      Write(" (its decision ");
      WriteInt(static_cast<long>(r.decision));
      Write("), field ");
      Write(r.field ? r.field : "?");
      Write("\n");
      return 1;
    case trace::ReplayStatus::kNoMemory: Write("replay: the trace needs more memory than the arena\n"); return 2;
    case trace::ReplayStatus::kBadTrace: break;
  }
  Write("replay: not a triflock trace: ");
  Write(r.field ? r.field : "?");
  Write("\n");
  return 2;
}
