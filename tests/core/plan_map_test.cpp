// The planning map (docs/algorithm.md §12), through ControllerStep: when a
// UAV asks for its words, that it stays inside them, and what its search
// proves. The sensors here are rays along the six axes against boxes and the
// arena's faces (the simulator's cones see more; these tests need no more).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "controller_harness.hpp"

namespace triflock::core::testing {
namespace {

struct Box {
  Vec3 lo, hi;
};

// The reading along d from p: the nearest box face or arena face within range.
SensorReadings Sense(Vec3 p, const std::vector<Box>& boxes, Vec3 arena_lo, Vec3 arena_hi, double range) {
  SensorReadings s;
  for (int d = 0; d < kDirCount; ++d) {
    const Dir dir = static_cast<Dir>(d);
    const int a = AxisOf(dir);
    const double sign = SignOf(dir);
    double best = sign > 0 ? arena_hi[a] - p[a] : p[a] - arena_lo[a];
    for (const Box& b : boxes) {
      bool across = true;
      for (int o = 0; o < 3; ++o) {
        if (o != a && (p[o] < b.lo[o] || p[o] > b.hi[o])) across = false;
      }
      if (!across) continue;
      const double dist = sign > 0 ? b.lo[a] - p[a] : p[a] - b.hi[a];
      if (dist >= 0.0) best = std::min(best, dist);
    }
    if (best <= range) s.range_m[d] = best;
  }
  return s;
}

bool Inside(Vec3 p, const Box& b) {
  return p.x > b.lo.x && p.x < b.hi.x && p.y > b.lo.y && p.y < b.hi.y && p.z > b.lo.z && p.z < b.hi.z;
}

// A leader flying to `goal` among `boxes` with planning memory, granted
// `words` of map when it asks; a guard of known words after them.
struct MappedLeader {
  static constexpr std::uint16_t kGuard = 0xA5C3;
  static constexpr std::uint32_t kGuardWords = 64;
  ControllerWorkspace workspace;
  PlanMap plan;
  std::vector<std::uint16_t> storage;
  std::uint32_t words;
  Uav uav;
  std::vector<Box> boxes;
  Vec3 arena_lo{-2, -4, 0}, arena_hi{10, 4, 3};
  int asked = 0;

