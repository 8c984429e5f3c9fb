#include "swarm_metrics.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include "triflock/core/types.hpp"
#include "triflock/sim/random.hpp"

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

// The union-find forest, shared by the threads: a root is linked under the
// smaller of two roots, so parent[k] <= k and any ancestor a racing path
// halving stores is a valid one; the partition (and so every count) is the
// same whichever thread links first.
std::int32_t FindRoot(std::int32_t* parent, std::int32_t k) {
  for (;;) {
    const std::int32_t p = std::atomic_ref<std::int32_t>(parent[k]).load(std::memory_order_relaxed);
    if (p == k) return k;
    const std::int32_t g = std::atomic_ref<std::int32_t>(parent[p]).load(std::memory_order_relaxed);
    if (g != p) std::atomic_ref<std::int32_t>(parent[k]).store(g, std::memory_order_relaxed);
    k = g;
  }
}

void Unite(std::int32_t* parent, std::int32_t a, std::int32_t b) {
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

// the distance from p to the box (0 inside)
double DistanceOutside(const Box& box, Vec3 p) {
  const double gx = std::max({box.min.x - p.x, 0.0, p.x - box.max.x});
  const double gy = std::max({box.min.y - p.y, 0.0, p.y - box.max.y});
  const double gz = std::max({box.min.z - p.z, 0.0, p.z - box.max.z});
  return std::sqrt(gx * gx + gy * gy + gz * gz);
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
  const std::size_t steps = std::min<std::size_t>(n - 1, kLanczosSteps);
  ws.basis.resize((steps + 1) * n);
  ws.w.resize(n);
  ws.alpha.clear();
  ws.beta.clear();
  double* w = ws.w.data();
  auto vec = [&](std::size_t k) { return ws.basis.data() + k * n; };
  auto dot = [n](const double* a, const double* b) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
    return s;
  };
  // w minus its mean: the Laplacian's kernel (the constant vector) is kept out
  auto deflate = [n](double* v) {
    double mean = 0.0;
    for (std::size_t i = 0; i < n; ++i) mean += v[i];
    mean /= static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) v[i] -= mean;
  };
  auto scale = [n](double* v, double f) {
    for (std::size_t i = 0; i < n; ++i) v[i] *= f;
  };
  // a fixed start with a share of every eigenvector (in general): hashed ids
  double* q0 = vec(0);
  for (std::size_t i = 0; i < n; ++i) q0[i] = UnitFromBits(SplitMix64(i + 0x5eed)) - 0.5;
  deflate(q0);
  scale(q0, 1.0 / std::sqrt(dot(q0, q0)));
  for (std::size_t k = 0; k < steps; ++k) {
    const double* q = vec(k);
    for (std::size_t i = 0; i < n; ++i) {  // w = L q
      double s = static_cast<double>(offsets[i + 1] - offsets[i]) * q[i];
      for (std::int32_t e = offsets[i]; e < offsets[i + 1]; ++e) s -= q[static_cast<std::size_t>(neighbours[e])];
      w[i] = s;
    }
    const double a = dot(w, q);
    ws.alpha.push_back(a);
    if (k + 1 == steps) break;
    // full reorthogonalisation, twice (rounding would otherwise bring back
    // the converged directions and the constant vector)
    for (int pass = 0; pass < 2; ++pass) {
      deflate(w);
      for (std::size_t l = 0; l <= k; ++l) {
        const double* ql = vec(l);
        const double c = dot(w, ql);
        for (std::size_t i = 0; i < n; ++i) w[i] -= c * ql[i];
      }
    }
    const double b = std::sqrt(dot(w, w));
    // an invariant subspace: its eigenvalues are exact, and hold the smallest
    // (the start has a share of every eigenvector)
    if (!(b > 1e-10 * (std::fabs(a) + 1.0))) break;
    ws.beta.push_back(b);
    double* next = vec(k + 1);
    for (std::size_t i = 0; i < n; ++i) next[i] = w[i] / b;
  }
  ws.beta.resize(ws.alpha.size() - 1);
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
  ux_.assign(n, 0.0f);
  uy_.assign(n, 0.0f);
  uz_.assign(n, 0.0f);
  parent_.resize(n);
  cluster_size_.assign(n, 0);
  blocks_.resize((n + kSwarmBlock - 1) / kSwarmBlock);
}

void SwarmMetrics::SetPrevious(const SwarmState& state) {
  prev_x_ = state.x;
  prev_y_ = state.y;
  prev_z_ = state.z;
}

