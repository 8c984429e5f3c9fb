#include "swarm_metrics.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>

#include "triflock/core/assert.hpp"
#include "triflock/core/types.hpp"
#include "triflock/sim/random.hpp"

// The arithmetic loops of the headings also in an AVX2 build, chosen at run
// time where the processor has it (four doubles a vector instead of two; the
// same IEEE operations, no fused multiply-add, so the same bits)
#if defined(__x86_64__) && defined(__GNUC__) && defined(__gnu_linux__)
#define TRIFLOCK_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define TRIFLOCK_SIMD_CLONES
#endif

namespace triflock::sim {

namespace {

// UAVs summed together: fixed blocks make the sums the same for any number of threads
constexpr std::size_t kSwarmBlock = 512;
// the open choices (docs/metrics.md)
constexpr double kNeighbourSpacings = 1.5;  // the neighbour range, in formation spacings
constexpr double kStillSpeedShare = 0.01;   // of uav.speed: below it a UAV has no heading
constexpr double kLambdaPeriodS = 1.0;      // s of flight between λ2 estimates
constexpr double kSpeedTolerance = 0.25;    // v_tol / v_flock (the paper's 1.5 of 6 m/s)
constexpr double kCollisionTolerance = 3e-5;  // a_tol (the paper's)

using Clock = std::chrono::steady_clock;

// one field of the per-slot records read as an array (slot k's parent, ...)
using Slot = SwarmMetrics::Slot;
template <class T, T Slot::*kField>
struct FieldOf {
  Slot* slots;
  T& operator[](std::ptrdiff_t k) const { return slots[k].*kField; }
};
using Parents = FieldOf<std::int32_t, &Slot::parent>;
using Aligns = FieldOf<double, &Slot::align>;
using Links = FieldOf<std::int32_t, &Slot::links>;

// The union-find forest, shared by the threads: a root is linked under the
// smaller of two roots, so parent[k] <= k and any ancestor a racing path
// halving stores is a valid one; the partition (and so every count) is the
// same whichever thread links first.
std::int32_t FindRoot(Parents parent, std::int32_t k) {
  for (;;) {
    const std::int32_t p = std::atomic_ref<std::int32_t>(parent[k]).load(std::memory_order_relaxed);
    if (p == k) return k;
    const std::int32_t g = std::atomic_ref<std::int32_t>(parent[p]).load(std::memory_order_relaxed);
    if (g != p) std::atomic_ref<std::int32_t>(parent[k]).store(g, std::memory_order_relaxed);
    k = g;
  }
}

void Unite(Parents parent, std::int32_t a, std::int32_t b) {
  for (;;) {
    a = FindRoot(parent, a);
    b = FindRoot(parent, b);
    if (a == b) return;
    if (a < b) std::swap(a, b);  // a, the larger root, goes under b
    std::int32_t expected = a;
    if (std::atomic_ref<std::int32_t>(parent[a]).compare_exchange_strong(expected, b, std::memory_order_relaxed)) {
      return;
    }
  }
}

// the smallest eigenvalue of the symmetric tridiagonal matrix (alpha on the
// diagonal, beta beside it), by bisection on its Sturm sequence
double SmallestEigenvalue(const std::vector<double>& alpha, const std::vector<double>& beta) {
  const std::size_t m = alpha.size();
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::size_t k = 0; k < m; ++k) {  // Gershgorin's discs hold every eigenvalue
    const double r = (k > 0 ? std::fabs(beta[k - 1]) : 0.0) + (k + 1 < m ? std::fabs(beta[k]) : 0.0);
    lo = std::min(lo, alpha[k] - r);
    hi = std::max(hi, alpha[k] + r);
  }
  // how many eigenvalues lie below x
  auto below = [&](double x) {
    int count = 0;
    double d = 1.0;
    for (std::size_t k = 0; k < m; ++k) {
      d = alpha[k] - x - (k > 0 ? beta[k - 1] * beta[k - 1] / d : 0.0);
      if (d == 0.0) d = -1e-300;
      if (d < 0.0) ++count;
    }
    return count;
  };
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-15 * std::max(1.0, std::fabs(hi)); ++iteration) {
    const double mid = 0.5 * (lo + hi);
    if (below(mid) >= 1) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

SwarmMetricParams SwarmMetricParamsOf(const World& world) {
  const WorldDef& def = world.def;
  SwarmMetricParams p;
  // a UAV's neighbours: within one and a half formation spacings (the first
  // shell of a lattice at spacing, not the second at sqrt(3) spacing), and
  // never beyond what the radio can hear
  p.neighbour_range_m = std::min(kNeighbourSpacings * def.swarm.spacing, def.comms.range);
  // the project's contacts (metrics.json `collisions`)
  p.contact_m = 2.0 * def.uav.radius;
  p.box_contact_m = def.uav.radius;
  const Vec3 r{def.uav.radius, def.uav.radius, def.uav.radius};
  p.inside = {def.arena.min + r, def.arena.max - r};
  p.still_mps = kStillSpeedShare * def.uav.speed;
  p.lambda_period_steps = std::max(1, static_cast<std::int32_t>(std::lround(kLambdaPeriodS / def.sim.dt)));
  p.obstacles = static_cast<std::int32_t>(def.obstacles.size());
  p.swarm_size = static_cast<double>(std::max(1, world.count));
  p.v_flock = def.uav.speed;
  p.v_tol = kSpeedTolerance * def.uav.speed;
  p.a_tol = kCollisionTolerance;
  p.r_tol = def.swarm.spacing;
  return p;
}

double FitnessF1(double phi, double phi0, double d) {
  if (phi >= phi0) return 1.0;
  if (phi <= phi0 - d) return 0.0;
  return 0.5 * (1.0 + std::cos(core::kPiD * (phi - phi0) / d));
}

double FitnessF2(double phi, double sigma) { return std::exp(-(phi * phi) / (sigma * sigma)); }

double FitnessF3(double phi, double a) { return (a * a) / ((phi + a) * (phi + a)); }

double SwarmFitness(const SwarmFigures& phi, const SwarmMetricParams& p) {
  const double fifth = p.swarm_size / 5.0;
  const double speed = FitnessF1(phi.phi_vel, p.v_flock, p.v_tol);
  const double coll = FitnessF3(phi.phi_coll, p.a_tol);
  const double disc = FitnessF3(phi.phi_disc, fifth);
  const double wall = FitnessF2(phi.phi_wall, p.r_tol);
  const double corr = std::max(phi.phi_corr, 0.0);
  const double cluster = FitnessF1(phi.phi_cluster, fifth, fifth);
  return speed * coll * disc * wall * corr * cluster;
}

double AlgebraicConnectivity(std::span<const std::int32_t> offsets, std::span<const std::int32_t> neighbours,
                             LanczosWorkspace& ws) {
  const std::size_t n = offsets.empty() ? 0 : offsets.size() - 1;
  if (n < 2) return 0.0;
  ws.q.resize(n);
  ws.q_prev.assign(n, 0.0);
  ws.w.resize(n);
  ws.alpha.clear();
  ws.beta.clear();
  double* q = ws.q.data();
  double* q_prev = ws.q_prev.data();
  double* w = ws.w.data();
  auto dot = [n](const double* a, const double* b) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
    return s;
  };
  // v minus its mean: the Laplacian's kernel (the constant vector) is kept
  // out at every step (rounding would otherwise bring it back, and with it a
  // Ritz value near 0 that is not λ2)
  auto deflate = [n](double* v) {
    double mean = 0.0;
    for (std::size_t i = 0; i < n; ++i) mean += v[i];
    mean /= static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) v[i] -= mean;
  };
  // a fixed start with a share of every eigenvector (in general): hashed ids
  for (std::size_t i = 0; i < n; ++i) q[i] = UnitFromBits(SplitMix64(i + 0x5eed)) - 0.5;
  deflate(q);
  {
    const double f = 1.0 / std::sqrt(dot(q, q));
    for (std::size_t i = 0; i < n; ++i) q[i] *= f;
  }
  double b_prev = 0.0;
  for (int k = 0; k < kLanczosSteps; ++k) {
    for (std::size_t i = 0; i < n; ++i) {  // w = L q - b_prev q_prev
      double s = static_cast<double>(offsets[i + 1] - offsets[i]) * q[i];
      for (std::int32_t e = offsets[i]; e < offsets[i + 1]; ++e) s -= q[static_cast<std::size_t>(neighbours[e])];
      w[i] = s - b_prev * q_prev[i];
    }
    double a = dot(w, q);
    for (std::size_t i = 0; i < n; ++i) w[i] -= a * q[i];
    // local reorthogonalisation (against q, and the constant vector): the
    // three-term recurrence's own rounding, not the lost global
    // orthogonality, whose only effect is copies ("ghosts") of Ritz values
    // that have converged to eigenvalues; none lies below λ2
    deflate(w);
    const double c = dot(w, q);
    for (std::size_t i = 0; i < n; ++i) w[i] -= c * q[i];
    a += c;
    ws.alpha.push_back(a);
    if (k + 1 == kLanczosSteps) break;
    const double b = std::sqrt(dot(w, w));
    // an invariant subspace: its eigenvalues are exact, and hold the smallest
    // (the start has a share of every eigenvector)
    if (!(b > 1e-10 * (std::fabs(a) + 1.0))) break;
    ws.beta.push_back(b);
    for (std::size_t i = 0; i < n; ++i) {
      q_prev[i] = q[i];
      q[i] = w[i] / b;
    }
    b_prev = b;
  }
  return std::max(0.0, SmallestEigenvalue(ws.alpha, ws.beta));
}

