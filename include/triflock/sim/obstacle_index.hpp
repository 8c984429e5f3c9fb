// Uniform grid over the arena: each cell lists the boxes within `reach` of it,
// so one cell lookup gives every box a UAV in that cell can sense or touch.
// Query cost is O(1) in the number of obstacles for a bounded local density.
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

  std::span<const std::int32_t> Near(Vec3 p) const;
  const std::vector<Box>& boxes() const { return boxes_; }
  double cell_m() const { return cell_; }
  std::size_t cell_count() const { return start_.empty() ? 0 : start_.size() - 1; }

 private:
  std::int64_t CellOf(Vec3 p) const;

  std::vector<Box> boxes_;
  Vec3 origin_;
  double cell_ = 1.0;
  std::int32_t dims_[3] = {1, 1, 1};
  std::vector<std::int32_t> start_;  // CSR offsets, one per cell plus one
  std::vector<std::int32_t> ids_;
};

}  // namespace triflock::sim
