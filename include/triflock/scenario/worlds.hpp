// Random worlds for measuring a controller on many flights (docs/worlds.md):
// pure functions from a seed to format-1 scenario text and its metadata.
//
// Every world is loaded with the project's own loader (LoadScenarioText) and
// checked for reachability with clearance (optimum.hpp) before it is kept;
// an invalid or unreachable draw is replaced by the next draw of the same
// world. The same options give the same bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace triflock::scenario {

// The obstacle courses; docs/worlds.md describes each.
enum class WorldKind : std::uint8_t {
  kForest,     // pillar forests, 0.05 - 0.4 pillars per m^2
  kWalls,      // full-height walls across the arena with gaps
  kSlabs,      // full-width partitions to pass over (or hanging ones to pass under)
  kCeilings,   // a lower level closed at its far end, left through openings in its ceiling
  kCups,       // Pi-shaped dead ends open toward the swarm
  kCorridors,  // a channel through a wall, or a zigzag of staggered walls
  kTables,     // tables: a top on four legs
  kBoxes,      // boxes standing on the floor and floating
  kMix,        // two or three sections of different kinds
};

inline constexpr WorldKind kAllWorldKinds[] = {WorldKind::kForest,   WorldKind::kWalls,     WorldKind::kSlabs,
                                               WorldKind::kCeilings, WorldKind::kCups,      WorldKind::kCorridors,
                                               WorldKind::kTables,   WorldKind::kBoxes,     WorldKind::kMix};

std::string_view WorldKindName(WorldKind kind);
// "forest", "walls", ...; throws std::invalid_argument naming the known kinds.
WorldKind ParseWorldKind(std::string_view name);

struct WorldsOptions {
  int count = 10;
  std::uint64_t seed = 1;
  std::vector<int> uavs = {3, 5, 15, 100, 1000};  // swarm sizes, drawn with weights favouring the smaller
  std::vector<WorldKind> kinds = {std::begin(kAllWorldKinds), std::end(kAllWorldKinds)};
};

struct GeneratedWorld {
  std::string name;      // file stem and scenario name, e.g. "w0003-walls-15"
  int uavs = 0;
  WorldKind kind = WorldKind::kForest;
  double optimum_m = 0;  // the leader's shortest clearance-keeping path (optimum.hpp)
  int draws = 0;         // how many draws it took (1 = the first was valid and reachable)
  std::string text;      // the format-1 scenario
};

// World `index` of a batch: deterministic in (seed, index, uavs, kinds).
GeneratedWorld GenerateWorld(const WorldsOptions& options, int index);
// Worlds 0 .. count - 1.
std::vector<GeneratedWorld> GenerateWorlds(const WorldsOptions& options);
// worlds.csv: "name,uavs,kind,optimum_m" and one row a world.
std::string WorldsCsv(const std::vector<GeneratedWorld>& worlds);
// Generates the batch into `dir` (created): <name>.yaml for each world, then
// worlds.csv. `on_world` (may be empty) is called after each world is written.
std::vector<GeneratedWorld> WriteWorlds(const WorldsOptions& options, const std::filesystem::path& dir,
                                        const std::function<void(const GeneratedWorld&, int)>& on_world = {});

}  // namespace triflock::scenario
