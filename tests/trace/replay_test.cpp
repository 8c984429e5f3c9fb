// The trace replayer on the host (docs/onboard.md, "Trace and replay"): the
// same code the STM32F405 runs under qemu (ports/stm32f405/replay.cpp).
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "triflock/scenario/scenario.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/swarm_controller.hpp"
#include "triflock/sim/trace_recorder.hpp"
#include "triflock/sim/world.hpp"
#include "triflock/trace/trace.hpp"

namespace {

using namespace triflock;

class MemorySink final : public sim::TraceSink {
 public:
  void Write(const std::uint8_t* bytes, std::size_t n) override { data.insert(data.end(), bytes, bytes + n); }
  std::vector<std::uint8_t> data;
};

struct Recorded {
  std::vector<std::uint8_t> trace;
  std::uint64_t ticks = 0;
  std::uint64_t decisions = 0;  // ticks that decided, counted by the simulator's side
};

Recorded Record(const std::string& scenario, const std::vector<std::string>& sets = {}) {
  scenario::LoadOptions options;
  options.overrides = sets;
  const sim::WorldDef def = scenario::LoadScenarioFile(std::string(TRIFLOCK_SOURCE_DIR) + "/" + scenario, options);
  const sim::World world = sim::BuildWorld(def);
  MemorySink sink;
  sim::TraceRecorder recorder(&sink);
  sim::Simulation simulation(world, 1, sim::MakeEpbhaSwarm(&recorder));
  while (!simulation.Finished()) simulation.Step();
  recorder.End();
  return {std::move(sink.data), recorder.ticks(), 0};
}

struct Cursor {
  const std::vector<std::uint8_t>* bytes;
  std::size_t at = 0;
};

trace::ReplayResult ReplayBytes(const std::vector<std::uint8_t>& bytes) {
  Cursor cursor{&bytes};
  trace::Source source;
  source.context = &cursor;
  source.read = [](void* context, std::uint8_t* buffer, std::size_t n) {
    auto* c = static_cast<Cursor*>(context);
    const std::size_t take = std::min(n, c->bytes->size() - c->at);
    std::memcpy(buffer, c->bytes->data() + c->at, take);
    c->at += take;
    return take;
  };
  std::vector<std::uint8_t> arena(4u << 20);
  return trace::Replay(source, arena.data(), arena.size(), {});
}

// offset of the first tick record's output in a trace of a memoryless flight
// with no messages at the first tick: header, per UAV its records, then the tick
std::size_t FirstOutputOffset(const std::vector<std::uint8_t>& bytes) {
  // find the first tick: the replayer's own sizes, as it reads them
  core::ControllerParams p;
  core::ControllerState s;
  core::ControllerInput in;
  const std::size_t params = trace::SizeOf([&](trace::Sizer& v) { trace::VisitParams(v, p); });
  const std::size_t state = trace::SizeOf([&](trace::Sizer& v) { trace::VisitState(v, s); });
  const std::size_t input = trace::SizeOf([&](trace::Sizer& v) { trace::VisitInput(v, in); });
  const std::size_t vec3 = 3 * sizeof(core::Real), link = 5;
  std::size_t at = 20;
  const auto count = trace::DecodeField<std::uint32_t>(bytes.data() + 12);
  for (std::uint32_t i = 0; i < count; ++i) {
    core::ControllerParams q;
    trace::Decoder d{bytes.data() + at};
    trace::VisitParams(d, q);
    at += params;
    if (bytes[at++]) at += vec3 * static_cast<std::size_t>(q.waypoint_count);
    if (bytes[at++]) at += link * static_cast<std::size_t>(q.count);
    if (bytes[at++]) at += vec3 * static_cast<std::size_t>(q.count);
    at += state;
  }
  EXPECT_EQ(bytes[at], trace::kTagTick);
  at += 1 + 4 + 1;  // tag, uav, flags
  const auto inbox = trace::DecodeField<std::int32_t>(bytes.data() + at + input - 8);
  const auto beacons = trace::DecodeField<std::int32_t>(bytes.data() + at + input - 4);
  EXPECT_EQ(inbox, 0);
  EXPECT_EQ(beacons, 0);
  return at + input;
}

TEST(Trace, ThePaperFlightReplaysBitForBit) {
  const Recorded r = Record("scenarios/paper-five-uavs.yaml");
  const trace::ReplayResult result = ReplayBytes(r.trace);
  ASSERT_EQ(result.status, trace::ReplayStatus::kIdentical) << (result.field ? result.field : "");
  EXPECT_EQ(result.uavs, 5u);
  EXPECT_EQ(result.tick, r.ticks);
  EXPECT_GT(result.decisions, 1000u);
}

TEST(Trace, AFlightWithPlanningMapsReplaysBitForBit) {
  // double-cup: the leader's planning map is handed over and searched
  const Recorded r = Record("scenarios/double-cup.yaml");
  const trace::ReplayResult result = ReplayBytes(r.trace);
  ASSERT_EQ(result.status, trace::ReplayStatus::kIdentical) << (result.field ? result.field : "");
  EXPECT_EQ(result.tick, r.ticks);
  EXPECT_GE(result.maps, 1u);
}

TEST(Trace, ARecordedOutputThatDiffersIsNamedWithItsUavAndTick) {
  const Recorded r = Record("scenarios/free-space.yaml", {"planner.memory_kib=0"});
  std::vector<std::uint8_t> bad = r.trace;
  const std::size_t output = FirstOutputOffset(bad);
  bad[output + sizeof(core::Real) - 1] ^= 0x01;  // the last byte of output.target.x: its sign
  const trace::ReplayResult result = ReplayBytes(bad);
  ASSERT_EQ(result.status, trace::ReplayStatus::kMismatch);
  EXPECT_STREQ(result.field, "output.target");
  EXPECT_EQ(result.uav, 0u);
  EXPECT_EQ(result.tick, 0u);
  // the speed, the field after the target
  bad = r.trace;
  bad[output + 3 * sizeof(core::Real)] ^= 0x01;
  const trace::ReplayResult speed = ReplayBytes(bad);
  ASSERT_EQ(speed.status, trace::ReplayStatus::kMismatch);
  EXPECT_STREQ(speed.field, "output.speed_mps");
}

TEST(Trace, ARecordedStateThatDiffersIsNamed) {
  const Recorded r = Record("scenarios/free-space.yaml", {"planner.memory_kib=0"});
  std::vector<std::uint8_t> bad = r.trace;
  core::ControllerOutput o;
  const std::size_t output = FirstOutputOffset(bad);
  const std::size_t after = output + trace::SizeOf([&](trace::Sizer& v) { trace::VisitOutput(v, o); });
  ASSERT_EQ(bad[after], 1u);  // the first tick changes the state: it is recorded whole
  bad[after + 1] ^= 0x80;     // state.target.x's lowest byte
  const trace::ReplayResult result = ReplayBytes(bad);
  ASSERT_EQ(result.status, trace::ReplayStatus::kMismatch);
  EXPECT_STREQ(result.field, "state.target");
}

TEST(Trace, ACutOrForeignTraceIsRefused) {
  const Recorded r = Record("scenarios/free-space.yaml", {"planner.memory_kib=0"});
  std::vector<std::uint8_t> cut(r.trace.begin(), r.trace.begin() + static_cast<std::ptrdiff_t>(r.trace.size() / 2));
  EXPECT_EQ(ReplayBytes(cut).status, trace::ReplayStatus::kBadTrace);
  std::vector<std::uint8_t> foreign = r.trace;
  foreign[0] = 'X';
  const trace::ReplayResult f = ReplayBytes(foreign);
  EXPECT_EQ(f.status, trace::ReplayStatus::kBadTrace);
  EXPECT_STREQ(f.field, "magic");
  std::vector<std::uint8_t> later = r.trace;
  later[8] = static_cast<std::uint8_t>(trace::kVersion + 1);  // a later version
  EXPECT_STREQ(ReplayBytes(later).field, "version");
}

TEST(Trace, RecordingChangesNoFlight) {
  // the same flight with and without a recorder: the same trajectory hash
  const sim::WorldDef def =
      scenario::LoadScenarioFile(std::string(TRIFLOCK_SOURCE_DIR) + "/scenarios/double-cup.yaml", {});
  const sim::World world = sim::BuildWorld(def);
  MemorySink sink;
  sim::TraceRecorder recorder(&sink);
  sim::Simulation traced(world, 1, sim::MakeEpbhaSwarm(&recorder));
  sim::Simulation plain(world, 2);
  while (!traced.Finished()) traced.Step();
  while (!plain.Finished()) plain.Step();
  EXPECT_EQ(traced.step(), plain.step());
  EXPECT_EQ(traced.x(), plain.x());
  EXPECT_EQ(traced.y(), plain.y());
  EXPECT_EQ(traced.z(), plain.z());
  EXPECT_GT(recorder.ticks(), 0u);
}

}  // namespace
