// Damaged scenarios either load or fail with a ScenarioError that has a
// position: never another exception, never a crash.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario {
namespace {

constexpr const char* kBase =
    "format: triflock/1\n"
    "seed: 3\n"
    "sim: {dt: 0.02, max_time: 60}\n"
    "arena: {min: [-5, -4, 0], max: [14, 4, 3]}\n"
    "sensors: {range: 0.5, fov_deg: 45}\n"
    "swarm:\n"
    "  count: 4\n"
    "  formation:\n"
    "    - {leader: 0, side: left}\n"
    "    - {leader: 0, side: right}\n"
    "    - {leader: 1, side: left}\n"
    "mission:\n"
    "  waypoints: [[6, 0, 1.2], [12, 0, 1.2]]\n"
    "  individual:\n"
    "    - {uav: 3, goal: [12, 2, 0.5]}\n"
    "obstacles:\n"
    "  - box: {min: [4, -1, 0], max: [5, 1, 2]}\n"
    "  - table: {center: [9, 2], size: [1.2, 0.8], height: 0.75}\n"
    "  - forest: {count: 20, min: [2, -3], max: [10, 3], size: 0.2, height: 3}\n";

TEST(ScenarioRobustness, MutatedScenariosFailCleanly) {
  const char* tokens[] = {"[",       "]",    "{",         "}",      ":", ",",      "- ",    " ",  "\n",  "*a",
                          "&a ",     "1e9",  "-1",        ".nan",   "0", "x",      "'",     "\"", "#",   "  ",
                          "lattice", "left", "[1, 2, 3]", "{a: 1}", "~", "!!str ", "---\n", "? ", "|\n", "100000000000",
                          "\t",      "\xc3"};
  std::mt19937_64 random(20240601);
  int loaded = 0;
  for (int iteration = 0; iteration < 3000; ++iteration) {
    std::string text = kBase;
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = random() % (text.size() + 1);
      switch (random() % 3) {
        case 0: text.insert(at, tokens[random() % std::size(tokens)]); break;
        case 1: text.erase(at, random() % 6); break;
        default:
          if (at < text.size()) text[at] = static_cast<char>(32 + random() % 95);
      }
    }
    try {
      LoadScenarioText(text, "mutated.yaml");
      ++loaded;
    } catch (const ScenarioError& error) {
      EXPECT_GE(error.line, 1) << error.what() << "\n" << text;
      EXPECT_GE(error.column, 1) << error.what() << "\n" << text;
    } catch (const std::exception& error) {
      ADD_FAILURE() << "not a ScenarioError: " << error.what() << "\n" << text;
    }
  }
  EXPECT_GT(loaded, 0);  // some mutations are harmless (a comment, a space)
}

ScenarioError Rejected(const std::string& text) {
  try {
    LoadScenarioText(text, "limits.yaml");
  } catch (const ScenarioError& error) {
    return error;
  }
  ADD_FAILURE() << "loaded, but must be rejected";
  return ScenarioError("", 0, 0, "", "");
}

TEST(ScenarioRobustness, FlowNestingIsLimitedOnTheText) {
  const std::string deep = std::string("format: triflock/1\nname: ") + std::string(200000, '[');
  const ScenarioError error = Rejected(deep);
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.column, 7 + kMaxNesting);  // the first bracket too many
  EXPECT_EQ(error.message, "lists and mappings nested deeper than 64 levels");
  // at the limit (the root mapping is a level) the text passes, and fails later on the key
  const std::size_t levels = kMaxNesting - 1;
  const std::string ok = "format: triflock/1\nname: " + std::string(levels, '[') + std::string(levels, ']');
  EXPECT_EQ(Rejected(ok).key, "name");
  // brackets in quotes, comments and plain scalars do not count
  const std::string quoted = "format: triflock/1\nname: \"" + std::string(100, '[') + "\" # " + std::string(100, '{') +
                             "\nseed: 'it''s " + std::string(100, '[') + "'\nx: a" + std::string(100, '[') + "\n";
  EXPECT_EQ(Rejected(quoted).key, "x");  // unknown: the text check let every line through
}

TEST(ScenarioRobustness, BlockNestingIsLimited) {
  std::string text = "format: triflock/1\n";
  for (int level = 0; level < 100; ++level) text += std::string(static_cast<std::size_t>(level) * 2, ' ') + "a:\n";
  const ScenarioError error = Rejected(text);
  EXPECT_EQ(error.message, "lists and mappings nested deeper than 64 levels");
  EXPECT_EQ(Rejected(std::string("format: triflock/1\nx:\n  ") + [] {
              std::string dashes;
              for (int k = 0; k < 5000; ++k) dashes += "- ";
              return dashes;
            }() + "1\n")
                .message,
            "lists and mappings nested deeper than 64 levels");
}

