// Uniform grid over the arena: each cell lists the boxes within `reach` of it,
// so one cell lookup gives every box a UAV in that cell can sense or touch.
// Query cost is O(1) in the number of obstacles for a bounded local density:
// the cell is about the reach, coarser when the arena is large and the boxes
// few (the grid never has many more cells than boxes), so its memory is
// O(boxes) too.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "triflock/sim/cell_grid.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::sim {

class ObstacleIndex {
 public:
  ObstacleIndex() = default;
  // `reach`: m, how far from a cell a box may be and still be listed in it.
  ObstacleIndex(std::vector<Box> boxes, const ArenaDef& arena, double reach);

  // Ids of (at least) every box within `reach` of p.
  std::span<const std::int32_t> Near(Vec3 p) const {
    if (grid_.cell_count() == 0) return {};
    return grid_.Cell(frame_.CellOf(p));
  }
  // the boxes, in the index's own order (ids of Near)
  const std::vector<Box>& boxes() const { return boxes_; }
  std::size_t cell_count() const { return grid_.cell_count(); }

 private:
  std::vector<Box> boxes_;
  GridFrame frame_;  // over the arena, cells of the same size along every axis
  CellGrid grid_;    // each cell's boxes
};

}  // namespace triflock::sim
