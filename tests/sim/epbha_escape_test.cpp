// EPBHA in the simulator (docs/algorithm.md §4): a single UAV gets round every
// obstacle class to a goal behind it, without touching anything, in bounded
// time, and never livelocks; an unreachable goal ends at max_time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "sim_harness.hpp"
#include "triflock/sim/random.hpp"

namespace triflock::sim {
namespace {

using testing::Flight;
using testing::Fly;
using testing::SoloWorld;

const Vec3 kStart{0, 0, 1.2};
const Vec3 kGoal{6, 0, 1.2};

// Whether the path ever passed through the open box [min, max].
bool Visited(const Flight& f, Vec3 min, Vec3 max) {
  for (const Vec3& p : f.path) {
    if (p.x > min.x && p.x < max.x && p.y > min.y && p.y < max.y && p.z > min.z && p.z < max.z) return true;
  }
  return false;
}

// Flies the world and checks the mission: goal reached, no contact, in time.
Flight ExpectReached(const std::vector<Box>& obstacles, double bound_s, Vec3 goal = kGoal) {
  const Flight f = Fly(SoloWorld(kStart, goal, obstacles, 4 * bound_s));
  const Metrics& m = f.metrics;
  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.collisions_uav_obstacle, 0);
  if (!m.completion_time_s) {
    ADD_FAILURE() << "goal not reached in " << m.sim_time_s << " s";
    return f;
  }
  EXPECT_LE(*m.completion_time_s, bound_s);
  EXPECT_GT(m.min_clearance_m, 0.1);  // never closer than the UAV radius
  const Vec3 end = f.path.back();
  const Vec3 e = goal - end;
  EXPECT_LE(std::sqrt(core::Dot(e, e)), 0.1 + 1e-6);
  return f;
}

TEST(EpbhaEscape, FreeSpace) {
  // 6 m at 0.5 m/s
  ExpectReached({}, 12.5);
}

TEST(EpbhaEscape, WallEasy) {
  const Flight f = ExpectReached({{{3, -1, 0}, {3.1, 1, 3}}}, 40);
  EXPECT_TRUE(f.Saw(core::Mode::kAvoidEasy));
  EXPECT_FALSE(f.Saw(core::Mode::kAvoidHard));
}

TEST(EpbhaEscape, PiPartitionOpenTowardItMedium) {
  const Flight f = ExpectReached({{{3.5, -0.8, 0}, {3.6, 0.8, 1.8}},
                                 {{2.5, 0.7, 0}, {3.6, 0.8, 1.8}},
                                 {{2.5, -0.8, 0}, {3.6, -0.7, 1.8}}},
                                40);
  // it passed over the partition and came back to its altitude
  EXPECT_TRUE(f.Saw(core::Mode::kAvoidMedium));
  EXPECT_GT(f.max_z, 1.8 + 0.1);
  EXPECT_NEAR(f.path.back().z, kStart.z, 1e-6);  // (the controller's float)
}

// A box open toward the UAV with a lid: inside, lateral and top sensors are
// active. Parameter: the inner half width of the box (m).
class LiddedBox : public ::testing::TestWithParam<double> {};

TEST_P(LiddedBox, HardBoxOpenTowardItIsEscaped) {
  const double w = GetParam();
  const Flight f = ExpectReached({{{3.5, -w - 0.1, 0}, {3.6, w + 0.1, 1.6}},
                                 {{2.5, w, 0}, {3.6, w + 0.1, 1.6}},
                                 {{2.5, -w - 0.1, 0}, {3.6, -w, 1.6}},
                                 {{2.5, -w - 0.1, 1.5}, {3.6, w + 0.1, 1.6}}},
                                60);
  EXPECT_TRUE(f.Saw(core::Mode::kAvoidHard));
  EXPECT_TRUE(Visited(f, {2.6, -w, 0}, {3.5, w, 1.5})) << "never went into the box";
}

INSTANTIATE_TEST_SUITE_P(EpbhaEscape, LiddedBox, ::testing::Values(0.4, 0.6, 0.7, 0.75, 0.9),
                         [](const ::testing::TestParamInfo<double>& param) {
                           return "HalfWidth" + std::to_string(static_cast<int>(std::lround(param.param * 100))) + "cm";
                         });

TEST(EpbhaEscape, LongWallNeedsADetourOfSeveralMetres) {
  // floor to ceiling, 1 m gaps only at the arena's sides: 4 m out and back
  const Flight f = ExpectReached({{{3, -4, 0}, {3.1, 4, 3}}}, 80);
  EXPECT_TRUE(Visited(f, {2, 4, 0}, {4, 5, 3}) || Visited(f, {2, -5, 0}, {4, -4, 3})) << "did not go round an end";
}

TEST(EpbhaEscape, DeadEndCorridor) {
  // a corridor 0.8 m wide and 2.5 m deep, closed at the far end, floor to ceiling
  const Flight f = ExpectReached(
      {{{1.5, 0.4, 0}, {4.1, 0.5, 3}}, {{1.5, -0.5, 0}, {4.1, -0.4, 3}}, {{4, -0.5, 0}, {4.1, 0.5, 3}}}, 90);
  EXPECT_TRUE(Visited(f, {3.0, -0.4, 0}, {4.0, 0.4, 3})) << "never went down the corridor to its dead end";
}

TEST(EpbhaEscape, TwoSeparateBoxesDoNotTrapTheFollow) {
  // a block across the way and, beside its approach, a second box: following
  // the block must not wander onto the other box and circle it for ever
  ExpectReached({{{1.6, 0.65, 0}, {2.6, 1.95, 3}}, {{3.55, -0.95, 0}, {4.25, 0.95, 3}}}, 60);
}

TEST(EpbhaEscape, LowBoxBeforeAWallEnd) {
  ExpectReached({{{4.1, -0.05, 0}, {4.3, 2.25, 3}}, {{3.3, 0.4, 0}, {3.9, 1.0, 1.7}}}, 60);
}

// Deterministic on every platform (std::uniform_real_distribution is not).
double Uniform(std::uint64_t* state) {
  const std::uint64_t z = *state;
  *state += 0x9e3779b97f4a7c15ULL;
  return UnitFromBits(SplitMix64(z));
}

TEST(EpbhaEscape, RandomClutterIsAlwaysCrossed) {
  // one to three boxes between start and goal, on the 0.1 m grid scenario
  // authors use, floor to ceiling or low enough to pass over. They stay within
  // |y| < 2.8 and 0.6 < x < 5.5, so the goal can always be reached: a UAV that
  // does not get there has livelocked.
  int failures = 0;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    std::uint64_t rng = seed;
    auto grid = [](double v) { return std::round(v * 10) / 10; };
    std::vector<Box> boxes;
    const int count = 1 + static_cast<int>(seed % 3);
    for (int i = 0; i < count; ++i) {
      const double cx = grid(1.5 + 3.0 * Uniform(&rng));
      const double cy = grid(-1.5 + 3.0 * Uniform(&rng));
      const double sx = grid(0.1 + 0.8 * Uniform(&rng));
      const double sy = grid(0.1 + 2.5 * Uniform(&rng));
      const double h = Uniform(&rng) < 0.5 ? 3.0 : grid(1.5 + Uniform(&rng));
      boxes.push_back({{cx - sx / 2, cy - sy / 2, 0}, {cx + sx / 2, cy + sy / 2, h}});
    }
    const Flight f = Fly(SoloWorld(kStart, kGoal, boxes, 200));
    EXPECT_EQ(f.metrics.collisions_uav_obstacle, 0) << "seed " << seed;
    if (!f.metrics.completion_time_s) {
      ++failures;
      std::string where;
      for (const Box& b : boxes) {
        where += " {{" + std::to_string(b.min.x) + ", " + std::to_string(b.min.y) + ", 0}, {" +
                 std::to_string(b.max.x) + ", " + std::to_string(b.max.y) + ", " + std::to_string(b.max.z) + "}}";
      }
      ADD_FAILURE() << "seed " << seed << ": goal not reached in 200 s; boxes" << where;
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(EpbhaEscape, GoalInsideAClosedBoxEndsAtMaxTime) {
  // a hollow box round the goal: six 0.1 m slabs
  const std::vector<Box> shell = {
      {{5, -1, 0.5}, {7, 1, 0.6}}, {{5, -1, 1.9}, {7, 1, 2}},   {{5, -1, 0.5}, {5.1, 1, 2}},
      {{6.9, -1, 0.5}, {7, 1, 2}}, {{5, 0.9, 0.5}, {7, 1, 2}}, {{5, -1, 0.5}, {7, -0.9, 2}},
  };
  const double max_time = 60;
  const Flight f = Fly(SoloWorld(kStart, kGoal, shell, max_time));
  EXPECT_TRUE(f.finished);
  EXPECT_FALSE(f.metrics.success);
  EXPECT_FALSE(f.metrics.completion_time_s.has_value());
  EXPECT_NEAR(f.metrics.sim_time_s, max_time, 1e-9);
  EXPECT_EQ(f.metrics.steps, static_cast<std::int64_t>(std::llround(max_time / 0.02)));
  EXPECT_EQ(f.metrics.collisions_uav_obstacle, 0);
  EXPECT_EQ(f.metrics.goals_reached, 0);
}

}  // namespace
}  // namespace triflock::sim