TEST(ScenarioRobustness, NodeCountIsLimited) {
  std::string text = "format: triflock/1\nobstacles: [";
  text.reserve(static_cast<std::size_t>(kMaxYamlNodes) * 3 + 64);
  for (std::int64_t k = 0; k < kMaxYamlNodes; ++k) text += "1, ";
  text += "1]\n";
  const ScenarioError error = Rejected(text);
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.message, "more than 2000000 YAML nodes; a scenario is not that large");
}

TEST(ScenarioRobustness, OversizedTextIsRefusedUnparsed) {
  const ScenarioError error = Rejected(std::string(kMaxScenarioBytes + 1, '['));
  EXPECT_EQ(error.line, 1);
  EXPECT_EQ(error.column, 1);
  EXPECT_EQ(error.message, "too large: a scenario is at most 64 MiB");
}

TEST(ScenarioRobustness, HugeLatticeOutsideTheArenaFailsFromItsExtent) {
  // a count in range but absurd for the arena fails at once, at swarm.count
  const ScenarioError error = Rejected(
      "format: triflock/1\n"
      "arena: {min: [-1, -1, 0], max: [20, 1, 3]}\n"
      "swarm: {count: 10000000}\n"
      "mission: {goal: [15, 0, 1.2]}\n");
  EXPECT_EQ(error.key, "swarm.count");
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 16);
  // the extent is exact: an arena fitted to the slots loads; 1 mm less on any face does not
  // (a last row of 1332 UAVs, short of the 1571 of a full one; and a full last row)
  for (const int count : {1234567, 1571 * 1572 / 2}) {
    SCOPED_TRACE(count);
    const std::string head = fmt::format(
        "format: triflock/1\n"
        "swarm: {{count: {}, leader_start: [0.5, 0.25, 1.5], spacing: 0.8, half_angle_deg: 35}}\n"
        "mission: {{goal: [0.5, 0.25, 1.5]}}\n",
        count);
    const sim::WorldDef wide =
        LoadScenarioText(head + "arena: {min: [-2000, -2000, 0], max: [10, 2000, 3]}\n", "w.yaml");
    sim::Vec3 lo = wide.swarm.leader_start;
    sim::Vec3 hi = lo;
    for (const sim::Vec3& p : StartPositions(wide)) {
      for (int axis = 0; axis < 3; ++axis) {
        lo[axis] = std::min(lo[axis], p[axis]);
        hi[axis] = std::max(hi[axis], p[axis]);
      }
    }
    const double margin = wide.uav.radius + 1e-9;
    const auto arena = [&](int shrink_axis, int shrink_side) {
      sim::Vec3 min{lo.x - margin, lo.y - margin, 0};
      sim::Vec3 max{hi.x + margin, hi.y + margin, 3};
      if (shrink_side < 0) min[shrink_axis] += 1e-3;
      if (shrink_side > 0) max[shrink_axis] -= 1e-3;
      return fmt::format("arena: {{min: [{}, {}, {}], max: [{}, {}, {}]}}\n", min.x, min.y, min.z, max.x, max.y,
                         max.z);
    };
    EXPECT_EQ(LoadScenarioText(head + arena(0, 0), "fit.yaml").swarm.count, count);
    for (int axis = 0; axis < 2; ++axis) {
      for (int side : {-1, 1}) {
        EXPECT_EQ(Rejected(head + arena(axis, side)).key, "swarm.count") << "axis " << axis << " side " << side;
      }
    }
  }
}

TEST(ScenarioRobustness, DirectoryIsNotAScenario) {
  try {
    LoadScenarioFile(std::filesystem::path(TRIFLOCK_SOURCE_DIR) / "tests");
    FAIL() << "a directory loaded";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.line, 0);
  }
}

TEST(ScenarioRobustness, LargeLatticeLoads) {
  // 100 000 UAVs: the lattice, its slots and the start checks scale linearly
  const sim::WorldDef world = LoadScenarioText(
      "format: triflock/1\n"
      "arena: {min: [-400, -300, 0], max: [20, 300, 3]}\n"
      "swarm: {count: 100000, leader_start: [0, 0, 1.2]}\n"
      "mission: {goal: [15, 0, 1.2]}\n"
      "obstacles:\n"
      "  - forest: {count: 20000, min: [-390, -250], max: [10, 250], size: 0.2, height: 3, seed: 2}\n",
      "large.yaml");
  EXPECT_EQ(world.swarm.formation.size(), 99999u);
  EXPECT_GT(world.obstacles.size(), 10000u);
  EXPECT_EQ(StartPositions(world).size(), 100000u);
}

}  // namespace
}  // namespace triflock::scenario