SwarmMetrics::SwarmMetrics(const World& world) : world_(world), params_(SwarmMetricParamsOf(world)) {
  sums_ = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const auto n = static_cast<std::size_t>(world.count);
  prev_x_.resize(n);
  prev_y_.resize(n);
  prev_z_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 s = world.Start(static_cast<std::int32_t>(i));
    prev_x_[i] = s.x;
    prev_y_[i] = s.y;
    prev_z_[i] = s.z;
  }
  slot_.assign(n, 0);
  slots_.assign(n, Slot{0.0f, 0.0f, 0.0f, 0u, 0.0, 0, 0});
  size_.assign(n, 1);
  blocks_.resize((n + kSwarmBlock - 1) / kSwarmBlock);
}

void SwarmMetrics::SetPrevious(const SwarmState& state) {
  prev_x_ = state.x;
  prev_y_ = state.y;
  prev_z_ = state.z;
}

void SwarmMetrics::Slots(const UavGrid& grid, std::size_t first, std::size_t last) {
  // each UAV's slot in the grid's cell order (the headings pass then writes
  // each slot's record whole)
  const std::int32_t* ids = grid.ids();
  std::int32_t* slot = slot_.data();
  for (std::size_t k = first; k < last; ++k) slot[static_cast<std::size_t>(ids[k])] = static_cast<std::int32_t>(k);
}