void SwarmMetrics::Headings(const SwarmState& state, std::size_t block) {
  // per UAV: the velocity over the step just flown, its unit vector, the
  // distance outside the arena; the previous positions move on
  const auto n = static_cast<std::size_t>(world_.count);
  const double inv_dt = 1.0 / world_.def.sim.dt;
  const std::size_t begin = block * kSwarmBlock;
  const std::size_t end = std::min(n, begin + kSwarmBlock);
  BlockSums sums;
  for (std::size_t i = begin; i < end; ++i) {
    parent_[i] = static_cast<std::int32_t>(i);
    const double x = state.x[i], y = state.y[i], z = state.z[i];
    const double vx = (x - prev_x_[i]) * inv_dt;
    const double vy = (y - prev_y_[i]) * inv_dt;
    const double vz = (z - prev_z_[i]) * inv_dt;
    prev_x_[i] = x;
    prev_y_[i] = y;
    prev_z_[i] = z;
    float hx = 0.0f, hy = 0.0f, hz = 0.0f;
    if (!state.failed[i]) {
      const double speed = std::sqrt(vx * vx + vy * vy + vz * vz);
      if (speed > params_.still_mps) {
        hx = static_cast<float>(vx / speed);
        hy = static_cast<float>(vy / speed);
        hz = static_cast<float>(vz / speed);
      }
      sums.speed += speed;
      sums.wall += DistanceOutside(params_.inside, {x, y, z});
      ++sums.flying;
    }
    ux_[i] = hx;
    uy_[i] = hy;
    uz_[i] = hz;
  }
  blocks_[block] = sums;
}

void SwarmMetrics::Neighbours(const SwarmState& state, const UavGrid& grid, std::size_t block, bool parallel) {
  // per flying UAV: its neighbours (flying UAVs within the range), their
  // heading alignment, contacts and the union-find links (each pair once,
  // from its smaller id)
  const auto n = static_cast<std::size_t>(world_.count);
  const std::size_t begin = block * kSwarmBlock;
  const std::size_t end = std::min(n, begin + kSwarmBlock);
  const double contact2 = params_.contact_m * params_.contact_m;
  const std::uint8_t* failed = state.failed.data();
  const double* xs = state.x.data();
  const double* ys = state.y.data();
  const double* zs = state.z.data();
  std::int32_t* parent = parent_.data();
  BlockSums& sums = blocks_[block];
  for (std::size_t i = begin; i < end; ++i) {
    if (failed[i]) continue;
    const double hx = ux_[i], hy = uy_[i], hz = uz_[i];
    std::int32_t links = 0;
    double align = 0.0;
    grid.ForNeighbours(state, i, params_.neighbour_range_m, [&](std::size_t j) {
      if (failed[j]) return;
      ++links;
      align += hx * static_cast<double>(ux_[j]) + hy * static_cast<double>(uy_[j]) + hz * static_cast<double>(uz_[j]);
      if (j < i) return;
      const double ex = xs[j] - xs[i], ey = ys[j] - ys[i], ez = zs[j] - zs[i];
      if (ex * ex + ey * ey + ez * ez < contact2) ++sums.contacts;
      if (parallel) {
        Unite(parent, static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
      } else {
        // one thread: no other writer, so plain stores (the same forest)
        std::int32_t a = static_cast<std::int32_t>(i), b = static_cast<std::int32_t>(j);
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        while (parent[b] != b) b = parent[b] = parent[parent[b]];
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    });
    sums.order += links > 0 ? align / links : 1.0;  // a UAV without neighbours counts 1 (SwarmLab)
    sums.corr += align;
    sums.neighbour_links += links;
    if (links == 0) ++sums.lonely;
  }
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
  // headings first: the neighbour pass reads every UAV's
  pool.ForThreads(blocks, per_thread, [&](std::int64_t first, std::int64_t last, int) {
    for (auto b = static_cast<std::size_t>(first); b < static_cast<std::size_t>(last); ++b) Headings(state, b);
  });
  pool.ForThreads(blocks, per_thread, [&](std::int64_t first, std::int64_t last, int) {
    for (auto b = static_cast<std::size_t>(first); b < static_cast<std::size_t>(last); ++b) {
      Neighbours(state, grid, b, parallel);
    }
  });
  BlockSums total;
  for (const BlockSums& s : blocks_) {
    total.speed += s.speed;
    total.wall += s.wall;
    total.order += s.order;
    total.corr += s.corr;
    total.neighbour_links += s.neighbour_links;
    total.contacts += s.contacts;
    total.flying += s.flying;
    total.lonely += s.lonely;
  }
  // components and their sizes (serial: a find a UAV)
  std::int32_t components = 0;
  std::int32_t smallest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!state.failed[i]) ++cluster_size_[static_cast<std::size_t>(FindRoot(parent_.data(), static_cast<std::int32_t>(i)))];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (state.failed[i] || parent_[i] != static_cast<std::int32_t>(i)) continue;
    ++components;
    smallest = components == 1 ? cluster_size_[i] : std::min(smallest, cluster_size_[i]);
  }
  for (std::size_t i = 0; i < n; ++i) cluster_size_[i] = 0;

  // the per-step values; the cases a formula leaves undefined (no pair, one
  // UAV, none flying) as docs/metrics.md says
  const double flying = total.flying;
  const double pairs = flying * (flying - 1.0) / 2.0;
  SwarmFigures v;
  v.phi_coll = pairs > 0.0 ? static_cast<double>(total.contacts) / pairs : 0.0;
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
