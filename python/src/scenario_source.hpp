// A loaded scenario as the Python module keeps it: the validated WorldDef and
// where it came from (a file or a text, and its overrides), so that a seed can
// be given later and the scenario loaded again with it, as the command line's
// --seed does (a seed can move generated obstacles, so it is applied before
// validation).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "triflock/scenario/scenario.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::python {

struct ScenarioSource {
  bool is_file = true;
  std::string path_or_text;
  std::string file_name;  // a text's name in errors
  std::vector<std::string> overrides;
  std::optional<std::uint64_t> seed;
  sim::WorldDef def;

  // the scenario loaded again with `seed` (none: as it is)
  sim::WorldDef WithSeed(std::optional<std::uint64_t> other) const;
};

ScenarioSource LoadSource(bool is_file, std::string path_or_text, std::vector<std::string> overrides,
                          std::optional<std::uint64_t> seed);

}  // namespace triflock::python