namespace {

// c UAVs' velocities over the step ((now - before) / dt, axis by axis: v),
// their speeds, the squared distances of their positions outside `inside`
// (0 within), and before moves on to now: one branch-free loop over
// contiguous arrays, restrict so that it vectorises unversioned
TRIFLOCK_SIMD_CLONES void Velocities(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                double* __restrict bx, double* __restrict by, double* __restrict bz, double* __restrict vx,
                double* __restrict vy, double* __restrict vz, double* __restrict speed, double* __restrict out2,
                std::size_t c, double inv_dt, const Box& inside) {
  const double lx = inside.min.x, ly = inside.min.y, lz = inside.min.z;
  const double hx = inside.max.x, hy = inside.max.y, hz = inside.max.z;
  for (std::size_t j = 0; j < c; ++j) {
    const double ux = (x[j] - bx[j]) * inv_dt;
    const double uy = (y[j] - by[j]) * inv_dt;
    const double uz = (z[j] - bz[j]) * inv_dt;
    bx[j] = x[j];
    by[j] = y[j];
    bz[j] = z[j];
    vx[j] = ux;
    vy[j] = uy;
    vz[j] = uz;
    speed[j] = std::sqrt(ux * ux + uy * uy + uz * uz);
    const double gx = std::max(std::max(lx - x[j], 0.0), x[j] - hx);
    const double gy = std::max(std::max(ly - y[j], 0.0), y[j] - hy);
    const double gz = std::max(std::max(lz - z[j], 0.0), z[j] - hz);
    out2[j] = gx * gx + gy * gy + gz * gz;
  }
}

// the velocities v of c UAVs divided by their speeds: unit vectors, 0 where
// a UAV is slower than `still` (branch-free, a loop an axis: so they vectorise)
TRIFLOCK_SIMD_CLONES void UnitVectors(const double* __restrict speed, double* __restrict vx, double* __restrict vy,
                                      double* __restrict vz, std::size_t c, double still) {
  for (std::size_t j = 0; j < c; ++j) {
    const double d = speed[j] > still ? speed[j] : 1.0;  // (a still UAV's quotients are not kept)
    vx[j] /= d;
    vy[j] /= d;
    vz[j] /= d;
  }
  for (double* v : {vx, vy, vz}) {
    for (std::size_t j = 0; j < c; ++j) v[j] = speed[j] > still ? v[j] : 0.0;
  }
}

}  // namespace

