// The planner of docs/algorithm.md §3 through core::ControllerStep: grid making,
// the coordinate cost and its tie order, blocked directions, the obstacle
// classes of EPBHA, and faulty readings.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controller_harness.hpp"
#include "triflock/core/controller.hpp"

namespace triflock::core {
namespace {

using testing::DirName;
using testing::Readings;
using testing::Uav;

ControllerParams WithWeights(double a, double b, double c) {
  ControllerParams p;
  p.weights[0] = a;
  p.weights[1] = b;
  p.weights[2] = c;
  return p;
}

// --- grid making ------------------------------------------------------------

TEST(Planner, FreeSpaceTargetIsOneLatticeStepTowardTheGoal) {
  for (core::Real step : {0.1f, 0.05f, 0.25f}) {
    ControllerParams p;
    p.step_m = step;
    Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}}, p);
    const ControllerOutput out = uav.Tick();
    EXPECT_TRUE(out.decided);
    EXPECT_EQ(out.target, (Vec3{step, 0, 1})) << "step " << step;
    EXPECT_EQ(out.mode, Mode::kCruise);
    EXPECT_DOUBLE_EQ(out.speed_mps, p.speed_mps);
  }
}

TEST(Planner, BetweenLatticeCoordinatesTheTargetIsKept) {
  Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  const ControllerOutput first = uav.Tick();
  ASSERT_EQ(first.target, (Vec3{0.1, 0, 1}));
  // halfway there: no new decision, same target
  ControllerInput in;
  in.position = {0.05, 0, 1};
  ControllerOutput out;
  ControllerState& state = uav.mutable_state();
  ControllerStep(uav.params(), &state, in, &out);
  EXPECT_FALSE(out.decided);
  EXPECT_EQ(out.target, (Vec3{0.1, 0, 1}));
}

TEST(Planner, XYPhaseMovesInXYThenYZPhaseMovesInYZ) {
  const Vec3 goal{1.0, 0.6, 1.8};
  for (const auto& weights : {std::array<double, 3>{4, 2, 2}, {2, 4, 2}, {1, 1, 1}, {1, 3, 5}}) {
    Uav uav = Uav::Leader({0, 0, 1}, {goal}, WithWeights(weights[0], weights[1], weights[2]));
    bool xy_reached = false;
    bool saw_z_move = false;
    bool done = false;
    for (int i = 0; i < 200 && !done; ++i) {
      const Vec3 at = uav.state().target;
      const double dx = goal.x - at.x;
      const double dy = goal.y - at.y;
      // the XY phase ends on the lattice point nearest the goal's x and y: within half a step
      if (dx * dx + dy * dy <= 0.05 * 0.05) xy_reached = true;
      const ControllerOutput out = uav.Tick();
      const auto dir = uav.LastMove(out);
      if (out.goal_reached) done = true;
      if (!dir) continue;
      if (!xy_reached) {
        EXPECT_NE(AxisOf(*dir), 2) << "z move " << DirName(dir) << " in the XY phase at decision " << i;
      } else {
        EXPECT_NE(AxisOf(*dir), 0) << "x move " << DirName(dir) << " in the YZ phase at decision " << i;
        saw_z_move = saw_z_move || AxisOf(*dir) == 2;
      }
    }
    EXPECT_TRUE(done) << "goal not reached with weights " << weights[0] << "," << weights[1];
    EXPECT_TRUE(saw_z_move);
    const Vec3 at = uav.state().target;
    const Vec3 e = goal - at;
    EXPECT_LE(std::sqrt(Dot(e, e)), 0.1 + 1e-5);
    EXPECT_EQ(uav.state().mode, Mode::kDone);
  }
}

