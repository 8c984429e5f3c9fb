#include "uav_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace triflock::sim {

namespace {

// the grid has at most max(kMinUavCells, kUavCellsPerUav * count) cells (two
// a UAV: about half the candidate pairs of one a UAV, for few empty cells),
// over a box around the swarm recomputed every kBoxRefresh steps
constexpr std::int64_t kMinUavCells = 1024;
constexpr std::int64_t kUavCellsPerUav = 2;
constexpr std::int64_t kBoxRefresh = 16;

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point from, Clock::time_point to) { return std::chrono::duration<double>(to - from).count(); }

}  // namespace

UavGrid::UavGrid(const World& world, int threads)
    : world_(world),
      budget_(std::max(kMinUavCells, kUavCellsPerUav * static_cast<std::int64_t>(world.count))),
      sweep_(static_cast<std::size_t>(threads)) {
  grid_.Reserve(static_cast<std::size_t>(budget_), static_cast<std::size_t>(world.count));
  for (SweepThread& s : sweep_) s.touching.reserve(64);
  // (the neighbour list of a swarm at about two neighbours a UAV; it grows once if more)
  sweep_[0].neighbours.resize(static_cast<std::size_t>(world.count) + 64);
}

void UavGrid::Plan() {
  // cells of at least the separation distance (so that a pair within it is in
  // adjacent cells) over the box [swarm_lo_, swarm_hi_], no more than the
  // budget; an axis shorter than two cells (the height of a flat swarm) is not
  // divided
  const Vec3 size = swarm_hi_ - swarm_lo_;
  const double min_cell = world_.uav_cell_m * (1.0 + 1e-6);
  bool whole[3] = {false, false, false};
  double cell = min_cell;
  for (int pass = 0; pass < 3; ++pass) {
    double volume = 1.0;
    int divided = 0;
    for (int a = 0; a < 3; ++a) {
      if (whole[a]) continue;
      volume *= std::max(size[a], 1e-3);
      ++divided;
    }
    cell = divided == 0 ? min_cell : std::max(min_cell, std::pow(volume / static_cast<double>(budget_), 1.0 / divided));
    bool changed = false;
    for (int a = 0; a < 3; ++a) {
      if (!whole[a] && size[a] < 2.0 * cell) whole[a] = changed = true;
    }
    if (!changed) break;
  }
  for (int a = 0; a < 3; ++a) whole[a] = whole[a] || !std::isfinite(size[a]);
  for (;;) {
    // counted in double first: a huge extent must not overflow the integers
    double total = 1.0;
    for (int a = 0; a < 3; ++a) total *= whole[a] ? 1.0 : std::max(1.0, std::ceil(size[a] / cell));
    if (total <= static_cast<double>(budget_)) break;
    cell *= 1.1;
  }
  std::int32_t dims[3];
  double inv_cell[3];
  for (int a = 0; a < 3; ++a) {
    dims[a] = whole[a] ? 1 : static_cast<std::int32_t>(std::max(1.0, std::ceil(size[a] / cell)));
    inv_cell[a] = whole[a] ? 0.0 : 1.0 / cell;
  }
  frame_ = GridFrame(swarm_lo_, inv_cell, dims);
  cell_m_ = cell;
}

void UavGrid::Build(SwarmState& state, std::int64_t step) {
  const auto t0 = Clock::now();
  // the grid spans a box around the swarm: exact every kBoxRefresh steps, in
  // between grown by the farthest a UAV can fly in a step. A UAV outside the
  // box still lands in an edge cell, and a pair within a cell's width still in
  // adjacent cells: the box only makes the grid fit, never changes a result.
  const auto n = static_cast<std::size_t>(world_.count);
  const double* x = state.x.data();
  const double* y = state.y.data();
  const double* z = state.z.data();
  if (step % kBoxRefresh == 0) {
    if (n > 0) swarm_lo_ = swarm_hi_ = {x[0], y[0], z[0]};
    for (std::size_t i = 0; i < n; ++i) {
      swarm_lo_.x = std::min(swarm_lo_.x, x[i]);
      swarm_hi_.x = std::max(swarm_hi_.x, x[i]);
    }
    for (std::size_t i = 0; i < n; ++i) {
      swarm_lo_.y = std::min(swarm_lo_.y, y[i]);
      swarm_hi_.y = std::max(swarm_hi_.y, y[i]);
    }
    for (std::size_t i = 0; i < n; ++i) {
      swarm_lo_.z = std::min(swarm_lo_.z, z[i]);
      swarm_hi_.z = std::max(swarm_hi_.z, z[i]);
    }
  } else {
    const UavDef& uav = world_.def.uav;
    const double reach = uav.speed * std::max(1.0, uav.boost) * world_.def.sim.dt + 1e-9;
    swarm_lo_ = swarm_lo_ - Vec3{reach, reach, reach};
    swarm_hi_ = swarm_hi_ + Vec3{reach, reach, reach};
  }
  Plan();
  // UAV ids sorted into row-major cells (ids ascending in a cell), and the
  // positions too, in cell order, for the pair sweep
  const GridFrame frame = frame_;  // (a copy: the stores cannot change it)
  double* sx = state.next_x.data();
  double* sy = state.next_y.data();
  double* sz = state.next_z.data();
  grid_.Sort(
      frame.cells(), n, [&](std::size_t i) { return frame.CellOf(x[i], y[i], z[i]); },
      [&](std::size_t k, std::size_t i) {
        sx[k] = x[i];
        sy[k] = y[i];
        sz[k] = z[i];
      });
  build_seconds_ += Seconds(t0, Clock::now());
}

