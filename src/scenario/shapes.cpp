#include "triflock/scenario/shapes.hpp"

#include <algorithm>
#include <random>

namespace triflock::scenario {

sim::Box WallBox(const WallShape& wall, double floor_z) {
  const double half = wall.thickness / 2;
  const double top = floor_z + wall.height;
  if (wall.from[0] == wall.to[0]) {  // runs along y
    return {{wall.from[0] - half, std::min(wall.from[1], wall.to[1]), floor_z},
            {wall.from[0] + half, std::max(wall.from[1], wall.to[1]), top}};
  }
  return {{std::min(wall.from[0], wall.to[0]), wall.from[1] - half, floor_z},
          {std::max(wall.from[0], wall.to[0]), wall.from[1] + half, top}};
}

std::array<sim::Box, 5> TableBoxes(const TableShape& table, double floor_z) {
  const double x0 = table.center[0] - table.size[0] / 2;
  const double x1 = table.center[0] + table.size[0] / 2;
  const double y0 = table.center[1] - table.size[1] / 2;
  const double y1 = table.center[1] + table.size[1] / 2;
  const double top_face = floor_z + table.height;
  const double underside = top_face - table.top;
  std::array<sim::Box, 5> boxes;
  boxes[0] = {{x0, y0, underside}, {x1, y1, top_face}};
  // legs in the footprint's corners: (-x,-y), (+x,-y), (-x,+y), (+x,+y)
  for (int corner = 0; corner < 4; ++corner) {
    const bool high_x = (corner & 1) != 0;
    const bool high_y = (corner & 2) != 0;
    const double lx = high_x ? x1 - table.leg : x0;
    const double ly = high_y ? y1 - table.leg : y0;
    boxes[1 + corner] = {{lx, ly, floor_z}, {high_x ? x1 : x0 + table.leg, high_y ? y1 : y0 + table.leg, underside}};
  }
  return boxes;
}

sim::Box PillarBox(const PillarShape& pillar, double floor_z) {
  const double half = pillar.size / 2;
  return {{pillar.at[0] - half, pillar.at[1] - half, floor_z},
          {pillar.at[0] + half, pillar.at[1] + half, floor_z + pillar.height}};
}

std::vector<sim::Box> ForestCandidates(const ForestShape& forest, std::uint64_t seed, double floor_z) {
  std::mt19937_64 generator(seed);
  std::vector<sim::Box> pillars;
  pillars.reserve(static_cast<std::size_t>(std::max(forest.count, 0)));
  const double free_x = forest.max[0] - forest.min[0] - forest.size;
  const double free_y = forest.max[1] - forest.min[1] - forest.size;
  for (std::int32_t i = 0; i < forest.count; ++i) {
    const double ux = UnitFromBits(generator());
    const double uy = UnitFromBits(generator());
    PillarShape pillar;
    pillar.at = {forest.min[0] + forest.size / 2 + ux * free_x, forest.min[1] + forest.size / 2 + uy * free_y};
    pillar.size = forest.size;
    pillar.height = forest.height;
    pillars.push_back(PillarBox(pillar, floor_z));
  }
  return pillars;
}

std::uint64_t DefaultForestSeed(std::uint64_t scenario_seed, std::size_t obstacle_index) {
  // SplitMix64 (Steele, Lea, Flood 2014): one step from the scenario seed
  // (SplitMix64 adds the last 0x9E3779B97F4A7C15 itself)
  return sim::SplitMix64(scenario_seed + static_cast<std::uint64_t>(obstacle_index) * 0x9E3779B97F4A7C15ULL);
}

}  // namespace triflock::scenario