void SwarmMetrics::Headings(const SwarmState& state, std::size_t block) {
  // per UAV: the velocity over the step just flown, its unit vector (stored
  // in the record at the UAV's slot, for the pair sweep), the distance
  // outside the arena; the previous positions move on. Chunk by chunk: the
  // arithmetic first, in branch-free loops over contiguous arrays that
  // vectorise (Velocities, UnitVectors: square roots and divisions two or
  // four at a time; a loop with a comparison and a division in it would
  // not), then, in id order, the sums and the scattered stores: the same
  // operations on the same values as one UAV at a time, so the same bits.
  const auto n = static_cast<std::size_t>(world_.count);
  const double inv_dt = 1.0 / world_.def.sim.dt;
  const double still = params_.still_mps;
  const std::size_t begin = block * kSwarmBlock;
  const std::size_t end = std::min(n, begin + kSwarmBlock);
  constexpr std::size_t kChunk = 128;
  double ux[kChunk], uy[kChunk], uz[kChunk];  // the velocity, then its unit vector
  double speed[kChunk];
  double out2[kChunk];  // the squared distance outside the arena (0 inside)
  BlockSums sums;
  for (std::size_t c0 = begin; c0 < end; c0 += kChunk) {
    const std::size_t c = std::min(kChunk, end - c0);
    Velocities(state.x.data() + c0, state.y.data() + c0, state.z.data() + c0, prev_x_.data() + c0,
               prev_y_.data() + c0, prev_z_.data() + c0, ux, uy, uz, speed, out2, c, inv_dt, params_.inside);
    UnitVectors(speed, ux, uy, uz, c, still);
    for (std::size_t j = 0; j < c; ++j) {
      const std::size_t i = c0 + j;
      const auto k = static_cast<std::size_t>(slot_[i]);
      // the record whole: the heading, and every slot its own root, of a
      // component of one, with no neighbour yet
      size_[k] = 1;
      if (state.failed[i]) {
        slots_[k] = {0.0f, 0.0f, 0.0f, 0u, 0.0, 0, static_cast<std::int32_t>(k)};
        continue;
      }
      sums.speed += speed[j];
      if (out2[j] > 0.0) sums.wall += std::sqrt(out2[j]);  // (outside: rare)
      ++sums.flying;
      slots_[k] = {static_cast<float>(ux[j]), static_cast<float>(uy[j]), static_cast<float>(uz[j]), 1u, 0.0, 0,
                   static_cast<std::int32_t>(k)};
    }
  }
  blocks_[block] = sums;
}

namespace {

// how many cells apart (along a divided axis) two centres within `range` can
// be, with cells `cell` wide: 1 when the range is under a cell, 2 up to two
// cells... (padded against rounding: one more cell only costs candidates)
// (the range is at most 1.5 spacings, a cell at least one: 2)
constexpr std::int32_t kMaxReach = 3;
std::int32_t CellReach(double range, double cell) {
  return static_cast<std::int32_t>(std::floor(range / cell * (1.0 + 1e-9) + 1e-9)) + 1;
}

}  // namespace