  MappedLeader(Vec3 start, Vec3 goal, std::vector<Box> b, std::uint32_t map_words)
      : storage(map_words + kGuardWords, kGuard), words(map_words), uav(Uav::Leader(start, {goal})),
        boxes(std::move(b)) {
    uav.params().workspace = &workspace;
    uav.params().arena_min = arena_lo;
    uav.params().arena_max = arena_hi;
  }
  ControllerOutput Tick() {
    const ControllerOutput out = uav.Tick(Sense(uav.state().target, boxes, arena_lo, arena_hi, 0.5));
    if (out.wants_map) {
      ++asked;
      std::fill(storage.begin(), storage.begin() + words, std::uint16_t{0});
      plan.words = storage.data();
      plan.word_count = words;
      workspace.map.plan = &plan;
    }
    return out;
  }
  bool GuardIntact() const {
    return std::all_of(storage.begin() + words, storage.end(), [](std::uint16_t w) { return w == kGuard; });
  }
};

// A goal sealed in a box with 0.2 m walls.
std::vector<Box> SealedBox() {
  return {{{5.2, -0.8, 0.4}, {5.4, 0.8, 2.0}}, {{6.6, -0.8, 0.4}, {6.8, 0.8, 2.0}},
          {{5.2, -0.8, 0.4}, {6.8, -0.6, 2.0}}, {{5.2, 0.6, 0.4}, {6.8, 0.8, 2.0}},
          {{5.2, -0.8, 0.4}, {6.8, 0.8, 0.6}},  {{5.2, -0.8, 1.8}, {6.8, 0.8, 2.0}}};
}

TEST(PlanMap, AUavThatNeverStallsNeverAsksForItsMap) {
  MappedLeader leader({0, 0, 1.2}, {6, 0, 1.2}, {}, 4096);
  bool reached = false;
  for (int i = 0; i < 2000 && !reached; ++i) reached = leader.Tick().goal_reached;
  EXPECT_TRUE(reached);
  EXPECT_EQ(leader.asked, 0);
  EXPECT_EQ(leader.workspace.map.plan, nullptr);
}

TEST(PlanMap, ASealedGoalIsProvedUnreachableAndTheUavHovers) {
  MappedLeader leader({0, 0, 1.2}, {6, 0, 1.2}, SealedBox(), 4096);
  int unreachable_at = -1;
  for (int i = 0; i < 60000 && unreachable_at < 0; ++i) {
    if (leader.Tick().goal_unreachable) unreachable_at = i;
    for (const Box& b : leader.boxes) ASSERT_FALSE(Inside(leader.uav.state().target, b)) << "tick " << i;
  }
  ASSERT_GE(unreachable_at, 0) << "never proved";
  EXPECT_EQ(leader.asked, 1);  // asked once, kept what it was given
  EXPECT_TRUE(leader.GuardIntact());
  const Vec3 held = leader.uav.state().target;
  for (int i = 0; i < 200; ++i) {
    const ControllerOutput out = leader.Tick();
    EXPECT_TRUE(out.goal_unreachable);
    EXPECT_EQ(out.mode, Mode::kWait);
  }
  EXPECT_TRUE(leader.uav.state().target == held);  // hovers where it proved it
}

TEST(PlanMap, WithoutAWorkspaceNothingIsProved) {
  Uav uav = Uav::Leader({0, 0, 1.2}, {{6, 0, 1.2}});
  uav.params().arena_min = {-2, -4, 0};
  uav.params().arena_max = {10, 4, 3};
  const std::vector<Box> boxes = SealedBox();
  for (int i = 0; i < 20000; ++i) {
    const ControllerOutput out = uav.Tick(Sense(uav.state().target, boxes, {-2, -4, 0}, {10, 4, 3}, 0.5));
    ASSERT_FALSE(out.goal_unreachable);
    ASSERT_FALSE(out.wants_map);
  }
}

TEST(PlanMap, WordsTooFewForAnyGridLeaveTheReactiveRulesFlying) {
  MappedLeader leader({0, 0, 1.2}, {6, 0, 1.2}, SealedBox(), 48);
  for (int i = 0; i < 20000; ++i) ASSERT_FALSE(leader.Tick().goal_unreachable);
  EXPECT_EQ(leader.asked, 1);
  EXPECT_EQ(leader.plan.n[0], 0);  // no grid was laid
  EXPECT_TRUE(leader.GuardIntact());
}

TEST(PlanMap, AGridCoarserThanHalfAMetreProvesNothing) {
  // words for the arena in cells of 0.6 to 1 m only: a coarse cell can close
  // a gap of a metre, so a search that finds no way there proves nothing
  MappedLeader leader({0, 0, 1.2}, {6, 0, 1.2}, SealedBox(), 400);
  for (int i = 0; i < 40000; ++i) ASSERT_FALSE(leader.Tick().goal_unreachable) << "tick " << i;
  EXPECT_EQ(leader.asked, 1);
  EXPECT_GT(leader.plan.cell_m, 0.55f);  // a grid was laid, coarser than 0.5 m
  EXPECT_TRUE(leader.GuardIntact());
}

TEST(PlanMap, TheMapFindsTheWayOutOfADeadEndTheGoalLiesBeyond) {
  // a cup open toward the UAV, full height, with the goal behind its back:
  // whatever the reactive rules do first, the leader gets round it, inside
  // its words, without touching it
  const std::vector<Box> cup = {{{4.0, -1.5, 0}, {4.2, 1.5, 3}},    // the back, across
                                {{2.0, 1.3, 0}, {4.2, 1.5, 3}},     // left wing
                                {{2.0, -1.5, 0}, {4.2, -1.3, 3}}};  // right wing
  MappedLeader leader({0, 0, 1.2}, {7, 0, 1.2}, cup, 4096);
  bool reached = false;
  for (int i = 0; i < 60000 && !reached; ++i) {
    reached = leader.Tick().goal_reached;
    for (const Box& b : leader.boxes) ASSERT_FALSE(Inside(leader.uav.state().target, b)) << "tick " << i;
  }
  EXPECT_TRUE(reached);
  EXPECT_EQ(leader.asked, 1);  // the reactive rules stalled in the cup
  EXPECT_TRUE(leader.GuardIntact());
}

// A ceiling across the arena with one opening of a metre, far to the side of
// where the UAV meets it, and the goal above it (docs/algorithm.md §12): the
// A* search heads for the UAV, so a new mark costs a decision or two of
// hovering, not a search of the whole arena, and the third tier tries the
// plate one cell in two.
TEST(PlanMap, ACeilingsFarOpeningIsFoundCheaply) {
  const std::vector<Box> ceiling = {{{2.0, -4.0, 1.6}, {10.0, -3.5, 1.8}},   // y below the opening
                                    {{2.0, -2.5, 1.6}, {10.0, 4.0, 1.8}},    // y above it
                                    {{2.0, -3.5, 1.6}, {3.0, -2.5, 1.8}},    // x before it
                                    {{4.0, -3.5, 1.6}, {10.0, -2.5, 1.8}},   // x after it
                                    {{7.6, -4.0, 0.0}, {7.8, 4.0, 1.6}}};    // the lower level's far wall
  MappedLeader leader({0, 0, 1.2}, {8.5, 0, 2.4}, ceiling, 4096);
  int ticks = 0, hovering = 0;
  bool reached = false;
  for (; ticks < 40000 && !reached; ++ticks) {
    const ControllerOutput out = leader.Tick();
    reached = out.goal_reached;
    if (leader.workspace.map.plan && leader.plan.engaged && !leader.uav.LastMove(out)) ++hovering;
    for (const Box& b : leader.boxes) ASSERT_FALSE(Inside(leader.uav.state().target, b)) << "tick " << ticks;
  }
  EXPECT_TRUE(reached);
  EXPECT_EQ(leader.asked, 1);
  // 1,090 decisions, 312 of them hovering; breadth-first 1,673 and 905,
  // without the plate tier 1,641 and 583, with neither 3,626 and 2,342
  EXPECT_LT(ticks, 1300);
  EXPECT_LT(hovering, 420);
  EXPECT_TRUE(leader.GuardIntact());
}

}  // namespace
}  // namespace triflock::core::testing