TEST(Planner, FreeSpacePathIsAShortestSixDirectionPath) {
  const Vec3 start{0, 0, 1};
  const Vec3 goal{1.5, -0.8, 0.4};
  Uav uav = Uav::Leader(start, {goal});
  int moves = 0;
  for (int i = 0; i < 400 && !uav.state().goal_reached; ++i) {
    const ControllerOutput out = uav.Tick();
    if (uav.LastMove(out)) ++moves;
  }
  ASSERT_TRUE(uav.state().goal_reached);
  // Manhattan distance in steps (within accuracy of the goal: at most one step short per axis)
  const int manhattan = static_cast<int>(std::lround((1.5 + 0.8 + 0.6) / 0.1));
  EXPECT_LE(moves, manhattan);
  EXPECT_GE(moves, manhattan - 3);
}

// --- cost and tie order --------------------------------------------------------

std::vector<std::optional<Dir>> FirstMoves(Uav& uav, int n, const SensorReadings& s = {}) {
  std::vector<std::optional<Dir>> moves;
  for (int i = 0; i < n; ++i) {
    const ControllerOutput out = uav.Tick(s);
    moves.push_back(uav.LastMove(out));
  }
  return moves;
}

TEST(PlannerCost, ForwardWeightAboveSidewaysGoesAlongXFirst) {
  Uav uav = Uav::Leader({0, 0, 1}, {{1, 1, 1}}, WithWeights(4, 2, 2));
  const auto moves = FirstMoves(uav, 20);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(moves[i], Dir::kFront) << "move " << i << " " << DirName(moves[i]);
  for (int i = 10; i < 20; ++i) EXPECT_EQ(moves[i], Dir::kLeft) << "move " << i << " " << DirName(moves[i]);
}

TEST(PlannerCost, SidewaysWeightAboveForwardGoesAlongYFirst) {
  Uav uav = Uav::Leader({0, 0, 1}, {{1, -1, 1}}, WithWeights(2, 4, 2));
  const auto moves = FirstMoves(uav, 20);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(moves[i], Dir::kRight) << "move " << i << " " << DirName(moves[i]);
  for (int i = 10; i < 20; ++i) EXPECT_EQ(moves[i], Dir::kFront) << "move " << i << " " << DirName(moves[i]);
}

TEST(PlannerCost, EqualCostsBreakTiesFrontBackLeftRightTopBottom) {
  const ControllerParams equal = WithWeights(1, 1, 1);
  struct Case {
    Vec3 goal;
    Dir expected;  // the earlier of the two equally good moves in the tie order
  };
  // XY phase: x before y
  for (const Case& c : {Case{{1, 1, 1}, Dir::kFront}, Case{{1, -1, 1}, Dir::kFront}, Case{{-1, 1, 1}, Dir::kBack},
                        Case{{-1, -1, 1}, Dir::kBack}}) {
    Uav uav = Uav::Leader({0, 0, 1}, {c.goal}, equal);
    const ControllerOutput out = uav.Tick();
    EXPECT_EQ(uav.LastMove(out), c.expected) << "goal " << c.goal.x << "," << c.goal.y << ": got "
                                             << DirName(uav.LastMove(out));
  }
  // YZ phase (XY within accuracy): y before z
  ControllerParams yz = equal;
  yz.accuracy_m = 0.5;
  for (const Case& c : {Case{{0, 0.3, 2}, Dir::kLeft}, Case{{0, -0.3, 2}, Dir::kRight}, Case{{0, 0.3, 0.2}, Dir::kLeft},
                        Case{{0, -0.3, 0.2}, Dir::kRight}}) {
    Uav uav = Uav::Leader({0, 0, 1}, {c.goal}, yz);
    const ControllerOutput out = uav.Tick();
    EXPECT_EQ(uav.LastMove(out), c.expected) << "goal " << c.goal.y << "," << c.goal.z << ": got "
                                             << DirName(uav.LastMove(out));
  }
}

TEST(PlannerCost, YZPhaseWeightsPickTheCheaperAxis) {
  ControllerParams p = WithWeights(1, 1, 3);  // C > B: vertical first
  p.accuracy_m = 0.5;
  Uav uav = Uav::Leader({0, 0, 1}, {{0, 0.4, 2.5}}, p);
  const auto moves = FirstMoves(uav, 10);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(moves[i], Dir::kTop) << "move " << i << " " << DirName(moves[i]);
  ControllerParams q = WithWeights(1, 3, 1);  // B > C: sideways first
  q.accuracy_m = 0.5;
  Uav side = Uav::Leader({0, 0, 1}, {{0, -0.4, 2.5}}, q);
  EXPECT_EQ(side.LastMove(side.Tick()), Dir::kRight);
}

