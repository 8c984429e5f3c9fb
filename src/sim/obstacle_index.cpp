#include "triflock/sim/obstacle_index.hpp"

#include <algorithm>
#include <cmath>

namespace triflock::sim {

namespace {
constexpr std::int64_t kMaxCells = std::int64_t{1} << 22;  // bounds the index's memory
}

ObstacleIndex::ObstacleIndex(std::vector<Box> boxes, const ArenaDef& arena, double reach)
    : boxes_(std::move(boxes)), origin_(arena.min) {
  const Vec3 size = arena.max - arena.min;
  // cells about the sensing reach, coarser when the arena would need too many
  cell_ = std::max(reach, 1e-3);
  for (;;) {
    std::int64_t total = 1;
    for (int a = 0; a < 3; ++a) {
      dims_[a] = static_cast<std::int32_t>(std::max(1.0, std::ceil(size[a] / cell_)));
      total *= dims_[a];
    }
    if (total <= kMaxCells) break;
    cell_ *= 1.25;
  }
  const std::int64_t cells = std::int64_t{dims_[0]} * dims_[1] * dims_[2];
  start_.assign(static_cast<std::size_t>(cells) + 1, 0);
  // two passes (count, fill) over each box's reach-expanded cell range
  auto for_cells = [&](const Box& b, auto&& fn) {
    std::int32_t lo[3];
    std::int32_t hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<std::int32_t>(std::floor((b.min[a] - reach - origin_[a]) / cell_));
      hi[a] = static_cast<std::int32_t>(std::floor((b.max[a] + reach - origin_[a]) / cell_));
      lo[a] = std::clamp(lo[a], 0, dims_[a] - 1);
      hi[a] = std::clamp(hi[a], 0, dims_[a] - 1);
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
    for_cells(boxes_[i], [&](std::int64_t c) { ids_[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = static_cast<std::int32_t>(i); });
  }
}

std::int64_t ObstacleIndex::CellOf(Vec3 p) const {
  std::int64_t idx[3];
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor((p[a] - origin_[a]) / cell_);
    idx[a] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::clamp(f, -1.0, 1e9)), 0, dims_[a] - 1);
  }
  return (idx[2] * dims_[1] + idx[1]) * dims_[0] + idx[0];
}

std::span<const std::int32_t> ObstacleIndex::Near(Vec3 p) const {
  if (start_.empty()) return {};
  const auto c = static_cast<std::size_t>(CellOf(p));
  return {ids_.data() + start_[c], static_cast<std::size_t>(start_[c + 1] - start_[c])};
}

}  // namespace triflock::sim
