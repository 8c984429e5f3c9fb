// Ids bucketed into the cells of a uniform grid, in compressed sparse row
// form: one counting sort (count per cell, prefix sums, scatter) lays the ids
// out cell by cell, ascending within each cell, so the ids of a cell, and of a
// run of consecutive cells, are one run of memory. GridFrame maps positions to
// the cells of a row-major grid (x fastest, then y, then z). The obstacle
// index, the UAV grid and the bench world's pillar lookup are built on these.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "triflock/core/assert.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::sim {

// A uniform, row-major grid of dims[0] x dims[1] x dims[2] cells (x fastest,
// then y, then z) from `origin`, 1 / inv_cell[a] wide along axis a (inv_cell
// 0: the axis is one cell). The cell index along an axis is monotone in the
// position and clamped into the grid: NaN and every position below the origin
// give 0, every position past the last cell's start dims - 1.
class GridFrame {
 public:
  GridFrame() = default;
  GridFrame(Vec3 origin, const double (&inv_cell)[3], const std::int32_t (&dims)[3]) : origin_(origin) {
    for (int a = 0; a < 3; ++a) {
      inv_cell_[a] = inv_cell[a];
      dims_[a] = dims[a];
      last_[a] = static_cast<double>(dims[a] - 1);
    }
  }

  std::int32_t dims(int axis) const { return dims_[axis]; }
  std::size_t cells() const {
    return static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(dims_[2]);
  }
  // the cell index of position v along `axis`
  std::int32_t Index(double v, int axis) const {
    const double f = (v - origin_[axis]) * inv_cell_[axis];
    if (!(f >= 0.0)) return 0;
    if (f >= last_[axis]) return dims_[axis] - 1;
    return static_cast<std::int32_t>(f);
  }
  // the first cell of row (y, z)
  std::size_t Row(std::int32_t z, std::int32_t y) const {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_[1]) + static_cast<std::size_t>(y)) *
           static_cast<std::size_t>(dims_[0]);
  }
  // the cell of (x, y, z) (for grids of fewer than 2^32 cells)
  std::uint32_t CellOf(double x, double y, double z) const {
    const auto cx = static_cast<std::uint32_t>(Index(x, 0));
    const auto cy = static_cast<std::uint32_t>(Index(y, 1));
    // a flat grid's height is one cell: no z index to compute
    const auto cz = dims_[2] > 1 ? static_cast<std::uint32_t>(Index(z, 2)) : 0u;
    return (cz * static_cast<std::uint32_t>(dims_[1]) + cy) * static_cast<std::uint32_t>(dims_[0]) + cx;
  }
  std::uint32_t CellOf(Vec3 p) const { return CellOf(p.x, p.y, p.z); }

 private:
  Vec3 origin_;
  double inv_cell_[3] = {1.0, 1.0, 1.0};
  double last_[3] = {0.0, 0.0, 0.0};  // dims - 1: the clamp, converted once
  std::int32_t dims_[3] = {1, 1, 1};
};

class CellGrid {
 public:
  // Ids 0 .. n - 1 into `cells` cells, one cell each: cell_of(i) (< cells).
  // place(k, i) is called once for each id i with its slot k in ids(), so a
  // caller can lay out data of its own in the same order.
  template <class CellOf, class Place>
  void Sort(std::size_t cells, std::size_t n, CellOf&& cell_of, Place&& place);
  template <class CellOf>
  void Sort(std::size_t cells, std::size_t n, CellOf&& cell_of) {
    Sort(cells, n, cell_of, [](std::size_t, std::size_t) {});
  }
  // Ids 0 .. n - 1 into `cells` cells, any number of cells each:
  // for_cells(i, add) calls add(c) once for each cell c of id i. It is called
  // twice for each id (count, then place) and must add the same cells both
  // times, in any order.
  template <class ForCells>
  void Bucket(std::size_t cells, std::size_t n, ForCells&& for_cells);
  // Room for up to `cells` cells and n ids (Sort: n ids), so that rebuilding
  // within those sizes never allocates.
  void Reserve(std::size_t cells, std::size_t n) {
    if (start_.size() < cells + 1) start_.resize(cells + 1);
    if (ids_.size() < n) ids_.resize(n);
    if (cell_.size() < n) cell_.resize(n);
  }

  std::size_t cell_count() const { return cells_; }
  // the ids of cell c, ascending
  std::span<const std::int32_t> Cell(std::size_t c) const { return Cells(c, c); }
  // the ids of cells first .. last (inclusive), cell by cell
  std::span<const std::int32_t> Cells(std::size_t first, std::size_t last) const {
    TRIFLOCK_ASSERT(first <= last && last + 1 < start_.size());
    return {ids_.data() + start_[first], static_cast<std::size_t>(start_[last + 1] - start_[first])};
  }
  // cell c's ids are ids()[starts()[c]] .. ids()[starts()[c + 1] - 1]
  const std::int32_t* starts() const { return start_.data(); }
  const std::int32_t* ids() const { return ids_.data(); }

 private:
  // zero counts for `cells` cells (the storage only grows: a grid rebuilt at
  // every step allocates only when it outgrows all earlier builds)
  std::int32_t* BeginCounts(std::size_t cells) {
    if (start_.size() < cells + 1) start_.resize(cells + 1);
    cells_ = cells;
    std::fill(start_.data(), start_.data() + cells + 1, 0);
    return start_.data();
  }
  // counts -> inclusive prefix sums (each cell's end, which the scatter turns
  // into its start); room for the ids
  std::int32_t* EndCounts() {
    std::int32_t* start = start_.data();
    std::int32_t sum = 0;
    for (std::size_t c = 0; c < cells_; ++c) {
      sum += start[c];
      start[c] = sum;
    }
    start[cells_] = sum;
    if (ids_.size() < static_cast<std::size_t>(sum)) ids_.resize(static_cast<std::size_t>(sum));
    return ids_.data();
  }

  std::size_t cells_ = 0;
  std::vector<std::int32_t> start_;  // cells_ + 1 used: each cell's first slot in ids_, then the total
  std::vector<std::int32_t> ids_;    // ids by cell
  std::vector<std::uint32_t> cell_;  // Sort's scratch: the cell of each id
};

template <class CellOf, class Place>
void CellGrid::Sort(std::size_t cells, std::size_t n, CellOf&& cell_of, Place&& place) {
  std::int32_t* start = BeginCounts(cells);
  if (cell_.size() < n) cell_.resize(n);
  std::uint32_t* cell = cell_.data();
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(i);
    ++start[cell[i]];
  }
  std::int32_t* ids = EndCounts();
  // in reverse, each id takes the last free slot of its cell: ids ascend
  // within a cell, and each cell's end moves back to its start
  for (std::size_t i = n; i-- > 0;) {
    const auto k = static_cast<std::size_t>(--start[cell[i]]);
    ids[k] = static_cast<std::int32_t>(i);
    place(k, i);
  }
}

template <class ForCells>
void CellGrid::Bucket(std::size_t cells, std::size_t n, ForCells&& for_cells) {
  std::int32_t* start = BeginCounts(cells);
  for (std::size_t i = 0; i < n; ++i) for_cells(i, [&](std::size_t c) { ++start[c]; });
  std::int32_t* ids = EndCounts();
  for (std::size_t i = n; i-- > 0;) {
    for_cells(i, [&](std::size_t c) { ids[--start[c]] = static_cast<std::int32_t>(i); });
  }
}

}  // namespace triflock::sim