// --- blocked directions ---------------------------------------------------------

TEST(PlannerBlocked, ReadingBelowBlockDistanceBlocksThatDirection) {
  ControllerParams p;
  ASSERT_GT(p.block_distance_m, p.keep_out_m);
  {
    // just below the block distance: the leader does not go forward
    Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}}, p);
    const ControllerOutput out = uav.Tick(Readings({Dir::kFront}, p.block_distance_m - 0.01));
    ASSERT_TRUE(out.decided);
    EXPECT_NE(uav.LastMove(out), Dir::kFront);
  }
  {
    // just above it: the direction is still open (active but not blocked)
    Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}}, p);
    const ControllerOutput out = uav.Tick(Readings({Dir::kFront}, p.block_distance_m + 0.01));
    EXPECT_EQ(uav.LastMove(out), Dir::kFront);
  }
  {
    // a blocked side direction: a goal to the left is approached otherwise
    Uav uav = Uav::Leader({0, 0, 1}, {{0, 2, 1}}, p);
    const ControllerOutput out = uav.Tick(Readings({Dir::kLeft}, 0.3));
    EXPECT_NE(uav.LastMove(out), Dir::kLeft);
  }
}

TEST(PlannerBlocked, EverySensorPatternNeverMovesIntoABlockedDirection) {
  const Vec3 goals[] = {{3, 0, 1}, {-3, 0, 1}, {0, 3, 1}, {0, -3, 1}, {3, 2, 1}, {0, 0, 2}, {0.05, 0, 0.3}};
  for (const Vec3& goal : goals) {
    for (int mask = 0; mask < 64; ++mask) {
      Uav uav = Uav::Leader({0, 0, 1}, {goal});
      SensorReadings s;
      for (int d = 0; d < kDirCount; ++d) {
        if (mask & (1 << d)) s.range_m[d] = 0.25;
      }
      const ControllerOutput out = uav.Tick(s);
      const auto dir = uav.LastMove(out);
      if (dir) {
        EXPECT_FALSE(mask & (1 << static_cast<int>(*dir)))
            << "moved " << DirName(dir) << " into a blocked direction, mask " << mask;
      }
      if (mask == 63) {
        EXPECT_FALSE(dir.has_value()) << "boxed in on all six sides it must hover";
      }
    }
  }
}

TEST(PlannerBlocked, RandomSensorSequencesNeverMoveIntoABlockedDirection) {
  // long runs through every maneuver (follow, climb, cross, back out)
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> reading(0.05, 0.5);
    std::bernoulli_distribution active(0.3);
    Uav uav = Uav::Leader({0, 0, 1}, {{4, static_cast<core::Real>((seed % 3) - 1.0), static_cast<core::Real>(1 + (seed % 2) * 0.5)}});
    const double block = uav.params().block_distance_m;
    for (int i = 0; i < 2000; ++i) {
      SensorReadings s;
      for (int d = 0; d < kDirCount; ++d) {
        if (active(rng)) s.range_m[d] = reading(rng);
      }
      const ControllerOutput out = uav.Tick(s);
      const auto dir = uav.LastMove(out);
      if (!dir) continue;
      const double r = s.range_m[static_cast<int>(*dir)];
      ASSERT_FALSE(r >= 0.0 && r < block) << "seed " << seed << " decision " << i << ": moved " << DirName(dir)
                                          << " toward a reading of " << r;
    }
  }
}

// --- obstacle classes (EPBHA) -----------------------------------------------------

TEST(Epbha, OneLateralReadingIsEasyAndSideSteps) {
  Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  const ControllerOutput out = uav.Tick(Readings({Dir::kFront}));
  EXPECT_EQ(out.mode, Mode::kAvoidEasy);
  const auto dir = uav.LastMove(out);
  ASSERT_TRUE(dir.has_value());
  EXPECT_TRUE(*dir == Dir::kLeft || *dir == Dir::kRight) << DirName(dir);
}

