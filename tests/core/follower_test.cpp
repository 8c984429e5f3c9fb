// Followers (docs/algorithm.md §5): slot goals from the leader's messages, waiting
// at the slot, boosting to catch up, and altitude layers in narrow passages.
#include <gtest/gtest.h>

#include <cmath>

#include "controller_harness.hpp"
#include "triflock/core/controller.hpp"
#include "triflock/core/formation.hpp"

namespace triflock::core {
namespace {

using testing::DirName;
using testing::PositionMessage;
using testing::Readings;
using testing::Uav;

const Vec3 kLeftSlot = ToCore(SlotOffset(Side::kLeft, 1.0, kPiD / 6));

// A follower of UAV 0 standing on its slot behind a leader at (0, 0, 1).
Uav FollowerAtSlot(ControllerParams p = {}) {
  const Vec3 leader{0, 0, 1};
  Uav f = Uav::Follower(1, 0, leader + kLeftSlot, kLeftSlot, p);
  const ControllerOutput first = f.Tick({}, {PositionMessage(0, 0, leader)});
  EXPECT_FALSE(f.LastMove(first).has_value());
  return f;
}

TEST(Follower, WithoutAnyMessageItWaits) {
  Uav f = Uav::Follower(1, 0, kLeftSlot, kLeftSlot);
  for (int i = 0; i < 5; ++i) {
    const ControllerOutput out = f.Tick();
    EXPECT_EQ(out.mode, Mode::kWait);
    EXPECT_FALSE(f.LastMove(out).has_value());
  }
}

TEST(Follower, AtItsSlotWithNoNewMessageItHovers) {
  Uav f = FollowerAtSlot();
  const Vec3 at = f.state().target;
  for (int i = 0; i < 10; ++i) {
    const ControllerOutput out = f.Tick();
    EXPECT_EQ(out.mode, Mode::kWait) << "tick " << i;
    EXPECT_EQ(out.target, at);
    EXPECT_DOUBLE_EQ(out.speed_mps, f.params().speed_mps);
  }
}

TEST(Follower, SlotMovedBeyondToleranceBoosts) {
  Uav f = FollowerAtSlot();
  const double tol = f.params().slot_tolerance_m;
  // the leader's new position moves the slot 1 m ahead (> tolerance)
  const ControllerOutput out = f.Tick({}, {PositionMessage(0, 1, {1, 0, 1})});
  EXPECT_EQ(f.LastMove(out), Dir::kFront) << DirName(f.LastMove(out));
  EXPECT_EQ(out.mode, Mode::kBoost);
  EXPECT_DOUBLE_EQ(out.speed_mps, f.params().speed_mps * f.params().boost);
  ASSERT_GT(1.0, tol);
  // it boosts while farther than the tolerance from the slot, then flies normally
  bool slowed = false;
  for (int i = 0; i < 30; ++i) {
    const Vec3 at = f.state().target;
    const Vec3 slot = Vec3{1, 0, 1} + kLeftSlot;
    const Vec3 e = slot - at;
    const ControllerOutput next = f.Tick();
    if (!f.LastMove(next)) break;
    if (Dot(e, e) > tol * tol) {
      EXPECT_EQ(next.mode, Mode::kBoost) << "tick " << i;
      EXPECT_DOUBLE_EQ(next.speed_mps, f.params().speed_mps * f.params().boost);
    } else {
      slowed = true;
      EXPECT_EQ(next.mode, Mode::kCruise) << "tick " << i;
      EXPECT_DOUBLE_EQ(next.speed_mps, f.params().speed_mps);
    }
  }
  EXPECT_TRUE(slowed);
  // at the new slot it waits again
  const ControllerOutput wait = f.Tick();
  EXPECT_EQ(wait.mode, Mode::kWait);
  const Vec3 e = (Vec3{1, 0, 1} + kLeftSlot) - f.state().target;
  EXPECT_LE(std::sqrt(Dot(e, e)), f.params().accuracy_m + 1e-5);
}

TEST(Follower, SlotMovedWithinToleranceFliesAtNormalSpeed) {
  Uav f = FollowerAtSlot();
  const ControllerOutput out = f.Tick({}, {PositionMessage(0, 1, {0.2, 0, 1})});
  EXPECT_EQ(f.LastMove(out), Dir::kFront) << DirName(f.LastMove(out));
  EXPECT_EQ(out.mode, Mode::kCruise);
  EXPECT_DOUBLE_EQ(out.speed_mps, f.params().speed_mps);
}

TEST(Follower, BoostFactorScalesTheSpeed) {
  ControllerParams p;
  p.speed_mps = 0.8;
  p.boost = 1.5;
  Uav f = FollowerAtSlot(p);
  const ControllerOutput out = f.Tick({}, {PositionMessage(0, 1, {0, 2, 1})});
  EXPECT_EQ(f.LastMove(out), Dir::kLeft);
  EXPECT_EQ(out.mode, Mode::kBoost);
  EXPECT_FLOAT_EQ(out.speed_mps, 0.8f * 1.5f);
}

TEST(Follower, AvoidsObstaclesOnTheWayToItsSlot) {
  Uav f = FollowerAtSlot();
  const ControllerOutput out = f.Tick(Readings({Dir::kFront}, 0.3), {PositionMessage(0, 1, {3, 0, 1})});
  EXPECT_EQ(out.mode, Mode::kAvoidEasy);
  EXPECT_NE(f.LastMove(out), Dir::kFront);
}

// --- out of radio range -----------------------------------------------------------

// UAV 3 follows UAV 1, which follows the team leader 0 (the lattice's left
// edge). UAV 1 is heard once, moving UAV 3's slot 3 m ahead, then falls silent,
// and UAV 0 is never heard: out of radio range rather than failed
// (docs/algorithm.md §6). UAV 3 moves up the plan to UAV 0 and, with planning
// memory, goes on to the slot it had, the new leader placed where the plan puts
// it from the old one; memoryless, it hovers where the link was lost.
struct OutOfRange {
  FormationLink links[4] = {{-1, Side::kLeft}, {0, Side::kLeft}, {0, Side::kRight}, {1, Side::kLeft}};
  Vec3 slots[4] = {{0, 0, 0}, kLeftSlot, ToCore(SlotOffset(Side::kRight, 1.0, kPiD / 6)), kLeftSlot + kLeftSlot};
  ControllerWorkspace workspace;
  Uav uav;
  explicit OutOfRange(bool memory) : uav(Uav::Follower(3, 1, Vec3{0, 0, 1} + kLeftSlot, kLeftSlot)) {
    ControllerParams& p = uav.params();
    p.links = links;
    p.team_slots = slots;
    p.count = 4;
    p.team_first = 0;
    if (memory) p.workspace = &workspace;
  }
  // hears UAV 1 once, then nothing: the link is lost after the timeout, and
  // the never-heard UAV 0 a timeout later
  void Fly(int decisions) {
    uav.Tick({}, {PositionMessage(1, 1, {3, 0, 1})}, 0.0f);
    for (int i = 1; i <= decisions; ++i) uav.Tick({}, {}, i <= 2 ? 3.5f * i : 7.0f + 0.02f * i);
  }
};

TEST(FollowerOutOfRange, WithPlanningMemoryItGoesOnToTheSlotItHad) {
  OutOfRange f(true);
  f.Fly(60);
  EXPECT_EQ(f.uav.state().leader, 0);  // moved up the plan
  EXPECT_EQ(f.uav.state().repairs, 1u);
  const Vec3 slot = Vec3{3, 0, 1} + kLeftSlot;
  const Vec3 at = f.uav.state().target;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(at[a], slot[a], f.uav.params().step_m) << a;
}

TEST(FollowerOutOfRange, MemorylessItHoversWhereTheLinkWasLost) {
  OutOfRange f(false);
  f.Fly(60);
  EXPECT_EQ(f.uav.state().leader, 0);
  const Vec3 start = Vec3{0, 0, 1} + kLeftSlot;
  const Vec3 at = f.uav.state().target;
  EXPECT_LT(Abs(at.x - start.x), 0.15);  // the one step it took before the link was lost
  EXPECT_EQ(f.uav.Tick({}, {}, 9.0f).mode, Mode::kWait);
}

// --- layers -------------------------------------------------------------------

// Flies a follower with layer offset `layer` through a passage (left and right
// both seen) of `inside` decisions, then `after` decisions of free space.
struct LayerRun {
  double max_dz = 0.0;        // highest / lowest altitude change inside
  bool saw_layered = false;
  bool in_narrow = false;
  double final_dz = 0.0;      // altitude change at the end, relative to the start
};

LayerRun FlyPassage(double layer, int inside, int after) {
  ControllerParams p;
  p.layer_offset_m = layer;
  Uav f = FollowerAtSlot(p);
  const double z0 = f.state().target.z;
  // the leader is far ahead: the follower keeps moving
  f.Tick({}, {PositionMessage(0, 1, {20, 0, 1})});
  LayerRun run;
  const SensorReadings passage = Readings({Dir::kLeft, Dir::kRight}, 0.45);
  for (int i = 0; i < inside; ++i) {
    const ControllerOutput out = f.Tick(passage);
    run.saw_layered = run.saw_layered || out.mode == Mode::kLayered;
    run.in_narrow = run.in_narrow || out.in_narrow;
    const double dz = f.state().target.z - z0;
    if (Abs(dz) > Abs(run.max_dz)) run.max_dz = dz;
    EXPECT_TRUE(f.LastMove(out).has_value()) << "stopped in the passage at " << i;
  }
  for (int i = 0; i < after; ++i) {
    const ControllerOutput out = f.Tick();
    EXPECT_FALSE(out.in_narrow);
  }
  run.final_dz = f.state().target.z - z0;
  return run;
}

TEST(FollowerLayers, NarrowPassageTakesTheLayerAndReturnsAfter) {
  for (double layer : {0.2, -0.2, 0.3}) {
    const LayerRun run = FlyPassage(layer, 20, 40);
    EXPECT_TRUE(run.in_narrow);
    EXPECT_TRUE(run.saw_layered) << "layer " << layer;
    EXPECT_NEAR(run.max_dz, layer, 1e-5) << "layer " << layer;
    EXPECT_NEAR(run.final_dz, 0.0, 1e-5) << "did not come back from layer " << layer;
  }
}

TEST(FollowerLayers, ZeroLayerKeepsItsAltitude) {
  const LayerRun run = FlyPassage(0.0, 20, 10);
  EXPECT_TRUE(run.in_narrow);
  EXPECT_FALSE(run.saw_layered);
  EXPECT_EQ(run.max_dz, 0.0);
  EXPECT_EQ(run.final_dz, 0.0);
}

TEST(FollowerLayers, OneSideSeenIsNoNarrowPassage) {
  ControllerParams p;
  p.layer_offset_m = 0.2;
  Uav f = FollowerAtSlot(p);
  const double z0 = f.state().target.z;
  f.Tick({}, {PositionMessage(0, 1, {20, 0, 1})});
  for (int i = 0; i < 10; ++i) {
    const ControllerOutput out = f.Tick(Readings({Dir::kLeft}, 0.45));
    EXPECT_FALSE(out.in_narrow);
    EXPECT_NE(out.mode, Mode::kLayered);
  }
  EXPECT_EQ(f.state().target.z, z0);
}

}  // namespace
}  // namespace triflock::core
