#include "triflock/sim/obstacle_index.hpp"

#include <algorithm>
#include <cmath>

namespace triflock::sim {

namespace {
constexpr std::int64_t kMinCells = std::int64_t{1} << 16;  // small worlds: cells of the reach
constexpr std::int64_t kCellsPerBox = 32;                  // large worlds: cells grow with the boxes
constexpr std::int64_t kMaxCells = std::int64_t{1} << 22;  // bounds the index's memory
}  // namespace

ObstacleIndex::ObstacleIndex(std::vector<Box> boxes, const ArenaDef& arena, double reach)
    : boxes_(std::move(boxes)), origin_(arena.min) {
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
  for (int a = 0; a < 3; ++a) dims_[a] = static_cast<std::int32_t>(cells_along(a));
  inv_cell_ = 1.0 / cell;
  // boxes in the order of their cells (row-major, by the cell of the box's
  // centre): boxes near each other in space are near each other in memory,
  // as are the UAVs that fly past them (ids are this index's own)
  {
    std::vector<std::pair<std::int64_t, std::size_t>> order(boxes_.size());
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      const Box& b = boxes_[i];
      order[i] = {CellOf(Vec3{0.5 * (b.min.x + b.max.x), 0.5 * (b.min.y + b.max.y), 0.5 * (b.min.z + b.max.z)}), i};
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Box> sorted(boxes_.size());
    for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = boxes_[order[i].second];
    boxes_ = std::move(sorted);
  }
  const std::int64_t cells = std::int64_t{dims_[0]} * dims_[1] * dims_[2];
  start_.assign(static_cast<std::size_t>(cells) + 1, 0);
  // two passes (count, fill) over each box's reach-expanded cell range; the
  // range uses the query's own (monotone) cell function, so a point within
  // reach of a box always falls in a cell that lists it
  auto for_cells = [&](const Box& b, auto&& fn) {
    std::int32_t lo[3];
    std::int32_t hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = Index(b.min[a] - reach, a);
      hi[a] = Index(b.max[a] + reach, a);
    }
    for (std::int32_t z = lo[2]; z <= hi[2]; ++z) {
      for (std::int32_t y = lo[1]; y <= hi[1]; ++y) {
        for (std::int32_t x = lo[0]; x <= hi[0]; ++x) {
          fn((std::int64_t{z} * dims_[1] + y) * dims_[0] + x);
        }
      }
    }
  };
  for (const Box& b : boxes_) for_cells(b, [&](std::int64_t c) { ++start_[static_cast<std::size_t>(c) + 1]; });
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  ids_.resize(static_cast<std::size_t>(start_.back()));
  std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    for_cells(boxes_[i], [&](std::int64_t c) {
      ids_[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = static_cast<std::int32_t>(i);
    });
  }
}

}  // namespace triflock::sim
