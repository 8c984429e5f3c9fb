// Obstacle shapes expand to the boxes docs/scenario-format.md describes;
// forests are seeded, reproducible, and step aside from starts and goals.
#include "triflock/scenario/shapes.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario {
namespace {

// An arena whose floor is at z = 0.5, so that "from the floor" is visible.
std::string WithObstacles(const std::string& obstacles, const std::string& extra = "") {
  return "format: triflock/1\n"
         "arena: {min: [-5, -5, 0.5], max: [15, 5, 3.5]}\n"
         "swarm: {count: 5, leader_start: [0, 0, 1.7]}\n"
         "mission: {goal: [13, 0, 1.7]}\n" +
         extra + "obstacles:\n" + obstacles;
}

void ExpectBox(const sim::Box& box, sim::Vec3 min, sim::Vec3 max) {
  EXPECT_DOUBLE_EQ(box.min.x, min.x);
  EXPECT_DOUBLE_EQ(box.min.y, min.y);
  EXPECT_DOUBLE_EQ(box.min.z, min.z);
  EXPECT_DOUBLE_EQ(box.max.x, max.x);
  EXPECT_DOUBLE_EQ(box.max.y, max.y);
  EXPECT_DOUBLE_EQ(box.max.z, max.z);
}

TEST(ScenarioShapes, BoxIsTakenAsWritten) {
  const sim::WorldDef world =
      LoadScenarioText(WithObstacles("  - box: {min: [4, -1, 0.5], max: [5, 1, 2]}\n"), "b.yaml");
  ASSERT_EQ(world.obstacles.size(), 1u);
  EXPECT_EQ(world.obstacles[0].min, (sim::Vec3{4, -1, 0.5}));
  EXPECT_EQ(world.obstacles[0].max, (sim::Vec3{5, 1, 2}));
}

TEST(ScenarioShapes, WallIsCentredOnItsSegment) {
  const sim::WorldDef world =
      LoadScenarioText(WithObstacles("  - wall: {from: [6, 3], to: [6, -3], height: 2, thickness: 0.1}\n"
                                     "  - wall: {from: [8, 2], to: [10, 2], height: 1}\n"),
                       "w.yaml");
  ASSERT_EQ(world.obstacles.size(), 2u);
  ExpectBox(world.obstacles[0], {5.95, -3, 0.5}, {6.05, 3, 2.5});  // along y, from the floor at 0.5
  ExpectBox(world.obstacles[1], {8, 1.95, 0.5}, {10, 2.05, 1.5});  // along x, default thickness 0.1
}

TEST(ScenarioShapes, TableIsATopAndFourCornerLegs) {
  const sim::WorldDef world = LoadScenarioText(
      WithObstacles("  - table: {center: [12, 0], size: [1.2, 0.8], height: 0.75, top: 0.05, leg: 0.05}\n"), "t.yaml");
  ASSERT_EQ(world.obstacles.size(), 5u);
  ExpectBox(world.obstacles[0], {11.4, -0.4, 1.2}, {12.6, 0.4, 1.25});    // top face at floor + height
  ExpectBox(world.obstacles[1], {11.4, -0.4, 0.5}, {11.45, -0.35, 1.2});  // (-x, -y)
  ExpectBox(world.obstacles[2], {12.55, -0.4, 0.5}, {12.6, -0.35, 1.2});  // (+x, -y)
  ExpectBox(world.obstacles[3], {11.4, 0.35, 0.5}, {11.45, 0.4, 1.2});    // (-x, +y)
  ExpectBox(world.obstacles[4], {12.55, 0.35, 0.5}, {12.6, 0.4, 1.2});    // (+x, +y)
}

TEST(ScenarioShapes, PillarIsASquareColumnFromTheFloor) {
  const sim::WorldDef world =
      LoadScenarioText(WithObstacles("  - pillar: {at: [3, 1], size: 0.2, height: 3}\n"), "p.yaml");
  ASSERT_EQ(world.obstacles.size(), 1u);
  ExpectBox(world.obstacles[0], {2.9, 0.9, 0.5}, {3.1, 1.1, 3.5});
}

TEST(ScenarioShapes, ShapesKeepTheirOrder) {
  const sim::WorldDef world = LoadScenarioText(WithObstacles("  - pillar: {at: [3, 1], size: 0.2, height: 3}\n"
                                                             "  - box: {min: [4, -1, 0.5], max: [5, 1, 2]}\n"),
                                               "o.yaml");
  ASSERT_EQ(world.obstacles.size(), 2u);
  EXPECT_EQ(world.obstacles[0].min.x, 2.9);
  EXPECT_EQ(world.obstacles[1].min.x, 4);
}

constexpr const char* kForest = "  - forest: {count: 40, min: [2, -3], max: [10, 3], size: 0.2, height: 3, seed: 4}\n";

TEST(ScenarioShapes, ForestFollowsTheDocumentedGenerator) {
  const sim::WorldDef world = LoadScenarioText(WithObstacles(kForest), "f.yaml");
  ASSERT_EQ(world.obstacles.size(), 40u);  // none of them near a start or the goal
  std::mt19937_64 generator(4);
  for (const sim::Box& pillar : world.obstacles) {
    const double ux = static_cast<double>(generator() >> 11) * 0x1.0p-53;
    const double uy = static_cast<double>(generator() >> 11) * 0x1.0p-53;
    const double cx = 2 + 0.1 + ux * (8 - 0.2);
    const double cy = -3 + 0.1 + uy * (6 - 0.2);
    ExpectBox(pillar, {cx - 0.1, cy - 0.1, 0.5}, {cx + 0.1, cy + 0.1, 3.5});
    EXPECT_GE(pillar.min.x, 2);
    EXPECT_LE(pillar.max.x, 10);
    EXPECT_GE(pillar.min.y, -3);
    EXPECT_LE(pillar.max.y, 3);
  }
}

TEST(ScenarioShapes, ForestIsDeterministicAndDependsOnItsSeed) {
  const sim::WorldDef a = LoadScenarioText(WithObstacles(kForest), "f.yaml");
  const sim::WorldDef b = LoadScenarioText(WithObstacles(kForest), "f.yaml");
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].min, b.obstacles[i].min);
    EXPECT_EQ(a.obstacles[i].max, b.obstacles[i].max);
  }
  LoadOptions options;
  options.overrides = {"obstacles[0].forest.seed=5"};
  const sim::WorldDef c = LoadScenarioText(WithObstacles(kForest), "f.yaml", options);
  ASSERT_FALSE(c.obstacles.empty());
  EXPECT_NE(a.obstacles[0].min, c.obstacles[0].min);
  // the scenario seed does not move a forest that has its own seed
  options.overrides.clear();
  options.seed = 77;
  const sim::WorldDef d = LoadScenarioText(WithObstacles(kForest), "f.yaml", options);
  ASSERT_FALSE(d.obstacles.empty());
  EXPECT_EQ(a.obstacles[0].min, d.obstacles[0].min);
}