void UavGrid::SweepPairs(ThreadPool& pool, const SwarmState& state, SensingHints& hints) {
  // cell by cell, the UAVs of a cell meet each other and those of the 13 cells
  // "ahead" of it (cells are at least the separation distance wide). The
  // results (a minimum, a set of pairs, counts) do not depend on the order,
  // so rows of cells are split between the threads.
  const auto n = static_cast<std::size_t>(world_.count);
  const double sense = world_.def.sensors.range + world_.def.uav.radius;
  const double sense2 = sense * sense;  // as ForNeighbours computes it
  const double radius = world_.def.uav.radius;
  const double contact2 = 4.0 * radius * radius;
  // who will see another UAV (every UAV with detect_uavs; else fallen ones only)
  const bool see_uavs = world_.def.sensors.detect_uavs || state.failed_count > 0;
  const std::int32_t dx = frame_.dims(0);
  const std::int32_t dy = frame_.dims(1);
  const std::int32_t dz = frame_.dims(2);
  const std::int64_t rows = std::int64_t{dy} * dz;
  // threads only for a swarm worth it (the rows of an empty arena are cheap)
  const bool parallel = pool.ChunksFor(world_.count, ThreadPool::kMinPerThread) > 1;
  // the neighbour pairs are listed on one thread only (their order is then the
  // cell order), and only when every pair within the range is in adjacent cells
  const bool list = !parallel && list_range_ > 0.0 && list_range_ * (1.0 + 1e-9) < cell_m_;
  const double list2 = list ? list_range_ * list_range_ : -1.0;
  listed_ = list;
  for (SweepThread& s : sweep_) {
    s.neighbour_count = 0;
    s.touching.clear();
    s.min_sep2 = std::numeric_limits<double>::infinity();
  }
  pool.ForThreads(rows, parallel ? 1 : rows + 1, [&](std::int64_t first_row, std::int64_t last_row, int thread) {
    const auto t0 = Clock::now();
    SweepThread& s = sweep_[static_cast<std::size_t>(thread)];
    const std::int32_t* ids = grid_.ids();
    const std::int32_t* start = grid_.starts();
    // positions in cell order (Build): runs of cells are runs of memory
    const double* xs = state.next_x.data();
    const double* ys = state.next_y.data();
    const double* zs = state.next_z.data();
    std::uint8_t* near = hints.near_uav.data();
    std::int32_t* close = hints.close_ids.data();
    double min_sep2 = s.min_sep2;  // over every candidate pair; only meaningful when <= r2
    // a pair within either distance (the rare case: kept out of the sweep's loop)
    const double hit2 = see_uavs ? std::max(contact2, sense2) : contact2;
    auto pair = [&](std::int32_t at, std::int32_t k, double d2) __attribute__((noinline)) {
      const auto i = static_cast<std::size_t>(ids[at]);
      const auto j = static_cast<std::size_t>(ids[k]);
      // the rare cases: a contact, or a UAV the other's sensors can see
      if (d2 < contact2) s.touching.push_back(static_cast<std::uint64_t>(std::min(i, j)) * n + std::max(i, j));
      if (see_uavs && d2 <= sense2) {
        // each side counts the other; the first few are kept (a slot is taken
        // by one thread only, whichever finds the pair: the set is the same)
        // (one thread: no other writer, so no atomic read-modify-write)
        const int at_i = parallel ? Claim(near[i]) : ClaimAlone(near[i]);
        if (at_i < kCloseSlots) close[i * kCloseSlots + static_cast<std::size_t>(at_i)] = static_cast<std::int32_t>(j);
        const int at_j = parallel ? Claim(near[j]) : ClaimAlone(near[j]);
        if (at_j < kCloseSlots) close[j * kCloseSlots + static_cast<std::size_t>(at_j)] = static_cast<std::int32_t>(i);
      }
    };
    auto visit = [&](std::int32_t at, std::int32_t from, std::int32_t to) __attribute__((always_inline)) {
      const double px = xs[at];
      const double py = ys[at];
      const double pz = zs[at];
      for (std::int32_t k = from; k < to; ++k) {
        const double ex = xs[k] - px;
        const double ey = ys[k] - py;
        const double ez = zs[k] - pz;
        const double d2 = ex * ex + ey * ey + ez * ez;
        min_sep2 = std::min(min_sep2, d2);
        if (d2 <= hit2) {  // pair() tells a contact from a UAV in sight
          pair(at, k, d2);
        }
      }
    };
    // the same, listing the pairs within the neighbour range (branch-free:
    // every candidate is written, the count moves on for those in range)
    std::size_t listed = 0;
    auto visit_list = [&](std::int32_t at, std::int32_t from, std::int32_t to) __attribute__((always_inline)) {
      const double px = xs[at];
      const double py = ys[at];
      const double pz = zs[at];
      std::uint64_t* out = s.neighbours.data();  // (room made for the cell's candidates)
      const std::uint64_t first = static_cast<std::uint64_t>(at) << 32;
      for (std::int32_t k = from; k < to; ++k) {
        const double ex = xs[k] - px;
        const double ey = ys[k] - py;
        const double ez = zs[k] - pz;
        const double d2 = ex * ex + ey * ey + ez * ez;
        min_sep2 = std::min(min_sep2, d2);
        out[listed] = first | static_cast<std::uint32_t>(k);
        listed += d2 <= list2 ? 1 : 0;
        if (d2 <= hit2) pair(at, k, d2);
      }
    };
    for (std::int64_t row = first_row; row < last_row; ++row) {
      const auto y = static_cast<std::int32_t>(row % dy);
      const auto z = static_cast<std::int32_t>(row / dy);
      const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(dx);
      for (std::int32_t x = 0; x < dx; ++x) {
        const std::size_t c = base + static_cast<std::size_t>(x);
        const std::int32_t a = start[c];
        const std::int32_t b = start[c + 1];
        if (a == b) continue;
        // the cells ahead: the next of the row, three of the next row, nine of the next layer
        std::int32_t run_from[5];
        std::int32_t run_to[5];
        int runs = 0;
        if (x + 1 < dx) {
          run_from[runs] = b;
          run_to[runs++] = start[c + 2];
        }
        const std::size_t x0 = static_cast<std::size_t>(std::max(x - 1, 0));
        const std::size_t x1 = static_cast<std::size_t>(std::min(x + 1, dx - 1));
        auto add_row = [&](std::int32_t zz, std::int32_t yy) {
          const std::size_t r = (static_cast<std::size_t>(zz) * static_cast<std::size_t>(dy) + static_cast<std::size_t>(yy)) *
                                static_cast<std::size_t>(dx);
          run_from[runs] = start[r + x0];
          run_to[runs++] = start[r + x1 + 1];
        };
        if (y + 1 < dy) add_row(z, y + 1);
        if (z + 1 < dz) {
          for (std::int32_t yy = std::max(y - 1, 0); yy <= std::min(y + 1, dy - 1); ++yy) add_row(z + 1, yy);
        }
        if (list) {
          // room for every candidate pair of the cell's UAVs, once a cell: each
          // meets the later ones of its cell and every UAV of the runs ahead
          const auto here = static_cast<std::size_t>(b - a);
          std::size_t ahead = 0;
          for (int r = 0; r < runs; ++r) ahead += static_cast<std::size_t>(run_to[r] - run_from[r]);
          const std::size_t room = listed + here * (here - 1) / 2 + here * ahead;
          if (room > s.neighbours.size()) s.neighbours.resize(std::max(room, 2 * s.neighbours.size()));
          for (std::int32_t k = a; k < b; ++k) {
            visit_list(k, k + 1, b);
            for (int r = 0; r < runs; ++r) visit_list(k, run_from[r], run_to[r]);
          }
        } else {
          for (std::int32_t k = a; k < b; ++k) {
            visit(k, k + 1, b);
            for (int r = 0; r < runs; ++r) visit(k, run_from[r], run_to[r]);
          }
        }
      }
    }
    s.min_sep2 = min_sep2;
    s.neighbour_count = listed;
    s.seconds += Seconds(t0, Clock::now());
  });
}

}  // namespace triflock::sim