void SwarmMetrics::Sweep(const SwarmState& state, const UavGrid& grid, std::int64_t first_row, std::int64_t last_row,
                         bool parallel, StripeSums& out) {
  // Every pair of flying UAVs within the neighbour range, once: cell by cell
  // (rows first_row .. last_row - 1 of cells), each UAV meets the later UAVs
  // of its cell and those of the cells "ahead" of it that its range overlaps (the
  // rest of its row, the next rows of its layer, the next layers), over
  // cell-ordered positions and headings. Both ends' sums are kept: a UAV's
  // neighbour count and its Σ v̂_i · v̂_j, which grows in the slot order of
  // its neighbours (those before it in the cells behind, then those after),
  // so that the same neighbours give the same bits however the rows are
  // split. A pair whose later end lies in a later thread's rows adds to its
  // earlier end only; that thread first replays the rows behind its own that
  // reach into them (a prologue), adding to the later ends only.
  const GridFrame& frame = grid.frame();
  const std::int32_t dx = frame.dims(0);
  const std::int32_t dy = frame.dims(1);
  const std::int32_t dz = frame.dims(2);
  const std::int32_t reach = CellReach(params_.neighbour_range_m, grid.cell_m());
  // the runs of a cell: the rest of its row, `reach` rows of its layer, (2 reach + 1) rows of `reach` layers
  constexpr int kMaxRuns = 1 + kMaxReach + kMaxReach * (2 * kMaxReach + 1);
  TRIFLOCK_ASSERT(reach <= kMaxReach);
  const std::int32_t* start = grid.starts();
  // positions in cell order (UavGrid::Build)
  const double* xs = state.next_x.data();
  const double* ys = state.next_y.data();
  const double* zs = state.next_z.data();
  const Slot* h = slots_.data();
  const Aligns align{slots_.data()};
  const Links links{slots_.data()};
  const Parents parent{slots_.data()};
  const double r2 = params_.neighbour_range_m * params_.neighbour_range_m;
  const double contact2 = params_.contact_m * params_.contact_m;
  const auto sdx = static_cast<std::size_t>(dx);
  const std::int32_t own_from = start[static_cast<std::size_t>(first_row) * sdx];
  const std::int32_t own_to = start[static_cast<std::size_t>(last_row) * sdx];
  for (std::int32_t k = own_from; k < own_to; ++k) {
    align[k] = 0.0;
    links[k] = 0;
  }
  std::int64_t contacts = 0;

  // calls run(from, to, row) for each run of slots in the cells ahead of
  // cell (x, y, z) within `reach` cells, in ascending slot order (a run is
  // one row's cells: all in or all out of a thread's rows)
  auto for_runs = [&](std::int32_t x, std::int32_t y, std::int32_t z, auto&& run) {
    const std::size_t c = frame.Row(z, y) + static_cast<std::size_t>(x);
    const std::int32_t x0 = std::max(x - reach, 0);
    const std::int32_t x1 = std::min(x + reach, dx - 1);
    const std::int64_t row = std::int64_t{z} * dy + y;
    if (x1 > x) run(start[c + 1], start[c + static_cast<std::size_t>(x1 - x) + 1], row);
    for (std::int32_t yy = y + 1; yy <= std::min(y + reach, dy - 1); ++yy) {
      const std::size_t r = frame.Row(z, yy);
      run(start[r + static_cast<std::size_t>(x0)], start[r + static_cast<std::size_t>(x1) + 1], row + (yy - y));
    }
    for (std::int32_t zz = z + 1; zz <= std::min(z + reach, dz - 1); ++zz) {
      for (std::int32_t yy = std::max(y - reach, 0); yy <= std::min(y + reach, dy - 1); ++yy) {
        const std::size_t r = frame.Row(zz, yy);
        run(start[r + static_cast<std::size_t>(x0)], start[r + static_cast<std::size_t>(x1) + 1],
            std::int64_t{zz} * dy + yy);
      }
    }
  };

  // the prologue: rows behind first_row whose runs reach into this thread's
  // rows, for the later ends' sums only (the earlier end's thread does the rest)
  const std::int64_t back = dz > 1 ? std::int64_t{reach} * dy + reach : reach;
  for (std::int64_t row = std::max<std::int64_t>(0, first_row - back); row < first_row; ++row) {
    const auto y = static_cast<std::int32_t>(row % dy);
    const auto z = static_cast<std::int32_t>(row / dy);
    const std::size_t base = static_cast<std::size_t>(row) * sdx;
    for (std::int32_t x = 0; x < dx; ++x) {
      const std::size_t c = base + static_cast<std::size_t>(x);
      for (std::int32_t k = start[c]; k < start[c + 1]; ++k) {
        if (!h[k].live) continue;
        const double px = xs[k], py = ys[k], pz = zs[k];
        const double hx = h[k].x, hy = h[k].y, hz = h[k].z;
        for_runs(x, y, z, [&](std::int32_t from, std::int32_t to, std::int64_t run_row) {
          if (run_row < first_row || run_row >= last_row) return;
          for (std::int32_t m = from; m < to; ++m) {
            const double ex = xs[m] - px;
            const double ey = ys[m] - py;
            const double ez = zs[m] - pz;
            const double d2 = ex * ex + ey * ey + ez * ez;
            const bool in = (d2 <= r2) & (h[m].live != 0);
            const double dot = hx * static_cast<double>(h[m].x) + hy * static_cast<double>(h[m].y) +
                               hz * static_cast<double>(h[m].z);
            align[m] += in ? dot : 0.0;
            links[m] += in ? 1 : 0;
          }
        });
      }
    }
  }

  // this thread's rows
  constexpr std::int32_t kChunk = 64;  // candidates tested before their unions are made
  for (std::int64_t row = first_row; row < last_row; ++row) {
    const auto y = static_cast<std::int32_t>(row % dy);
    const auto z = static_cast<std::int32_t>(row / dy);
    const std::size_t base = static_cast<std::size_t>(row) * sdx;
    for (std::int32_t x = 0; x < dx; ++x) {
      const std::size_t c = base + static_cast<std::size_t>(x);
      const std::int32_t a = start[c];
      const std::int32_t b = start[c + 1];
      if (a == b) continue;
      // the cell's runs ahead (empty ones left out), each in or out of this thread's rows
      std::int32_t run_from[kMaxRuns];
      std::int32_t run_to[kMaxRuns];
      bool run_in[kMaxRuns];
      int runs = 0;
      for_runs(x, y, z, [&](std::int32_t from, std::int32_t to, std::int64_t run_row) {
        if (from == to) return;
        run_from[runs] = from;
        run_to[runs] = to;
        run_in[runs++] = run_row < last_row;
      });
      for (std::int32_t k = a; k < b; ++k) {
        if (!h[k].live) continue;
        const double px = xs[k], py = ys[k], pz = zs[k];
        const double hx = h[k].x, hy = h[k].y, hz = h[k].z;
        double acc = align[k];  // the neighbours before k, already in
        std::int32_t count = links[k];
        std::int32_t root = -1;  // k's root (one thread: kept as it changes)
        // the candidates from .. to - 1; `both`: also the later ends' sums
        auto visit = [&](std::int32_t from, std::int32_t to, auto both) __attribute__((always_inline)) {
          std::int32_t found[kChunk];
          for (std::int32_t m0 = from; m0 < to; m0 += kChunk) {
            const std::int32_t m1 = std::min(to, m0 + kChunk);
            // the range tests, branch-free: the neighbours and their v̂_i · v̂_j, packed
            std::int32_t nfound = 0;
            for (std::int32_t m = m0; m < m1; ++m) {
              const double ex = xs[m] - px;
              const double ey = ys[m] - py;
              const double ez = zs[m] - pz;
              const double d2 = ex * ex + ey * ey + ez * ez;
              const bool in = (d2 <= r2) & (h[m].live != 0);
              found[nfound] = m;
              contacts += (in & (d2 < contact2)) ? 1 : 0;
              nfound += in ? 1 : 0;
            }
            // the neighbours in slot order: both ends' sums, the unions
            count += nfound;
            for (std::int32_t f = 0; f < nfound; ++f) {
              const std::int32_t m = found[f];
              const double dot = hx * static_cast<double>(h[m].x) + hy * static_cast<double>(h[m].y) +
                                 hz * static_cast<double>(h[m].z);
              acc += dot;
              if constexpr (decltype(both)::value) {
                align[m] += dot;
                ++links[m];
              }
              if (parallel) {
                Unite(parent, k, m);
                continue;
              }
              // one thread: no other writer, so plain stores (the same forest)
              if (root < 0) {
                root = k;
                while (parent[root] != root) root = parent[root] = parent[parent[root]];
              }
              std::int32_t r = m;
              while (parent[r] != r) r = parent[r] = parent[parent[r]];
              if (r == root) continue;
              if (r < root) std::swap(r, root);
              parent[r] = root;  // the larger root under the smaller; root stays k's
            }
          }
        };
        // the rest of the cell and the rest of its row: one run
        const bool row_run = runs > 0 && run_from[0] == b;
        visit(k + 1, row_run ? run_to[0] : b, std::true_type{});
        for (int r = row_run ? 1 : 0; r < runs; ++r) {
          if (run_in[r]) {
            visit(run_from[r], run_to[r], std::true_type{});
          } else {
            visit(run_from[r], run_to[r], std::false_type{});
          }
        }
        align[k] = acc;
        links[k] = count;
      }
    }
  }
  out.contacts += contacts;
}

