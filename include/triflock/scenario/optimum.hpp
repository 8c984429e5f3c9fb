// The reference path of a world (docs/worlds.md, "Reachability and the optimum"):
// the shortest six-direction path on a UAV's planner lattice that keeps a
// clearance from every obstacle box and every arena face.
//
// A lattice is anchored at a UAV's start: its nodes are anchor + step * (i, j, k)
// inside the arena. A node is blocked when it lies strictly inside a box grown
// by `clearance` on every side (the box's Minkowski sum with a cube, a little
// more cautious than the sphere), or closer than `clearance` to an arena face.
// Moves go to the six axis neighbours, each of length `step`, so a path's
// length is step times its number of moves and never less than the Manhattan
// distance of its ends. The search is A* with the Manhattan heuristic.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "triflock/sim/config.hpp"

namespace triflock::scenario {

class ClearanceGrid {
 public:
  // `boxes` are solid; the arena's faces are solid. step > 0, clearance >= 0.
  ClearanceGrid(const sim::ArenaDef& arena, std::span<const sim::Box> boxes, sim::Vec3 anchor, double step,
                double clearance);

  // Lattice node nearest to `p` (rounded on each axis); nullopt outside the lattice.
  std::optional<std::int64_t> NodeNear(sim::Vec3 p) const;
  bool Blocked(std::int64_t node) const { return blocked_[static_cast<std::size_t>(node)] != 0; }
  sim::Vec3 Position(std::int64_t node) const;

  // Moves of the shortest path between the nodes nearest to `from` and `to`;
  // nullopt when either is blocked or outside, or no path joins them.
  std::optional<std::int64_t> ShortestMoves(sim::Vec3 from, sim::Vec3 to) const;
  // The same in metres (moves * step).
  std::optional<double> ShortestPath(sim::Vec3 from, sim::Vec3 to) const;

  std::int64_t nx() const { return nx_; }
  std::int64_t ny() const { return ny_; }
  std::int64_t nz() const { return nz_; }
  double step() const { return step_; }

 private:
  std::int64_t Index(std::int64_t i, std::int64_t j, std::int64_t k) const { return (k * ny_ + j) * nx_ + i; }

  sim::Vec3 origin_;  // the node (0, 0, 0): the lowest lattice point inside the arena
  double step_ = 0.1;
  std::int64_t nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint8_t> blocked_;
};

// The clearance a world's reference paths keep: the controller's (core::ClearanceFor).
double ReferenceClearance(const sim::WorldDef& world);

struct Reachability {
  bool reachable = false;
  double leader_m = 0.0;  // UAV 0: start -> every waypoint in order -> the team goal (when reachable)
  std::string why;        // what is unreachable (when not)
};

// The leader's path through its waypoints on its own lattice, and for every
// individual goal of UAV i: UAV i's start -> its slot at the team goal (team
// goal + slot offset) -> its goal, on UAV i's lattice. `world` as loaded.
Reachability CheckReachability(const sim::WorldDef& world);

}  // namespace triflock::scenario
