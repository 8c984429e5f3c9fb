// The reference path of docs/worlds.md: six-direction moves on a UAV's planner
// lattice, clear of boxes and arena faces by the clearance.
#include "triflock/scenario/optimum.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario {
namespace {

const sim::ArenaDef kArena{{0, 0, 0}, {3, 1, 1}};

TEST(ClearanceGrid, OpenArenaIsTheManhattanDistance) {
  const ClearanceGrid grid(kArena, {}, {0.5, 0.5, 0.5}, 0.1, 0.15);
  // nodes 0.2 .. 0.8 on y and z (0.15 from the faces), 0.2 .. 2.8 on x
  EXPECT_EQ(grid.nx(), 27);
  EXPECT_EQ(grid.ny(), 7);
  EXPECT_EQ(grid.nz(), 7);
  EXPECT_EQ(grid.ShortestMoves({0.5, 0.5, 0.5}, {2.5, 0.5, 0.5}), 20);
  EXPECT_EQ(grid.ShortestMoves({0.5, 0.5, 0.5}, {2.5, 0.2, 0.8}), 26);
  EXPECT_EQ(grid.ShortestMoves({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}), 0);
  ASSERT_TRUE(grid.ShortestPath({0.5, 0.5, 0.5}, {2.5, 0.5, 0.5}));
  EXPECT_NEAR(*grid.ShortestPath({0.5, 0.5, 0.5}, {2.5, 0.5, 0.5}), 2.0, 1e-12);
  // a point within the clearance of a face is no node of the free lattice
  EXPECT_FALSE(grid.ShortestMoves({0.5, 0.5, 0.5}, {2.5, 0.5, 0.95}));
}

TEST(ClearanceGrid, WallWithOneGapForcesAKnownDetour) {
  // a full-height wall across x 1.4 .. 1.6 leaves y 0.6 .. 1.0 open; grown by
  // 0.15 it blocks y < 0.75, and the face blocks y > 0.85: the one free row is y = 0.8
  const std::vector<sim::Box> wall{{{1.4, 0, 0}, {1.6, 0.6, 1}}};
  const ClearanceGrid grid(kArena, wall, {0.5, 0.5, 0.5}, 0.1, 0.15);
  // 3 moves up to y = 0.8, 20 along x, 3 back
  EXPECT_EQ(grid.ShortestMoves({0.5, 0.5, 0.5}, {2.5, 0.5, 0.5}), 26);
  // with a clearance that closes the gap there is no path
  const ClearanceGrid tight(kArena, wall, {0.5, 0.5, 0.5}, 0.1, 0.25);
  EXPECT_FALSE(tight.ShortestMoves({0.5, 0.5, 0.5}, {2.5, 0.5, 0.5}));
  // nodes at exactly the clearance are free: a gap 0.3 + 2 * 0.15 wide still passes
  const std::vector<sim::Box> two{{{1.4, 0, 0}, {1.6, 0.2, 1}}, {{1.4, 0.8, 0}, {1.6, 1, 1}}};
  const ClearanceGrid exact(kArena, two, {0.5, 0.5, 0.5}, 0.1, 0.15);
  EXPECT_EQ(exact.ShortestMoves({0.5, 0.5, 0.5}, {2.5, 0.5, 0.5}), 20);
}

TEST(ClearanceGrid, BlockedEndsAreUnreachable) {
  const std::vector<sim::Box> box{{{2.3, 0.3, 0.3}, {2.7, 0.7, 0.7}}};
  const ClearanceGrid grid(kArena, box, {0.5, 0.5, 0.5}, 0.1, 0.15);
  EXPECT_FALSE(grid.ShortestMoves({0.5, 0.5, 0.5}, {2.5, 0.5, 0.5}));
  EXPECT_FALSE(grid.ShortestMoves({2.5, 0.5, 0.5}, {0.5, 0.5, 0.5}));
}

// A goal inside a closed shell: loads (the goal is clear of every box) but is unreachable.
TEST(Reachability, SealedGoalIsRejected) {
  const std::string base =
      "format: triflock/1\n"
      "arena: {min: [-3, -4, 0], max: [12, 4, 3]}\n"
      "swarm: {count: 3, leader_start: [0, 0, 1.2]}\n"
      "mission: {goal: [8, 0, 1.2]}\n";
  const std::string shell =
      "obstacles:\n"
      "  - box: {min: [7, -1, 0.2], max: [9, 1, 0.3]}\n"
      "  - box: {min: [7, -1, 2.1], max: [9, 1, 2.2]}\n"
      "  - box: {min: [7, -1, 0.2], max: [7.1, 1, 2.2]}\n"
      "  - box: {min: [8.9, -1, 0.2], max: [9, 1, 2.2]}\n"
      "  - box: {min: [7, -1, 0.2], max: [9, -0.9, 2.2]}\n";
  const std::string closed = shell + "  - box: {min: [7, 0.9, 0.2], max: [9, 1, 2.2]}\n";
  const std::string open = shell;  // one side missing
  const sim::WorldDef sealed = LoadScenarioText(base + closed, "sealed.yaml");
  const Reachability r = CheckReachability(sealed);
  EXPECT_FALSE(r.reachable);
  EXPECT_NE(r.why.find("team goal"), std::string::npos) << r.why;

  const Reachability o = CheckReachability(LoadScenarioText(base + open, "open.yaml"));
  ASSERT_TRUE(o.reachable) << o.why;
  EXPECT_GT(o.leader_m, 8.0 + 1e-9);  // around the shell's wall, in through the open side
}

TEST(Reachability, WaypointsAddUpAndIndividualGoalsAreChecked) {
  const std::string text =
      "format: triflock/1\n"
      "arena: {min: [-3, -4, 0], max: [12, 4, 3]}\n"
      "swarm: {count: 3, leader_start: [0, 0, 1.2]}\n"
      "mission:\n"
      "  waypoints: [[4, 2, 1.2], [8, 0, 1.2]]\n"
      "  individual: [{uav: 2, goal: [10, -2, 2]}]\n";
  const Reachability r = CheckReachability(LoadScenarioText(text, "w.yaml"));
  ASSERT_TRUE(r.reachable) << r.why;
  EXPECT_NEAR(r.leader_m, 6.0 + 6.0, 1e-9);

  // the same individual goal sealed in a box shell
  const std::string sealed = text +
                             "obstacles:\n"
                             "  - box: {min: [9.5, -2.5, 1.5], max: [10.5, -2.4, 2.5]}\n"
                             "  - box: {min: [9.5, -1.6, 1.5], max: [10.5, -1.5, 2.5]}\n"
                             "  - box: {min: [9.5, -2.5, 1.5], max: [9.6, -1.5, 2.5]}\n"
                             "  - box: {min: [10.4, -2.5, 1.5], max: [10.5, -1.5, 2.5]}\n"
                             "  - box: {min: [9.5, -2.5, 1.5], max: [10.5, -1.5, 1.6]}\n"
                             "  - box: {min: [9.5, -2.5, 2.4], max: [10.5, -1.5, 2.5]}\n";
  const Reachability s = CheckReachability(LoadScenarioText(sealed, "s.yaml"));
  EXPECT_FALSE(s.reachable);
  EXPECT_NE(s.why.find("individual goal 0"), std::string::npos) << s.why;
}

}  // namespace
}  // namespace triflock::scenario
