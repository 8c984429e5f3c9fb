// The UAV proximity grid of Simulation::Step: rebuilt at every step's
// positions, it answers the neighbour queries of sensing (ForNeighbours) and
// finds every pair of UAVs within the separation distance (SweepPairs).
// Results never depend on the grid: it only finds candidates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "parallel.hpp"
#include "sensing.hpp"
#include "swarm_state.hpp"
#include "triflock/sim/cell_grid.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {

class UavGrid {
 public:
  UavGrid(const World& world, int threads);

  // Sorts the UAVs into cells at the positions state.x, y, z of step `step`,
  // and copies those positions in cell order into state.next_x, y, z for the
  // pair sweep (free until the next step integrates into them).
  void Build(SwarmState& state, std::int64_t step);

  // Every pair of UAVs within the separation distance, once, at the positions
  // of the last Build: the closest distance and the touching pairs go to
  // sweep(thread); who sees another UAV goes to hints.near_uav, close_ids.
  // Needs the cell-order positions Build left in state.next_x, y, z.
  void SweepPairs(ThreadPool& pool, const SwarmState& state, SensingHints& hints);

  // With a range > 0 narrower than the cells, a one-thread sweep also lists
  // every pair within it (the swarm metrics' neighbour pairs: sweep(0).neighbours,
  // the first sweep(0).neighbour_count;
  // listed() true); 0: no list. (The pairs in contact among them are those
  // of sweep(0).touching.)
  void ListNeighbours(double range) { list_range_ = range; }
  bool listed() const { return listed_; }

  // Calls fn(j) for every UAV j != i whose centre is within `radius` of UAV i
  // (at state.x, y, z: the positions of the last Build).
  template <class Fn>
  void ForNeighbours(const SwarmState& state, std::size_t i, double radius, Fn&& fn) const;

  // what one thread's share of the pair sweep found
  struct alignas(64) SweepThread {
    std::vector<std::uint64_t> touching;  // pairs i * count + j (i < j) in contact
    // pairs of slots (k << 32 | m, k < m) within the listed
    // range, k ascending and then m: the cell order of the sweep; the first
    // neighbour_count
    std::vector<std::uint64_t> neighbours;
    std::size_t neighbour_count = 0;
    double min_sep2 = 0.0;                // m^2, over every candidate pair; meaningful only <= uav_cell_m^2
    double seconds = 0.0;                 // since the start
  };
  const SweepThread& sweep(int thread) const { return sweep_[static_cast<std::size_t>(thread)]; }
  // the grid of the last Build: its frame, and the UAV ids in cell order
  // (cell c's are ids()[starts()[c]] .. ids()[starts()[c + 1] - 1], ascending;
  // slot k's position is state.next_x, y, z[k] until the next step integrates)
  const GridFrame& frame() const { return frame_; }
  double cell_m() const { return cell_m_; }  // the cells' width (an axis of one cell: any width)
  const std::int32_t* ids() const { return grid_.ids(); }
  const std::int32_t* starts() const { return grid_.starts(); }
  int threads() const { return static_cast<int>(sweep_.size()); }
  double build_seconds() const { return build_seconds_; }

 private:
  void Plan();

  const World& world_;
  // dense over the swarm's bounding box (inv_cell 0 for an axis that is not divided)
  GridFrame frame_;
  double cell_m_ = 1.0;                   // m, at least uav_cell_m
  double list_range_ = 0.0;               // m, the pairs SweepPairs lists (0: none)
  bool listed_ = false;                   // the last sweep listed them
  std::int64_t budget_ = 0;               // most cells
  Vec3 swarm_lo_, swarm_hi_;              // m, bounding box of the positions
  CellGrid grid_;                         // UAV ids by cell
  std::vector<SweepThread> sweep_;        // one per thread
  double build_seconds_ = 0.0;
};

template <class Fn>
void UavGrid::ForNeighbours(const SwarmState& state, std::size_t i, double radius, Fn&& fn) const {
  // the cells that the query's box overlaps (padded against rounding), one run
  // of cells per row
  const double* x = state.x.data();
  const double* y = state.y.data();
  const double* z = state.z.data();
  const double px = x[i];
  const double py = y[i];
  const double pz = z[i];
  const double pad = radius * (1.0 + 1e-9) + 1e-9;
  const std::int32_t x0 = frame_.Index(px - pad, 0);
  const std::int32_t x1 = frame_.Index(px + pad, 0);
  const std::int32_t y0 = frame_.Index(py - pad, 1);
  const std::int32_t y1 = frame_.Index(py + pad, 1);
  const std::int32_t z0 = frame_.Index(pz - pad, 2);
  const std::int32_t z1 = frame_.Index(pz + pad, 2);
  const double r2 = radius * radius;
  const std::int32_t* ids = grid_.ids();
  const std::int32_t* start = grid_.starts();
  for (std::int32_t cz = z0; cz <= z1; ++cz) {
    for (std::int32_t cy = y0; cy <= y1; ++cy) {
      const std::size_t row = frame_.Row(cz, cy);
      const std::int32_t s1 = start[row + static_cast<std::size_t>(x1) + 1];
      for (std::int32_t s = start[row + static_cast<std::size_t>(x0)]; s < s1; ++s) {
        const auto j = static_cast<std::size_t>(ids[s]);
        if (j == i) continue;
        const double ex = x[j] - px;
        const double ey = y[j] - py;
        const double ez = z[j] - pz;
        const double d2 = ex * ex + ey * ey + ez * ez;
        if (d2 <= r2) fn(j);
      }
    }
  }
}

}  // namespace triflock::sim
