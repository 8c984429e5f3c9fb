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

#include "triflock/sim/config.hpp"

namespace triflock::sim {

class ObstacleIndex {
 public:
  ObstacleIndex() = default;
  // `reach`: m, how far from a cell a box may be and still be listed in it.
  ObstacleIndex(std::vector<Box> boxes, const ArenaDef& arena, double reach);

  // Ids of (at least) every box within `reach` of p.
  std::span<const std::int32_t> Near(Vec3 p) const {
    if (start_.empty()) return {};
    const auto c = static_cast<std::size_t>(CellOf(p));
    return {ids_.data() + start_[c], static_cast<std::size_t>(start_[c + 1] - start_[c])};
  }
  // the boxes, in the index's own order (ids of Near)
  const std::vector<Box>& boxes() const { return boxes_; }
  std::size_t cell_count() const { return start_.empty() ? 0 : start_.size() - 1; }

 private:
  // cell index along one axis, clamped into the grid (monotone in v)
  std::int32_t Index(double v, int axis) const {
    const double f = (v - origin_[axis]) * inv_cell_;
    if (!(f >= 0.0)) return 0;
    if (f >= static_cast<double>(dims_[axis] - 1)) return dims_[axis] - 1;
    return static_cast<std::int32_t>(f);
  }
  std::int64_t CellOf(Vec3 p) const {
    // a flat arena's height is one cell: no z index to compute
    const std::int64_t z = dims_[2] > 1 ? Index(p.z, 2) : 0;
    return (z * dims_[1] + Index(p.y, 1)) * dims_[0] + Index(p.x, 0);
  }

  std::vector<Box> boxes_;
  Vec3 origin_;
  double inv_cell_ = 1.0;
  std::int32_t dims_[3] = {1, 1, 1};
  std::vector<std::int32_t> start_;  // CSR offsets, one per cell plus one
  std::vector<std::int32_t> ids_;
};

}  // namespace triflock::sim
