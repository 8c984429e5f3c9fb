// Reading the scenario tree into a sim::WorldDef by the field lists of
// fields.hpp: every key's type and per-value constraints. What spans several
// keys is checked afterwards (resolve.hpp). Internal to the loader.
#pragma once

#include <cstddef>
#include <variant>
#include <vector>

#include "document.hpp"
#include "triflock/scenario/shapes.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::scenario::detail {

// One entry of `obstacles` as written, expanded to boxes once starts and
// goals are known (PlaceObstacles).
struct ParsedShape {
  std::size_t index = 0;  // in `obstacles`
  std::variant<sim::Box, WallShape, TableShape, PillarShape, ForestShape> shape;
};

// "box", "wall", ...: the key the shape was written under.
const char* ShapeName(const ParsedShape& shape);

// What parsing learns beyond the WorldDef's fields.
struct ParseState {
  std::vector<ParsedShape> shapes;
  bool lattice = true;  // swarm.formation absent or `lattice`
};

// Reads doc.root into `world` (`format` first: a file of another version
// fails on that, not on its keys) and fills `state`.
void ParseWorld(const Document& doc, ParseState& state, sim::WorldDef& world);

}  // namespace triflock::scenario::detail