TEST(ScenarioShapes, ForestWithoutSeedDerivesItFromTheScenarioSeed) {
  const std::string forest =
      "  - box: {min: [0, 4, 0.5], max: [1, 4.5, 1]}\n"
      "  - forest: {count: 10, min: [2, -3], max: [10, 3], size: 0.2, height: 3}\n";
  LoadOptions options;
  options.seed = 7;
  const sim::WorldDef world = LoadScenarioText(WithObstacles(forest), "f.yaml", options);
  ASSERT_EQ(world.obstacles.size(), 11u);
  ForestShape shape;
  shape.count = 10;
  shape.min = {2, -3};
  shape.max = {10, 3};
  shape.size = 0.2;
  shape.height = 3;
  const std::vector<sim::Box> expected = ForestCandidates(shape, DefaultForestSeed(7, 1), 0.5);
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(world.obstacles[1 + i].min, expected[i].min);
  options.seed = 8;
  const sim::WorldDef other = LoadScenarioText(WithObstacles(forest), "f.yaml", options);
  EXPECT_NE(other.obstacles[1].min, world.obstacles[1].min);
  EXPECT_NE(DefaultForestSeed(7, 0), DefaultForestSeed(7, 1));
}

TEST(ScenarioShapes, ForestStepsAsideFromStartsAndGoals) {
  // 4000 pillars over the whole flight zone: many would hit a start slot or the goal
  const std::string forest = "  - forest: {count: 4000, min: [-5, -5], max: [15, 5], size: 0.3, height: 3, seed: 1}\n";
  const sim::WorldDef world = LoadScenarioText(WithObstacles(forest), "f.yaml");
  EXPECT_LT(world.obstacles.size(), 4000u);
  EXPECT_GT(world.obstacles.size(), 3000u);
  std::vector<sim::Vec3> points = StartPositions(world);
  points.push_back(world.mission.waypoints[0]);
  for (const sim::Box& pillar : world.obstacles) {
    for (const sim::Vec3& p : points) {
      double gap2 = 0;
      for (int axis = 0; axis < 3; ++axis) {
        const double gap = std::max({pillar.min[axis] - p[axis], p[axis] - pillar.max[axis], 0.0});
        gap2 += gap * gap;
      }
      EXPECT_GE(gap2, world.uav.radius * world.uav.radius);
    }
  }
  // the kept pillars are the candidates in order, minus the skipped ones
  ForestShape shape;
  shape.count = 4000;
  shape.min = {-5, -5};
  shape.max = {15, 5};
  shape.size = 0.3;
  shape.height = 3;
  const std::vector<sim::Box> candidates = ForestCandidates(shape, 1, 0.5);
  std::size_t next = 0;
  for (const sim::Box& candidate : candidates) {
    if (next < world.obstacles.size() && world.obstacles[next].min == candidate.min) ++next;
  }
  EXPECT_EQ(next, world.obstacles.size());
}

TEST(ScenarioShapes, UnitFromBitsCoversZeroToOne) {
  EXPECT_EQ(UnitFromBits(0), 0.0);
  EXPECT_LT(UnitFromBits(~0ull), 1.0);
  EXPECT_EQ(UnitFromBits(1ull << 63), 0.5);
}

}  // namespace
}  // namespace triflock::scenario