TEST(Epbha, EasySideStepGoesTowardTheGoalsSide) {
  for (double gy : {1.0, -1.0}) {
    Uav uav = Uav::Leader({0, 0, 1}, {{3, static_cast<core::Real>(gy), 1}});
    // the front is blocked and the goal is ahead-left / ahead-right: x is the
    // cheaper axis (A > B) so the obstacle is in the way of the best move
    const ControllerOutput out = uav.Tick(Readings({Dir::kFront}));
    EXPECT_EQ(out.mode, Mode::kAvoidEasy);
    EXPECT_EQ(uav.LastMove(out), gy > 0 ? Dir::kLeft : Dir::kRight) << "goal y " << gy;
  }
}

TEST(Epbha, LeaderSideStepsAtLeastHalfTheSpacing) {
  // the wall is seen once; the leader goes on sideways until its followers'
  // paths clear it too (Fig. 3), a plain follower turns back at once
  auto sideways_after_one_reading = [](Uav uav) {
    const ControllerOutput first = uav.Tick(Readings({Dir::kFront}));
    const auto side = uav.LastMove(first);
    EXPECT_TRUE(side == Dir::kLeft || side == Dir::kRight) << DirName(side);
    int sideways = 1;
    for (int i = 0; i < 30; ++i) {
      const ControllerOutput out = uav.Tick();
      if (uav.LastMove(out) != side) break;
      ++sideways;
    }
    return sideways;
  };
  for (double spacing : {1.0, 1.6}) {
    ControllerParams p;
    p.spacing_m = spacing;
    const int steps = sideways_after_one_reading(Uav::Leader({0, 0, 1}, {{3, 0, 1}}, p));
    EXPECT_GE(steps * p.step_m, spacing / 2 - 1e-5) << "spacing " << spacing;
    EXPECT_LE(steps * p.step_m, spacing / 2 + 2 * p.step_m + 1e-5) << "spacing " << spacing;
  }
}

TEST(Epbha, SeveralLateralReadingsAreMediumAndClimb) {
  for (const auto& active : {std::vector<Dir>{Dir::kFront, Dir::kLeft}, {Dir::kFront, Dir::kRight},
                             {Dir::kFront, Dir::kLeft, Dir::kRight}}) {
    Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
    SensorReadings s;
    for (Dir d : active) s.range_m[static_cast<int>(d)] = 0.3;
    const ControllerOutput out = uav.Tick(s);
    EXPECT_EQ(out.mode, Mode::kAvoidMedium) << "with " << active.size() << " lateral readings";
    EXPECT_EQ(uav.LastMove(out), Dir::kTop) << DirName(uav.LastMove(out));
  }
}

TEST(Epbha, MediumClimbsUntilTheWayAheadIsClearThenCrossesAndComesBackDown) {
  Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  const double z0 = 1.0;
  // climbing while the partition is ahead
  for (int i = 0; i < 5; ++i) {
    const ControllerOutput out = uav.Tick(Readings({Dir::kFront, Dir::kLeft, Dir::kRight}));
    EXPECT_EQ(out.mode, Mode::kAvoidMedium);
    EXPECT_EQ(uav.LastMove(out), Dir::kTop) << "decision " << i;
  }
  EXPECT_NEAR(uav.state().target.z, z0 + 0.5, 1e-5);
  // above it: the way ahead is clear, the partition is below
  const ControllerOutput cross = uav.Tick(Readings({Dir::kBottom}));
  EXPECT_EQ(cross.mode, Mode::kAvoidMedium);
  EXPECT_EQ(uav.LastMove(cross), Dir::kFront);
  // past it: nothing seen; the UAV returns to its phase altitude
  bool down = false;
  for (int i = 0; i < 40 && !down; ++i) {
    const ControllerOutput out = uav.Tick();
    down = uav.LastMove(out) == Dir::kBottom;
  }
  EXPECT_TRUE(down) << "never came back down after crossing";
  for (int i = 0; i < 40; ++i) uav.Tick();
  EXPECT_NEAR(uav.state().target.z, z0, 1e-5);
}

