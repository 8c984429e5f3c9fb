// Scenario format 1 (docs/scenario-format.md): load a YAML
// scenario into a sim::WorldDef, apply command-line overrides, validate it,
// and write the fully resolved scenario back out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "triflock/sim/config.hpp"
#include "triflock/sim/world.hpp"  // sim::StartPositions, sim::FormationLinks of a loaded world

namespace triflock::scenario {

inline constexpr std::string_view kFormatVersion = "triflock/1";

// Limits on the text itself, so that hostile input (a huge file, brackets
// nested a million deep, millions of nodes) is refused before it costs time
// or memory. Scenarios people write are a few kilobytes; a resolved scenario
// of a 100 000-UAV lattice is about 3 MB and 600 000 nodes.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{64} << 20;  // larger files are not read
inline constexpr int kMaxNesting = 64;                                    // mappings and lists inside each other
inline constexpr std::int64_t kMaxYamlNodes = 2'000'000;                  // scalars, lists and mappings

// A user-input error. what() is "FILE:LINE:COLUMN: KEY: MESSAGE", e.g.
//   table.yaml:14:9: swarm.spacing: must exceed sensors.range (0.5)
// The "KEY: " part is left out when the key is empty (broken YAML, an empty
// file), and ":LINE:COLUMN" when the error has no position (line 0: a file
// that cannot be read). Errors in a --set override name the file "--set",
// line 1 and the column within the override text.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key, std::string message);

  std::string file;     // as given to the loader, or "--set"
  int line = 0;         // 1-based; 0 = no position
  int column = 0;       // 1-based
  std::string key;      // key path: "swarm.spacing", "obstacles[2].wall.height"; may be empty
  std::string message;  // what is wrong, without the location
};

struct LoadOptions {
  // "key.path=value" overrides (the command line's --set), applied in order
  // before validation; the value is YAML ("15", "[4, 2, 2]", "{dt: 0.01}").
  // A path component may index a list: "obstacles[0].box.min" or "obstacles.0.box.min".
  std::vector<std::string> overrides;
  std::optional<std::uint64_t> seed;  // the command line's --seed: replaces `seed`
};

// Reads, overrides and validates a scenario; throws ScenarioError.
sim::WorldDef LoadScenarioFile(const std::filesystem::path& path, const LoadOptions& options = {});
// The same from text; `file_name` names the source in errors and gives the
// default `name` (its stem).
sim::WorldDef LoadScenarioText(std::string_view text, std::string_view file_name, const LoadOptions& options = {});

// Every value used, as a format-1 scenario that loads back to an identical
// WorldDef: doubles printed shortest-round-trip, obstacles as `box:` entries,
// the formation as an explicit list, `starts` only when given. Deterministic bytes.
std::string ResolvedYaml(const sim::WorldDef& world);

}  // namespace triflock::scenario