void SwarmMetrics::ListedPairs(const SwarmState& state, const UavGrid& grid, StripeSums& out) {
  // the pair sweep's work from the pairs the contact sweep listed (one
  // thread, every pair within the range once, in the cell order of Sweep: each
  // UAV's sums grow in the same order, so the same bits): flying ones only
  const Slot* h = slots_.data();
  const Aligns align{slots_.data()};
  const Links links{slots_.data()};
  const Parents parent{slots_.data()};
  std::int32_t* size = size_.data();  // (align, links and size start from 0, 0, 1: Slots)
  std::int64_t contacts = 0;
  const UavGrid::SweepThread& sweep = grid.sweep(0);
  const std::uint64_t* pairs = sweep.neighbours.data();
  const std::size_t count = sweep.neighbour_count;
  // Branch-free where the branches would follow no pattern (the union-find
  // forest is shallow: two hops almost always reach the root; a union of
  // a root with itself is a no-op): the mispredictions, not the arithmetic,
  // would cost the most here.
  auto find = [parent](std::int32_t v) {
    v = parent[parent[v]];
    while (parent[v] != v) v = parent[v] = parent[parent[v]];  // (deeper: halve the path)
    return v;
  };
  for (std::size_t q = 0; q < count; ++q) {
    const std::uint64_t p = pairs[q];
    const auto k = static_cast<std::int32_t>(p >> 32);
    const auto m = static_cast<std::int32_t>(p & 0xffffffffu);
    if (!(h[k].live & h[m].live)) continue;
    const double dot = static_cast<double>(h[k].x) * static_cast<double>(h[m].x) +
                       static_cast<double>(h[k].y) * static_cast<double>(h[m].y) +
                       static_cast<double>(h[k].z) * static_cast<double>(h[m].z);
    align[k] += dot;
    align[m] += dot;
    ++links[k];
    ++links[m];
    const std::int32_t a = find(k);
    const std::int32_t b = find(m);
    // the larger root under the smaller (a root is its component's least slot)
    const std::int32_t lo = std::min(a, b), hi = std::max(a, b);
    size[lo] += a != b ? size[hi] : 0;
    parent[hi] = lo;
  }
  // the pairs in contact, of flying UAVs: the sweep's (the same distance, contact_m)
  const auto n = static_cast<std::uint64_t>(world_.count);
  for (const std::uint64_t key : sweep.touching) {
    contacts += (state.failed[key / n] | state.failed[key % n]) == 0 ? 1 : 0;
  }
  out.contacts += contacts;
}

