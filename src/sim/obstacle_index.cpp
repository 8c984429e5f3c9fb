#include "obstacle_index.hpp"

#include <algorithm>
#include <cmath>

namespace triflock::sim {

namespace {
constexpr std::int64_t kMinCells = std::int64_t{1} << 16;  // small worlds: cells of the reach
constexpr std::int64_t kCellsPerBox = 32;                  // large worlds: cells grow with the boxes
constexpr std::int64_t kMaxCells = std::int64_t{1} << 22;  // bounds the index's memory
}  // namespace

ObstacleIndex::ObstacleIndex(std::vector<Box> boxes, const ArenaDef& arena, double reach)
    : boxes_(std::move(boxes)) {
  const Vec3 size = arena.max - arena.min;
  const std::int64_t budget =
      std::min(kMaxCells, std::max(kMinCells, kCellsPerBox * static_cast<std::int64_t>(boxes_.size())));
  // cells about the sensing reach, coarser when the arena would need too many;
  // an axis shorter than two cells (the height of a wide, flat arena) is not
  // divided, so the budget goes to the axes that are
  double cell = std::max(reach, 1e-3);
  auto cells_along = [&](int a) { return size[a] < 2.0 * cell ? 1.0 : std::max(1.0, std::ceil(size[a] / cell)); };
  for (;;) {
    // counted in double first: a huge arena must not overflow the integers
    double total = 1.0;
    for (int a = 0; a < 3; ++a) total *= cells_along(a);
    if (total <= static_cast<double>(budget)) break;
    cell *= 1.25;
  }
  std::int32_t dims[3];
  double inv_cell[3];
  for (int a = 0; a < 3; ++a) {
    dims[a] = static_cast<std::int32_t>(cells_along(a));
    inv_cell[a] = 1.0 / cell;
  }
  frame_ = GridFrame(arena.min, inv_cell, dims);
  const std::size_t cells = frame_.cells();
  // boxes in the order of their cells (row-major, by the cell of the box's
  // centre, in their given order within a cell): boxes near each other in
  // space are near each other in memory, as are the UAVs that fly past them
  // (ids are this index's own)
  {
    std::vector<Box> sorted(boxes_.size());
    grid_.Sort(
        cells, boxes_.size(),
        [&](std::size_t i) {
          const Box& b = boxes_[i];
          return frame_.CellOf(0.5 * (b.min.x + b.max.x), 0.5 * (b.min.y + b.max.y), 0.5 * (b.min.z + b.max.z));
        },
        [&](std::size_t k, std::size_t i) { sorted[k] = boxes_[i]; });
    boxes_ = std::move(sorted);
  }
  // each box in every cell of its reach-expanded cell range; the range uses
  // the query's own (monotone) cell function, so a point within reach of a
  // box always falls in a cell that lists it
  grid_ = CellGrid();
  grid_.Bucket(cells, boxes_.size(), [&](std::size_t i, auto&& add) {
    const Box& b = boxes_[i];
    std::int32_t lo[3];
    std::int32_t hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = frame_.Index(b.min[a] - reach, a);
      hi[a] = frame_.Index(b.max[a] + reach, a);
    }
    for (std::int32_t z = lo[2]; z <= hi[2]; ++z) {
      for (std::int32_t y = lo[1]; y <= hi[1]; ++y) {
        const std::size_t row = frame_.Row(z, y);
        for (std::int32_t x = lo[0]; x <= hi[0]; ++x) add(row + static_cast<std::size_t>(x));
      }
    }
  });
}

}  // namespace triflock::sim
