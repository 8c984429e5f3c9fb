// The checks that span several keys, run once every value is parsed: the
// formation tree, and starts, goals and obstacles in the arena
// (docs/scenario-format.md). Internal to the loader.
#pragma once

#include <cstdint>

#include "document.hpp"
#include "parse.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::scenario::detail {

// Checks swarm.formation (a tree rooted at UAV 0, each leader with at most
// one follower per side) and fills it in for a lattice (src/scenario/formation.cpp).
void ResolveFormation(const Document& doc, bool lattice, sim::WorldDef& world);

// Lattices larger than this are first checked against the arena from their
// extent alone (CheckLatticeFits); smaller swarms get the per-UAV message.
inline constexpr std::int32_t kQuickLatticeCheck = 1'000'000;  // UAVs

// Fails unless the lattice of swarm.count UAVs behind swarm.leader_start fits
// in the arena, at least uav.radius from its faces (src/scenario/placement.cpp).
void CheckLatticeFits(const Document& doc, const sim::WorldDef& world);

// Checks that every start and goal lies inside the arena and expands the
// parsed shapes into world.obstacles, each clear of every start and goal
// (a forest leaves out the pillars that are not) (src/scenario/placement.cpp).
void PlaceStartsAndObstacles(const Document& doc, const ParseState& state, bool has_goal, sim::WorldDef& world);

}  // namespace triflock::scenario::detail