void SwarmMetrics::Reduce(const SwarmState& state, std::size_t block) {
  // per flying UAV, in id order: its alignment with its neighbours (the sums
  // of the sweep, at its slot)
  const auto n = static_cast<std::size_t>(world_.count);
  const std::size_t begin = block * kSwarmBlock;
  const std::size_t end = std::min(n, begin + kSwarmBlock);
  // (the sums in registers, written to the block once)
  double order = 0.0, corr = 0.0;
  std::int64_t neighbour_links = 0;
  std::int32_t lonely = 0;
  for (std::size_t i = begin; i < end; ++i) {
    if (state.failed[i]) continue;
    const auto k = static_cast<std::size_t>(slot_[i]);
    const std::int32_t links = slots_[k].links;
    const double align = slots_[k].align;
    // branch-free (lonely UAVs follow no pattern); a UAV without neighbours counts 1 (SwarmLab)
    const double mean = align / static_cast<double>(std::max(links, 1));
    order += links > 0 ? mean : 1.0;
    corr += align;
    neighbour_links += links;
    lonely += links == 0 ? 1 : 0;
  }
  BlockSums& sums = blocks_[block];
  sums.order = order;
  sums.corr = corr;
  sums.neighbour_links = neighbour_links;
  sums.lonely = lonely;
}

double SwarmMetrics::Connectivity(const SwarmState& state, const UavGrid& grid, std::int32_t flying) {
  // the flying UAVs' neighbour graph in adjacency lists, over compact indices
  const auto n = static_cast<std::size_t>(world_.count);
  compact_.resize(n);
  std::int32_t next = 0;
  for (std::size_t i = 0; i < n; ++i) compact_[i] = state.failed[i] ? -1 : next++;
  offsets_.assign(1, 0);
  offsets_.reserve(static_cast<std::size_t>(flying) + 1);
  adjacency_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (compact_[i] < 0) continue;
    grid.ForNeighbours(state, i, params_.neighbour_range_m, [&](std::size_t j) {
      if (compact_[j] >= 0) adjacency_.push_back(compact_[j]);
    });
    offsets_.push_back(static_cast<std::int32_t>(adjacency_.size()));
  }
  return AlgebraicConnectivity(offsets_, adjacency_, lanczos_);
}

