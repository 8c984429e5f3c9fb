// The controller core is freestanding: a controller tick never touches the heap
// (STYLE: no heap in triflock::core), whatever it is doing.
#include <gtest/gtest.h>

#include <cmath>
#include <new>
#include <random>

#include "alloc_counter.hpp"
#include "triflock/core/controller.hpp"
#include "triflock/core/formation.hpp"

namespace triflock::core {
namespace {

using triflock::testing::AllocationCounter;

TEST(AllocationCounter, CountsHeapAllocations) {
  // the counter itself must be able to fail the tests below
  AllocationCounter counter;
  void* p = ::operator new(24);
  ::operator delete(p);
  EXPECT_EQ(counter.allocations(), 1);
  EXPECT_EQ(counter.bytes(), 24);
}

TEST(ControllerNoAllocation, StepNeverAllocates) {
  // inputs prepared up front: random readings (including NaN), messages
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> reading(0.05, 0.6);
  std::bernoulli_distribution active(0.3);
  constexpr int kTicks = 4000;
  static SensorReadings readings[kTicks];
  for (SensorReadings& s : readings) {
    for (Real& r : s.range_m) r = active(rng) ? reading(rng) : kNoReading;
    if (active(rng)) s.range_m[rng() % kDirCount] = std::nan("");
  }
  const Vec3 goals[2] = {{4, 1, 1.5}, {6, -1, 1}};
  ControllerParams leader;
  leader.waypoints = goals;
  leader.waypoint_count = 2;
  leader.relays = true;
  ControllerParams follower;
  follower.id = 1;
  follower.leader = 0;
  follower.relays = true;
  follower.layer_offset_m = 0.2;
  follower.slot_offset = ToCore(SlotOffset(Side::kLeft, 1.0, kPiD / 6));
  follower.has_individual_goal = true;
  follower.individual_goal = {5, 2, 0.5};
  ControllerState ls;
  ControllerState fs;
  ControllerInit(leader, {0, 0, 1}, &ls);
  ControllerInit(follower, follower.slot_offset + Vec3{0, 0, 1}, &fs);
  Message inbox[2];
  inbox[1].kind = MessageKind::kDissolve;
  ControllerOutput lo;
  ControllerOutput fo;

  AllocationCounter counter;
  for (int i = 0; i < kTicks; ++i) {
    ControllerInput in;
    in.time_s = 0.02 * i;
    in.sensors = readings[i];
    in.position = (i % 3 == 0) ? Vec3{ls.target.x - 0.01f, ls.target.y, ls.target.z} : ls.target;
    ControllerStep(leader, &ls, in, &lo);
    ControllerInput fin;
    fin.time_s = in.time_s;
    fin.sensors = readings[(i * 7) % kTicks];
    fin.position = fs.target;
    int n = 0;
    if (lo.send) inbox[n++] = lo.message;
    if (i == kTicks - 200) inbox[n++] = inbox[1];
    fin.inbox = inbox;
    fin.inbox_count = n;
    ControllerStep(follower, &fs, fin, &fo);
  }
  EXPECT_EQ(counter.allocations(), 0) << counter.bytes() << " bytes";
  EXPECT_GT(fs.nan_readings, 0u);
}

}  // namespace
}  // namespace triflock::core
