// The leader's trail (docs/algorithm.md §12): what a follower records of the
// positions its leader sends, and how it retraces them when its way is blocked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "controller_harness.hpp"

namespace triflock::core::testing {
namespace {

// a point given in the world's double precision, as the core holds it
Vec3 At(double x, double y, double z) { return ToCore(Vec3d{x, y, z}); }

Vec3 Point(const Trail& t, int k) {  // k = 0: the oldest held
  const std::int16_t* q = t.point[(t.head + kTrailPoints - t.count + k) % kTrailPoints];
  return {t.anchor[0] + q[0] * kTrailUnitM, t.anchor[1] + q[1] * kTrailUnitM, t.anchor[2] + q[2] * kTrailUnitM};
}

struct TrailFollower {
  ControllerWorkspace workspace;
  Uav uav;
  std::uint32_t sequence = 1;
  explicit TrailFollower(Vec3 start = {0, 0, 1}, Vec3 slot = {-0.5, 0.5, 0})
      : uav(Uav::Follower(1, 0, start, slot)) {
    uav.params().workspace = &workspace;
  }
  ControllerOutput Hear(Vec3 leader, const SensorReadings& sensors = {}) {
    return uav.Tick(sensors, {PositionMessage(0, sequence++, leader)});
  }
  const Trail& trail() const { return workspace.trail; }
};

TEST(Trail, RecordsTheLeadersPositionsHalfAMetreApart) {
  TrailFollower f({-5, 0, 1});
  for (int i = 0; i <= 30; ++i) f.Hear(At(0.1 * i, 0, 1));  // 3 m along x, a position every 0.1 m
  ASSERT_EQ(f.trail().count, 7);                         // 0, 0.5, ..., 3.0
  for (int k = 0; k < 7; ++k) {
    EXPECT_NEAR(Point(f.trail(), k).x, 0.5 * k, 1.0 / 64) << k;
    EXPECT_NEAR(Point(f.trail(), k).y, 0.0, 1.0 / 64);
  }
}

TEST(Trail, HeartbeatsWhileTheLeaderAvoidsAreOnTheTrailToo) {
  TrailFollower f({-5, 0, 1});
  f.Hear({0, 0, 1});
  Message alive = PositionMessage(0, f.sequence++, {0, 1, 1});
  alive.kind = MessageKind::kAlive;
  f.uav.Tick({}, {alive});
  ASSERT_EQ(f.trail().count, 2);
  EXPECT_NEAR(Point(f.trail(), 1).y, 1.0, 1.0 / 64);
}

TEST(Trail, ALeaderThatComesBackNearWhereItWasCutsTheLoop) {
  TrailFollower f({-5, 0, 1});
  // into a cup 2 m deep and out again beside the way in
  for (int i = 0; i <= 20; ++i) f.Hear(At(0.1 * i, 0, 1));
  for (int i = 0; i <= 20; ++i) f.Hear(At(2.0 - 0.1 * i, 0.2, 1));
  // what is left is the way to the cup's mouth and back out: no trip to the back
  Real deepest = 0;
  for (int k = 0; k < f.trail().count; ++k) deepest = std::max(deepest, Point(f.trail(), k).x);
  EXPECT_LE(f.trail().count, 3);
  EXPECT_LT(deepest, 0.6);
}

TEST(Trail, AFullRingForgetsTheOldestPositions) {
  TrailFollower f({-5, 0, 1});
  const int heard = kTrailPoints + 10;
  for (int i = 0; i < heard; ++i) f.Hear(At(0.5 * i, 0, 1));
  ASSERT_EQ(f.trail().count, kTrailPoints);
  EXPECT_NEAR(Point(f.trail(), 0).x, 0.5 * (heard - kTrailPoints), 1.0 / 64);
  EXPECT_NEAR(Point(f.trail(), kTrailPoints - 1).x, 0.5 * (heard - 1), 1.0 / 64);
}

TEST(Trail, MemorylessFollowersKeepNoTrail) {
  Uav f = Uav::Follower(1, 0, {0, 0, 1}, {-0.5, 0.5, 0});
  f.Tick({}, {PositionMessage(0, 1, {1, 0, 1})});
  EXPECT_EQ(f.params().workspace, nullptr);  // nothing to write: the paper's rules exactly
}

TEST(Trail, WithPlanningMemoryAHeartbeatMovesTheSlotToo) {
  // the paper's NULL: while its leader avoids, a follower holds its slot; with
  // the trail to keep the way, the heartbeat's position moves the slot on
  for (const bool memory : {false, true}) {
    TrailFollower f({-1, 0, 1}, {-0.5, 0.5, 0});
    if (!memory) f.uav.params().workspace = nullptr;
    f.Hear({0, 0, 1});
    for (int i = 0; i < 10; ++i) f.uav.Tick();  // at its slot (-0.5, 0.5, 1)
    Message alive = PositionMessage(0, f.sequence++, {0, 2, 1});
    alive.kind = MessageKind::kAlive;
    f.uav.Tick({}, {alive});
    for (int i = 0; i < 40; ++i) f.uav.Tick();
    const Vec3 at = f.uav.state().target;
    if (memory) {
      EXPECT_NEAR(at.y, 2.5, 0.06);
    } else {
      EXPECT_NEAR(at.y, 0.5, 0.06);
    }
  }
}

// The first move of a leader at (0, 0, 1) flying to `goal`, with (or without)
// the beacon of a neighbour hovering at `neighbour`.
std::optional<Dir> FirstMove(Vec3 goal, Vec3 neighbour, bool beacon) {
  ControllerParams p;
  p.separation_m = 0.4;
  Uav u = Uav::Leader({0, 0, 1}, {goal}, p);
  Beacon b;
  b.sender = 7;
  b.position = {static_cast<float>(neighbour.x), static_cast<float>(neighbour.y), static_cast<float>(neighbour.z)};
  b.target = b.position;
  ControllerInput in;
  in.position = u.state().target;
  if (beacon) {
    in.beacons = &b;
    in.beacon_count = 1;
  }
  ControllerOutput out;
  ControllerStep(u.params(), &u.mutable_state(), in, &out);
  return MoveDir({0, 0, 1}, out.target);
}

TEST(Beacons, AMoveTowardANeighboursWayIsBlocked) {
  // a neighbour hovering 0.3 m ahead, beside the front cone's view: with its
  // beacon the move toward it is blocked, without it is not
  EXPECT_NE(FirstMove({5, 0, 1}, {0.3, 0, 1}, true), Dir::kFront);
  EXPECT_EQ(FirstMove({5, 0, 1}, {0.3, 0, 1}, false), Dir::kFront);
}

TEST(Beacons, MovingAwayFromANeighbourTooCloseIsAllowed) {
  EXPECT_EQ(FirstMove({-5, 0, 1}, {0.2, 0, 1}, true), Dir::kBack);  // the goal is away from it
}

// A wall across x = 2 (its face at x 1.9) from y = -5 to y = 1.5 (mirrored in
// y when `mirror` is -1); the leader went along it, through the opening beyond
// y 1.5 and back behind it. A follower blocked by the wall on the way to its
// slot retraces that path.
SensorReadings WallReadings(Vec3 at, double mirror) {
  SensorReadings s;
  at.y *= mirror;
  const bool in_front = at.y < 1.5 && at.x < 1.9;
  if (in_front && 1.9 - at.x <= 0.5) s.range_m[static_cast<int>(Dir::kFront)] = 1.9 - at.x;
  const bool behind = at.y < 1.5 && at.x > 2.1;
  if (behind && at.x - 2.1 <= 0.5) s.range_m[static_cast<int>(Dir::kBack)] = at.x - 2.1;
  if (at.x > 1.9 && at.x < 2.1 && at.y >= 1.5 && at.y - 1.5 <= 0.5) {
    s.range_m[static_cast<int>(mirror > 0 ? Dir::kRight : Dir::kLeft)] = at.y - 1.5;  // the wall's end
  }
  return s;
}

// Flies the follower through the leader's messages and on, the wall sensed
// all the while; true when it gets behind the wall within `ticks` decisions.
bool PassesTheWall(double m, int ticks) {
  TrailFollower f(At(1.5, -0.4 * m, 1), At(0, -0.4 * m, 0));
  auto tick = [&](std::vector<Message> inbox) {
    const Vec3 at = f.uav.state().target;
    EXPECT_FALSE(at.x > 1.85 && at.x < 2.15 && at.y * m < 1.5) << "in the wall at " << at.x << ", " << at.y;
    f.uav.Tick(WallReadings(at, m), std::move(inbox));
    return f.uav.state().target.x > 2.5;
  };
  auto hear = [&](Vec3 leader) { return tick({PositionMessage(0, f.sequence++, leader)}); };
  bool passed = false;
  for (int i = 0; i <= 24; ++i) passed |= hear(At(1.5, 0.1 * i * m, 1));       // along the wall
  for (int i = 1; i <= 15; ++i) passed |= hear(At(1.5 + 0.1 * i, 2.4 * m, 1));  // through the opening
  for (int i = 1; i <= 24; ++i) passed |= hear(At(3.0, (2.4 - 0.1 * i) * m, 1));  // back behind the wall
  for (int i = 0; i < ticks && !passed; ++i) passed = tick({});
  return passed;
}

TEST(Trail, AFollowerBlockedByAWallRetracesTheLeadersWayRoundIt) {
  EXPECT_TRUE(PassesTheWall(1.0, 200));
  EXPECT_TRUE(PassesTheWall(-1.0, 200));
}

// A plate from z 1.5 to 1.6 over everything but an opening at x -1.3 .. -0.7,
// the level under it closed by a wall at x 4. The leader, under the plate at
// first, went back to the opening, up through it and on over the plate; its
// follower's slot then lies over the plate, ahead, and a greedy move along the
// underside lowers its cost. A slot over a plate seen overhead counts as
// blocked (docs/algorithm.md §12, "Retracing"): the follower retraces the
// trail up through the opening instead of flying on under the plate.
SensorReadings PlateReadings(Vec3 at) {
  SensorReadings s;
  const bool opening = at.x > -1.3 && at.x < -0.7;
  if (!opening && at.z < 1.5 && 1.5 - at.z <= 0.5) s.range_m[static_cast<int>(Dir::kTop)] = 1.5 - at.z;
  if (!opening && at.z > 1.6 && at.z - 1.6 <= 0.5) s.range_m[static_cast<int>(Dir::kBottom)] = at.z - 1.6;
  if (at.z < 1.5 && at.x < 3.9 && 3.9 - at.x <= 0.5) s.range_m[static_cast<int>(Dir::kFront)] = 3.9 - at.x;
  return s;
}

TEST(Trail, AFollowerUnderAPlateRetracesTheLeadersWayUpThroughTheOpening) {
  TrailFollower f(At(0.5, 0, 1.2), At(-0.5, 0, 0));
  bool over = false;
  double furthest_under = 0;  // x
  auto tick = [&](std::vector<Message> inbox) {
    const Vec3 at = f.uav.state().target;
    const bool opening = at.x > -1.3 && at.x < -0.7;
    EXPECT_FALSE(!opening && at.z > 1.4 && at.z < 1.7) << "in the plate at " << at.x << ", " << at.z;
    if (at.z < 1.5 && !over) furthest_under = std::max(furthest_under, static_cast<double>(at.x));
    f.uav.Tick(PlateReadings(at), std::move(inbox));
    over |= f.uav.state().target.z > 1.7;
  };
  auto hear = [&](Vec3 leader) { tick({PositionMessage(0, f.sequence++, leader)}); };
  // the leader flies three times as fast as the follower can, so the follower
  // is left more than a spacing behind its slot (within one, it keeps to the
  // slot rules)
  for (int i = 0; i <= 7; ++i) hear(At(1.0 - 0.3 * i, 0, 1.2));   // back under the plate
  for (int i = 1; i <= 3; ++i) hear(At(-1.0, 0, 1.2 + 0.3 * i));   // up through the opening
  for (int i = 1; i <= 24; ++i) hear(At(-1.0 + 0.3 * i, 0, 2.1));  // on over the plate
  for (int i = 0; i < 300 && !over; ++i) tick({});
  EXPECT_TRUE(over) << "still under the plate at " << f.uav.state().target.x;
  EXPECT_LT(furthest_under, 1.5);  // it did not fly on under the plate toward its slot
}

}  // namespace
}  // namespace triflock::core::testing