void SwarmMetrics::Observe(ThreadPool& pool, const SwarmState& state, const UavGrid& grid, std::int64_t step,
                           std::int64_t box_contacts) {
  const auto t0 = Clock::now();
  const auto n = static_cast<std::size_t>(world_.count);
  const auto blocks = static_cast<std::int64_t>(blocks_.size());
  const bool parallel = pool.ChunksFor(world_.count, ThreadPool::kMinPerThread) > 1;
  const std::int64_t per_thread = parallel ? 1 : blocks + 1;
  const int threads = pool.size();
  if (stripes_.size() < static_cast<std::size_t>(threads)) stripes_.resize(static_cast<std::size_t>(threads));
  for (StripeSums& s : stripes_) s = StripeSums{};
  // slots, then headings at them, then the pair sweep (which reads every
  // UAV's), then the per-UAV sums in id order
  pool.ForThreads(static_cast<std::int64_t>(n), parallel ? ThreadPool::kMinPerThread : static_cast<std::int64_t>(n) + 1,
                  [&](std::int64_t first, std::int64_t last, int) {
                    Slots(grid, static_cast<std::size_t>(first), static_cast<std::size_t>(last));
                  });
  pool.ForThreads(blocks, per_thread, [&](std::int64_t first, std::int64_t last, int) {
    for (auto b = static_cast<std::size_t>(first); b < static_cast<std::size_t>(last); ++b) Headings(state, b);
  });
  const GridFrame& frame = grid.frame();
  const std::int64_t rows = std::int64_t{frame.dims(1)} * frame.dims(2);
  if (grid.listed()) {
    ListedPairs(state, grid, stripes_[0]);
  } else {
    pool.ForThreads(rows, parallel ? 1 : rows + 1, [&](std::int64_t first, std::int64_t last, int thread) {
      Sweep(state, grid, first, last, parallel, stripes_[static_cast<std::size_t>(thread)]);
    });
  }
  pool.ForThreads(blocks, per_thread, [&](std::int64_t first, std::int64_t last, int) {
    for (auto b = static_cast<std::size_t>(first); b < static_cast<std::size_t>(last); ++b) Reduce(state, b);
  });
  BlockSums total;
  for (const BlockSums& s : blocks_) {
    total.speed += s.speed;
    total.wall += s.wall;
    total.order += s.order;
    total.corr += s.corr;
    total.neighbour_links += s.neighbour_links;
    total.flying += s.flying;
    total.lonely += s.lonely;
  }
  std::int64_t contacts = 0;
  for (const StripeSums& s : stripes_) contacts += s.contacts;
  // components and their sizes, over slots: from the sizes the listed pairs'
  // unions kept (a pass over the roots), or by a find a UAV (serial),
  // counting each root's component
  std::int32_t components = 0;
  std::int32_t smallest = 0;
  std::int32_t* size = size_.data();
  const Parents parent{slots_.data()};
  if (!grid.listed()) {
    std::fill(size, size + n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      if (slots_[k].live) ++size[static_cast<std::size_t>(FindRoot(parent, static_cast<std::int32_t>(k)))];
    }
  }
  // (branch-free: which slots are roots follows no pattern)
  smallest = std::numeric_limits<std::int32_t>::max();
  for (std::size_t k = 0; k < n; ++k) {
    const auto root =
        static_cast<std::int32_t>((slots_[k].live != 0) & (slots_[k].parent == static_cast<std::int32_t>(k)));
    const std::int32_t mask = -root;  // all ones at a root
    components += root;
    smallest = std::min(smallest, (size[k] & mask) | (std::numeric_limits<std::int32_t>::max() & ~mask));
  }
  if (components == 0) smallest = 0;

  // the per-step values; the cases a formula leaves undefined (no pair, one
  // UAV, none flying) as docs/metrics.md says
  const double flying = total.flying;
  const double pairs = flying * (flying - 1.0) / 2.0;
  SwarmFigures v;
  v.phi_coll = pairs > 0.0 ? static_cast<double>(contacts) / pairs : 0.0;
  v.safety = 1.0 - v.phi_coll;
  v.order = total.flying > 0 ? total.order / flying : 1.0;
  v.union_share = total.flying > 1 ? (flying - components) / (flying - 1.0) : 1.0;
  const double box_pairs = flying * params_.obstacles;
  v.obstacle_safety = box_pairs > 0.0 ? 1.0 - static_cast<double>(box_contacts) / box_pairs : 1.0;
  v.phi_vel = total.flying > 0 ? total.speed / flying : 0.0;
  v.phi_corr = total.neighbour_links > 0 ? total.corr / static_cast<double>(total.neighbour_links) : 0.0;
  v.phi_wall = total.flying > 0 ? total.wall / flying : 0.0;
  v.phi_disc = total.lonely;
  v.phi_cluster = smallest;
  // λ2: 0 exactly for a graph in pieces; estimated when it is whole, every
  // lambda_period_steps and on the first step it is whole again, held between
  if (total.flying >= 2 && components == 1) {
    if (!lambda_held_ || step % params_.lambda_period_steps == 0) {
      lambda_ = Connectivity(state, grid, total.flying);
      lambda_held_ = true;
    }
    v.connectivity = lambda_ / flying;
  } else {
    lambda_held_ = false;
    v.connectivity = 0.0;
  }
  v.fitness = SwarmFitness(v, params_);
  step_ = v;

  sums_.safety += v.safety;
  sums_.order += v.order;
  sums_.union_share += v.union_share;
  sums_.connectivity += v.connectivity;
  sums_.obstacle_safety += v.obstacle_safety;
  sums_.phi_vel += v.phi_vel;
  sums_.phi_corr += v.phi_corr;
  sums_.phi_coll += v.phi_coll;
  sums_.phi_wall += v.phi_wall;
  sums_.phi_disc += v.phi_disc;
  sums_.phi_cluster += v.phi_cluster;
  ++steps_;
  seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
}

SwarmFigures SwarmMetrics::Averages() const {
  if (steps_ == 0) {
    // nothing flown: the values of a swarm with no UAV flying
    SwarmFigures none;
    none.fitness = 0.0;
    return none;
  }
  const double k = static_cast<double>(steps_);
  SwarmFigures a;
  a.safety = sums_.safety / k;
  a.order = sums_.order / k;
  a.union_share = sums_.union_share / k;
  a.connectivity = sums_.connectivity / k;
  a.obstacle_safety = sums_.obstacle_safety / k;
  a.phi_vel = sums_.phi_vel / k;
  a.phi_corr = sums_.phi_corr / k;
  a.phi_coll = sums_.phi_coll / k;
  a.phi_wall = sums_.phi_wall / k;
  a.phi_disc = sums_.phi_disc / k;
  a.phi_cluster = sums_.phi_cluster / k;
  // Vásárhelyi's fitness is that of the time-averaged φ terms
  a.fitness = SwarmFitness(a, params_);
  return a;
}

}  // namespace triflock::sim
