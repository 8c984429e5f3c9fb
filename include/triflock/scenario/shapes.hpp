// Obstacle shapes of scenario format 1 and their expansion into boxes.
// Every height is measured from the arena floor (arena.min.z); see
// docs/scenario-format.md for the geometry.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "triflock/sim/config.hpp"
#include "triflock/sim/random.hpp"

namespace triflock::scenario {

using Vec2 = std::array<double, 2>;  // [x, y], m

// An axis-aligned wall centred on the segment from..to (which share x or y),
// `thickness` across it, from the floor up to floor + height.
struct WallShape {
  Vec2 from{};
  Vec2 to{};
  double height = 0;       // m
  double thickness = 0.1;  // m
};

// A top slab of thickness `top` whose upper face is at floor + height, over
// the footprint center +- size/2, and four square legs of side `leg` in the
// footprint's corners from the floor to the slab's underside.
struct TableShape {
  Vec2 center{};
  Vec2 size{};        // m, footprint [sx, sy]
  double height = 0;  // m, floor to the top face
  double top = 0.05;  // m, slab thickness
  double leg = 0.05;  // m, side of each square leg
};

// A square column of side `size` centred at `at`, from the floor up.
struct PillarShape {
  Vec2 at{};
  double size = 0;    // m
  double height = 0;  // m
};

// `count` pillars whose footprints lie in the rectangle min..max, at
// positions drawn from std::mt19937_64 (see ForestCandidates).
struct ForestShape {
  std::int32_t count = 0;
  Vec2 min{};
  Vec2 max{};
  double size = 0;                    // m, pillar side
  double height = 0;                  // m
  std::optional<std::uint64_t> seed;  // absent: DefaultForestSeed
};

sim::Box WallBox(const WallShape& wall, double floor_z);
// [0] the top slab, then the legs at (-x,-y), (+x,-y), (-x,+y), (+x,+y).
std::array<sim::Box, 5> TableBoxes(const TableShape& table, double floor_z);
sim::Box PillarBox(const PillarShape& pillar, double floor_z);

// Maps a raw 64-bit generator output to [0, 1): (bits >> 11) * 2^-53.
using sim::UnitFromBits;

// The forest's `count` candidate pillars in draw order. Pillar i uses the
// generator's outputs 2i (x) and 2i + 1 (y):
//   centre = min + size/2 + UnitFromBits(output) * (max - min - size)
// The loader then drops, in place, every candidate that would touch a start
// or goal point; the draws of the others do not change.
std::vector<sim::Box> ForestCandidates(const ForestShape& forest, std::uint64_t seed, double floor_z);

// The seed of a forest without `seed`: SplitMix64 of the scenario seed plus
// (obstacle_index + 1) * 0x9E3779B97F4A7C15, so --seed reshuffles such forests.
std::uint64_t DefaultForestSeed(std::uint64_t scenario_seed, std::size_t obstacle_index);

}  // namespace triflock::scenario
