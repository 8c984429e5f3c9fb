// The obstacle index must list every box within reach of a point, whatever the
// arena's shape and the number of boxes (it only narrows the candidates: a box
// it left out would be a box the sensors never see).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "triflock/sim/geometry.hpp"
#include "sim/obstacle_index.hpp"

namespace triflock::sim {
namespace {

struct IndexCase {
  const char* name;
  Vec3 arena;        // m, arena size (from the origin)
  int boxes;
  double box_side;   // m
  bool full_height;  // pillars from floor to ceiling
};

std::vector<Box> RandomBoxes(const IndexCase& c, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> ux(0.0, c.arena.x - c.box_side);
  std::uniform_real_distribution<double> uy(0.0, c.arena.y - c.box_side);
  std::uniform_real_distribution<double> uz(0.0, std::max(0.0, c.arena.z - c.box_side));
  std::vector<Box> boxes;
  for (int i = 0; i < c.boxes; ++i) {
    const Vec3 lo{ux(*rng), uy(*rng), c.full_height ? 0.0 : uz(*rng)};
    const Vec3 hi{lo.x + c.box_side, lo.y + c.box_side, c.full_height ? c.arena.z : lo.z + c.box_side};
    boxes.push_back({lo, hi});
  }
  return boxes;
}

class ObstacleIndexListsEveryBoxInReach : public ::testing::TestWithParam<IndexCase> {};

TEST_P(ObstacleIndexListsEveryBoxInReach, AtRandomPoints) {
  const IndexCase& c = GetParam();
  std::mt19937_64 rng(7);
  const std::vector<Box> boxes = RandomBoxes(c, &rng);
  const ArenaDef arena{{0.0, 0.0, 0.0}, c.arena};
  const double reach = 0.76;  // sensing range + UAV radius, as the simulator asks
  const ObstacleIndex index(boxes, arena, reach);
  ASSERT_EQ(index.boxes().size(), boxes.size());
  // memory stays O(boxes): a bounded number of cell entries per box
  EXPECT_LE(index.cell_count(), std::max<std::size_t>(std::size_t{1} << 16, 32 * boxes.size()));

  std::uniform_real_distribution<double> ux(0.0, c.arena.x);
  std::uniform_real_distribution<double> uy(0.0, c.arena.y);
  std::uniform_real_distribution<double> uz(0.0, c.arena.z);
  std::uniform_int_distribution<std::size_t> pick(0, boxes.size() - 1);
  std::uniform_real_distribution<double> near(-reach, reach);
  int checked = 0;
  for (int k = 0; k < 8000; ++k) {
    // half the points next to a box (within its reach), half anywhere
    Vec3 p{ux(rng), uy(rng), uz(rng)};
    if (k % 2 == 0) {
      const Box& b = index.boxes()[pick(rng)];
      p = {std::clamp(b.min.x + near(rng), 0.0, c.arena.x), std::clamp(b.min.y + near(rng), 0.0, c.arena.y),
           std::clamp(b.min.z + near(rng), 0.0, c.arena.z)};
    }
    const auto listed = index.Near(p);
    for (std::size_t id = 0; id < index.boxes().size(); ++id) {
      const Vec3 g = BoxGaps(index.boxes()[id], p);
      if (std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z) > reach) continue;
      ++checked;
      ASSERT_NE(std::find(listed.begin(), listed.end(), static_cast<std::int32_t>(id)), listed.end())
          << c.name << ": box " << id << " within reach of (" << p.x << ", " << p.y << ", " << p.z
          << ") is not listed";
    }
  }
  EXPECT_GT(checked, 2000);  // the test looked at many boxes in reach
}

INSTANTIATE_TEST_SUITE_P(
    Arenas, ObstacleIndexListsEveryBoxInReach,
    ::testing::Values(
        // a scenario-sized room: cells of the reach in every axis
        IndexCase{"room", {20.0, 12.0, 5.0}, 40, 0.8, false},
        // a wide flat forest (the bench's kind): coarse cells, the height not divided
        IndexCase{"flat_forest", {300.0, 300.0, 3.0}, 3000, 1.2, true},
        // a wide, low arena of small floating boxes, lower than two cells
        IndexCase{"low_slab", {200.0, 150.0, 1.2}, 2000, 0.3, false},
        // a tall tower: the vertical axis divided, the others narrow
        IndexCase{"tower", {6.0, 6.0, 120.0}, 300, 0.5, false}),
    [](const ::testing::TestParamInfo<IndexCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace triflock::sim