TEST(Epbha, LateralAndTopReadingsAreHardAndBackOut) {
  for (const auto& active : {std::vector<Dir>{Dir::kFront, Dir::kLeft, Dir::kTop},
                             {Dir::kFront, Dir::kLeft, Dir::kRight, Dir::kTop}, {Dir::kFront, Dir::kTop}}) {
    Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
    SensorReadings s;
    for (Dir d : active) s.range_m[static_cast<int>(d)] = 0.3;
    const ControllerOutput out = uav.Tick(s);
    EXPECT_EQ(out.mode, Mode::kAvoidHard) << active.size() << " readings";
    EXPECT_EQ(uav.LastMove(out), Dir::kBack) << "the first move out of a lidded pocket, with " << active.size()
                                             << " readings: got " << DirName(uav.LastMove(out));
  }
}

TEST(Epbha, HardBackOutIsDiagonalAndLeavesThePocket) {
  // within a few decisions in the pocket the UAV has moved backward and
  // sideways or downward, never forward or up
  Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  const SensorReadings pocket = Readings({Dir::kFront, Dir::kLeft, Dir::kRight, Dir::kTop});
  bool back = false;
  bool other = false;
  for (int i = 0; i < 4; ++i) {
    const ControllerOutput out = uav.Tick(pocket);
    EXPECT_EQ(out.mode, Mode::kAvoidHard);
    const auto dir = uav.LastMove(out);
    ASSERT_TRUE(dir.has_value()) << "hovering inside a pocket with a way out";
    EXPECT_NE(*dir, Dir::kFront);
    EXPECT_NE(*dir, Dir::kTop);
    back = back || *dir == Dir::kBack;
    other = other || *dir == Dir::kBottom || *dir == Dir::kLeft || *dir == Dir::kRight;
  }
  EXPECT_TRUE(back);
  EXPECT_TRUE(other);
  EXPECT_LT(uav.state().target.x, 0.0);
}

TEST(Epbha, OnlyTopOrOnlyBottomInTheXYPhaseIsStillCruise) {
  for (Dir d : {Dir::kTop, Dir::kBottom}) {
    Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
    const ControllerOutput out = uav.Tick(Readings({d}));
    EXPECT_EQ(out.mode, Mode::kCruise) << DirName(d);
    EXPECT_EQ(uav.LastMove(out), Dir::kFront);
  }
}

TEST(Epbha, NoReadingIsCruise) {
  Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  EXPECT_EQ(uav.Tick().mode, Mode::kCruise);
}

// --- faults -------------------------------------------------------------------------

TEST(PlannerFaults, NaNReadingIsNothingAndCounted) {
  Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  SensorReadings s;
  s.range_m[static_cast<int>(Dir::kFront)] = std::nan("");
  const ControllerOutput out = uav.Tick(s);
  EXPECT_EQ(uav.LastMove(out), Dir::kFront) << "a NaN ahead must not block";
  EXPECT_EQ(out.mode, Mode::kCruise);
  EXPECT_EQ(uav.state().nan_readings, 1u);

  SensorReadings all;
  for (Real& r : all.range_m) r = std::numeric_limits<Real>::quiet_NaN();
  const ControllerOutput out2 = uav.Tick(all);
  EXPECT_EQ(uav.LastMove(out2), Dir::kFront);
  EXPECT_EQ(uav.state().nan_readings, 7u);
}

TEST(PlannerFaults, ReadingsBeyondRangeAreNothing) {
  Uav uav = Uav::Leader({0, 0, 1}, {{3, 0, 1}});
  const ControllerOutput out = uav.Tick(Readings({Dir::kFront, Dir::kLeft}, uav.params().sensor_range_m + 0.01));
  EXPECT_EQ(out.mode, Mode::kCruise);
  EXPECT_EQ(uav.LastMove(out), Dir::kFront);
  EXPECT_EQ(uav.state().nan_readings, 0u);
}

}  // namespace
}  // namespace triflock::core
