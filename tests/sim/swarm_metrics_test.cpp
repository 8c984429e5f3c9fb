// The field's swarm metrics (docs/metrics.md) on hand-computed
// configurations, λ2 against known spectra, the grid against all pairs, and
// the observer's wiring in a flight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

#include "sim/swarm_metrics.hpp"
#include "sim_harness.hpp"
#include "triflock/core/types.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {
namespace {

// A world of `count` UAVs in a 10 x 10 x 3 m arena centred on x = y = 0
// (spacing 1 m: the neighbour range is 1.5 m; radius 0.1 m: contact below
// 0.2 m; speed 0.5 m/s; dt 0.02 s). Positions are set by hand.
WorldDef HandWorld(std::int32_t count) {
  WorldDef def;
  def.name = "hand";
  def.arena = {{-5, -5, 0}, {5, 5, 3}};
  def.swarm.count = count;
  def.swarm.leader_start = {0, 0, 1};
  def.mission.waypoints = {{4, 0, 1}};
  return def;
}

struct Uav {
  Vec3 p;      // m, position now
  Vec3 v;      // m/s, velocity over the last step
  bool failed = false;
};

// One step's swarm metrics of a hand-made configuration: the previous
// positions are p - v dt.
// (listed: the neighbour pairs from the contact sweep's list, as a one-thread
// flight finds them, instead of the metrics' own pair sweep)
SwarmFigures Measure(const World& world, const std::vector<Uav>& uavs, int threads = 1, std::int64_t box_contacts = 0,
                     bool listed = false) {
  SwarmState state(world);
  const double dt = world.def.sim.dt;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    state.x[i] = uavs[i].p.x - uavs[i].v.x * dt;
    state.y[i] = uavs[i].p.y - uavs[i].v.y * dt;
    state.z[i] = uavs[i].p.z - uavs[i].v.z * dt;
  }
  SwarmMetrics metrics(world);
  metrics.SetPrevious(state);
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    state.x[i] = uavs[i].p.x;
    state.y[i] = uavs[i].p.y;
    state.z[i] = uavs[i].p.z;
    state.failed[i] = uavs[i].failed ? kFailed : 0;
  }
  ThreadPool pool(threads);
  UavGrid grid(world, pool.size());
  grid.Build(state, 0);
  if (listed) {
    SensingHints hints(uavs.size());
    grid.ListNeighbours(SwarmMetricParamsOf(world).neighbour_range_m);
    grid.SweepPairs(pool, state, hints);
    EXPECT_TRUE(grid.listed());
  }
  metrics.Observe(pool, state, grid, 1, box_contacts);
  return metrics.step_values();
}

void ExpectFinite(const SwarmFigures& f) {
  for (double v : {f.safety, f.order, f.union_share, f.connectivity, f.obstacle_safety, f.phi_vel, f.phi_corr,
                   f.phi_coll, f.phi_wall, f.phi_disc, f.phi_cluster, f.fitness}) {
    EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(SwarmMetrics, ParamsFollowTheScenario) {
  WorldDef def = HandWorld(3);
  def.swarm.spacing = 2.0;
  def.uav.speed = 1.2;
  def.uav.radius = 0.15;
  const World world = BuildWorld(def);
  const SwarmMetricParams p = SwarmMetricParamsOf(world);
  EXPECT_DOUBLE_EQ(p.neighbour_range_m, 3.0);
  EXPECT_DOUBLE_EQ(p.contact_m, 0.3);
  EXPECT_DOUBLE_EQ(p.box_contact_m, 0.15);
  EXPECT_DOUBLE_EQ(p.v_flock, 1.2);
  EXPECT_DOUBLE_EQ(p.v_tol, 0.3);
  EXPECT_DOUBLE_EQ(p.r_tol, 2.0);
  EXPECT_EQ(p.lambda_period_steps, 50);
  EXPECT_DOUBLE_EQ(p.inside.min.z, 0.15);
  EXPECT_DOUBLE_EQ(p.inside.max.x, 4.85);
  // the radio bounds the range
  def.comms.range = 2.5;
  EXPECT_DOUBLE_EQ(SwarmMetricParamsOf(BuildWorld(def)).neighbour_range_m, 2.5);
}

// A path 0 - 1 - 2 (1 m apart) and UAV 3 alone, hovering: headings e_x,
// (cos 60°, sin 60°), e_y.
TEST(SwarmMetrics, PathAndLoneUav) {
  const World world = BuildWorld(HandWorld(4));
  const double c = 0.5, s = std::sqrt(3.0) / 2;
  const SwarmFigures f = Measure(world, {{{0, 0, 1}, {0.5, 0, 0}},
                                         {{1, 0, 1}, {0.5 * c, 0.5 * s, 0}},
                                         {{2, 0, 1}, {0, 0.5, 0}},
                                         {{-3, 2, 1}, {0, 0, 0}}});
  // order: UAV 0 sees 1 (0.5), UAV 1 sees 0 and 2 ((0.5 + s) / 2), UAV 2 sees 1
  // (s), UAV 3 none (counts 1)
  EXPECT_NEAR(f.order, (0.5 + (0.5 + s) / 2 + s + 1.0) / 4, 1e-6);
  // φ_corr: the two pairs, each from both ends
  EXPECT_NEAR(f.phi_corr, (0.5 + s) / 2, 1e-6);
  EXPECT_DOUBLE_EQ(f.phi_disc, 1.0);
  EXPECT_DOUBLE_EQ(f.phi_cluster, 1.0);
  EXPECT_DOUBLE_EQ(f.union_share, 2.0 / 3.0);  // (4 - 2 components) / 3
  EXPECT_EQ(f.connectivity, 0.0);              // in pieces
  EXPECT_NEAR(f.phi_vel, 1.5 / 4, 1e-9);
  EXPECT_EQ(f.safety, 1.0);
  EXPECT_EQ(f.phi_coll, 0.0);
  EXPECT_EQ(f.phi_wall, 0.0);
  EXPECT_EQ(f.obstacle_safety, 1.0);
  // φ_vel 0.375 = v_flock - v_tol: F_speed is 0
  EXPECT_EQ(f.fitness, 0.0);
}

TEST(SwarmMetrics, PathOfThreeHasLambdaTwoOne) {
  // the Laplacian of a path of three nodes has eigenvalues 0, 1, 3
  const World world = BuildWorld(HandWorld(3));
  const SwarmFigures f =
      Measure(world, {{{0, 0, 1}, {0.5, 0, 0}}, {{1, 0, 1}, {0.5, 0, 0}}, {{2, 0, 1}, {0.5, 0, 0}}});
  EXPECT_NEAR(f.connectivity, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(f.union_share, 1.0);
  EXPECT_DOUBLE_EQ(f.phi_cluster, 3.0);
  EXPECT_EQ(f.phi_disc, 0.0);
  EXPECT_NEAR(f.order, 1.0, 1e-6);
  EXPECT_NEAR(f.phi_corr, 1.0, 1e-6);
  // every F term 1 but F_corr: the fitness is φ_corr
  EXPECT_NEAR(f.fitness, f.phi_corr, 1e-12);
  // a triangle (0, 1, 2 within 1.5 m of each other) is K3: λ2 = 3
  const SwarmFigures k3 =
      Measure(world, {{{0, 0, 1}, {0.5, 0, 0}}, {{1, 0, 1}, {0.5, 0, 0}}, {{0.5, 0.8, 1}, {0.5, 0, 0}}});
  EXPECT_NEAR(k3.connectivity, 1.0, 1e-12);
}

TEST(SwarmMetrics, ContactsAndWalls) {
  const World world = BuildWorld(HandWorld(4));
  // UAVs 0 and 1 0.15 m apart (in contact, below 0.2 m); UAV 2 1 m out past
  // the +x face's inner limit (4.9 m), UAV 3 0.05 m below the floor's (0.1 m)
  const SwarmFigures f = Measure(world, {{{0, 0, 1}, {0.5, 0, 0}},
                                         {{0.15, 0, 1}, {0.5, 0, 0}},
                                         {{5.9, 0, 1}, {0.5, 0, 0}},
                                         {{-2, 0, 0.05}, {0.5, 0, 0}}},
                                 1, 2);
  EXPECT_NEAR(f.phi_coll, 1.0 / 6.0, 1e-15);  // one of six pairs
  EXPECT_NEAR(f.safety, 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(f.phi_wall, (1.0 + 0.05) / 4, 1e-12);
  // no obstacle boxes in this world: obstacle safety stays 1 whatever is passed
  EXPECT_EQ(f.obstacle_safety, 1.0);
  WorldDef def = HandWorld(4);
  def.obstacles = {{{3, 3, 0}, {4, 4, 3}}, {{-4, -4, 0}, {-3, -3, 3}}};
  const World boxed = BuildWorld(def);
  const SwarmFigures g = Measure(boxed, {{{0, 0, 1}, {0.5, 0, 0}},
                                         {{1, 0, 1}, {0.5, 0, 0}},
                                         {{2, 0, 1}, {0.5, 0, 0}},
                                         {{-2, 0, 1}, {0.5, 0, 0}}},
                                 1, 2);
  EXPECT_DOUBLE_EQ(g.obstacle_safety, 1.0 - 2.0 / 8.0);  // 2 of 4 UAVs x 2 boxes
}

TEST(SwarmMetrics, FailedUavsAreOutOfTheFlock) {
  const World world = BuildWorld(HandWorld(3));
  // UAV 1, failed, would join 0 and 2 into one path: without it they are two
  const SwarmFigures f = Measure(world, {{{0, 0, 1}, {0.5, 0, 0}},
                                         {{1, 0, 1}, {0, 0, -0.5}, true},
                                         {{2, 0, 1}, {0.5, 0, 0}}});
  EXPECT_DOUBLE_EQ(f.phi_disc, 2.0);
  EXPECT_DOUBLE_EQ(f.union_share, 0.0);  // (2 - 2) / 1
  EXPECT_DOUBLE_EQ(f.phi_cluster, 1.0);
  EXPECT_NEAR(f.phi_vel, 0.5, 1e-9);
  EXPECT_EQ(f.connectivity, 0.0);
}

TEST(SwarmMetrics, OneUavAndNoneFlyingAreFinite) {
  const World one = BuildWorld(HandWorld(1));
  const SwarmFigures f = Measure(one, {{{0, 0, 1}, {0.5, 0, 0}}});
  ExpectFinite(f);
  EXPECT_EQ(f.order, 1.0);
  EXPECT_EQ(f.union_share, 1.0);
  EXPECT_EQ(f.safety, 1.0);
  EXPECT_EQ(f.connectivity, 0.0);
  EXPECT_EQ(f.phi_corr, 0.0);
  EXPECT_EQ(f.phi_disc, 1.0);
  EXPECT_EQ(f.phi_cluster, 1.0);
  const World two = BuildWorld(HandWorld(2));
  const SwarmFigures none = Measure(two, {{{0, 0, 1}, {0, 0, 0}, true}, {{1, 0, 1}, {0, 0, 0}, true}});
  ExpectFinite(none);
  EXPECT_EQ(none.phi_cluster, 0.0);
  EXPECT_EQ(none.phi_disc, 0.0);
  EXPECT_EQ(none.phi_vel, 0.0);
  EXPECT_EQ(none.fitness, 0.0);
}

TEST(SwarmMetrics, FitnessTerms) {
  EXPECT_EQ(FitnessF1(2.0, 1.0, 0.5), 1.0);
  EXPECT_EQ(FitnessF1(0.5, 1.0, 0.5), 0.0);
  EXPECT_NEAR(FitnessF1(0.75, 1.0, 0.5), 0.5, 1e-15);
  EXPECT_NEAR(FitnessF2(2.0, 2.0), std::exp(-1.0), 1e-15);
  EXPECT_EQ(FitnessF3(0.0, 0.1), 1.0);
  EXPECT_NEAR(FitnessF3(0.1, 0.1), 0.25, 1e-15);
  // N = 10: F_speed 0.5, F_coll 1/4, F_disc 1, F_wall e^-1, F_corr 0.8, F_cluster 0.5
  SwarmMetricParams p;
  p.swarm_size = 10;
  p.v_flock = 0.5;
  p.v_tol = 0.125;
  p.a_tol = 3e-5;
  p.r_tol = 1.0;
  SwarmFigures phi;
  phi.phi_vel = 0.5 - 0.0625;
  phi.phi_coll = 3e-5;
  phi.phi_disc = 0.0;
  phi.phi_wall = 1.0;
  phi.phi_corr = 0.8;
  phi.phi_cluster = 1.0;  // N / 10: half way up F_cluster
  EXPECT_NEAR(SwarmFitness(phi, p), 0.5 * 0.25 * std::exp(-1.0) * 0.8 * 0.5, 1e-15);
  phi.phi_corr = -0.3;  // anti-aligned: F_corr clamps to 0
  EXPECT_EQ(SwarmFitness(phi, p), 0.0);
}

// adjacency lists of an undirected graph given by its edges
struct Graph {
  std::vector<std::int32_t> offsets, neighbours;
};
Graph Lists(std::int32_t n, const std::vector<std::pair<std::int32_t, std::int32_t>>& edges) {
  std::vector<std::vector<std::int32_t>> adj(static_cast<std::size_t>(n));
  for (auto [a, b] : edges) {
    adj[static_cast<std::size_t>(a)].push_back(b);
    adj[static_cast<std::size_t>(b)].push_back(a);
  }
  Graph g;
  g.offsets.push_back(0);
  for (const auto& list : adj) {
    g.neighbours.insert(g.neighbours.end(), list.begin(), list.end());
    g.offsets.push_back(static_cast<std::int32_t>(g.neighbours.size()));
  }
  return g;
}

double Lambda2(std::int32_t n, const std::vector<std::pair<std::int32_t, std::int32_t>>& edges) {
  const Graph g = Lists(n, edges);
  LanczosWorkspace ws;
  return AlgebraicConnectivity(g.offsets, g.neighbours, ws);
}

// every eigenvalue of a small dense symmetric matrix (cyclic Jacobi), ascending
std::vector<double> DenseEigenvalues(std::vector<double> a, std::size_t n) {
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0.0;
    for (std::size_t p = 0; p < n; ++p) {
      for (std::size_t q = p + 1; q < n; ++q) off += a[p * n + q] * a[p * n + q];
    }
    if (off < 1e-26) break;
    for (std::size_t p = 0; p < n; ++p) {
      for (std::size_t q = p + 1; q < n; ++q) {
        const double apq = a[p * n + q];
        if (std::fabs(apq) < 1e-300) continue;
        const double theta = (a[q * n + q] - a[p * n + p]) / (2 * apq);
        const double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (std::size_t k = 0; k < n; ++k) {
          const double akp = a[k * n + p], akq = a[k * n + q];
          a[k * n + p] = c * akp - s * akq;
          a[k * n + q] = s * akp + c * akq;
        }
        for (std::size_t k = 0; k < n; ++k) {
          const double apk = a[p * n + k], aqk = a[q * n + k];
          a[p * n + k] = c * apk - s * aqk;
          a[q * n + k] = s * apk + c * aqk;
        }
      }
    }
  }
  std::vector<double> d(n);
  for (std::size_t k = 0; k < n; ++k) d[k] = a[k * n + k];
  std::sort(d.begin(), d.end());
  return d;
}

TEST(SwarmMetrics, LambdaTwoOfKnownGraphs) {
  EXPECT_NEAR(Lambda2(3, {{0, 1}, {1, 2}}), 1.0, 1e-12);              // path P3: 0, 1, 3
  EXPECT_NEAR(Lambda2(4, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}), 4.0, 1e-12);  // K4
  EXPECT_NEAR(Lambda2(5, {{0, 1}, {0, 2}, {0, 3}, {0, 4}}), 1.0, 1e-12);  // star S5: 0, 1, 1, 1, 5
  EXPECT_NEAR(Lambda2(2, {{0, 1}}), 2.0, 1e-12);
  std::vector<std::pair<std::int32_t, std::int32_t>> cycle;
  for (std::int32_t k = 0; k < 12; ++k) cycle.push_back({k, (k + 1) % 12});
  EXPECT_NEAR(Lambda2(12, cycle), 2.0 - 2.0 * std::cos(2.0 * core::kPiD / 12.0), 1e-10);
  EXPECT_EQ(Lambda2(1, {}), 0.0);
}

TEST(SwarmMetrics, LambdaTwoMatchesADenseSolver) {
  // a random connected graph of 50 nodes (a spanning path plus random edges):
  // within the steps that make Lanczos exact
  std::mt19937_64 rng(7);
  const std::int32_t n = 50;
  std::vector<std::pair<std::int32_t, std::int32_t>> edges;
  std::vector<double> lap(static_cast<std::size_t>(n * n), 0.0);
  auto add = [&](std::int32_t a, std::int32_t b) {
    edges.push_back({a, b});
    lap[static_cast<std::size_t>(a * n + b)] -= 1;
    lap[static_cast<std::size_t>(b * n + a)] -= 1;
    lap[static_cast<std::size_t>(a * n + a)] += 1;
    lap[static_cast<std::size_t>(b * n + b)] += 1;
  };
  for (std::int32_t k = 0; k + 1 < n; ++k) add(k, k + 1);
  for (int e = 0; e < 40; ++e) {
    const auto a = static_cast<std::int32_t>(rng() % n), b = static_cast<std::int32_t>(rng() % n);
    if (a != b && std::abs(a - b) != 1) add(a, b);
  }
  const double want = DenseEigenvalues(lap, static_cast<std::size_t>(n))[1];
  EXPECT_GT(want, 1e-3);
  EXPECT_NEAR(Lambda2(n, edges), want, 1e-9 * std::max(1.0, want));
  // beyond kLanczosSteps + 1 nodes an upper estimate: a path of 300 nodes
  std::vector<std::pair<std::int32_t, std::int32_t>> path;
  for (std::int32_t k = 0; k + 1 < 300; ++k) path.push_back({k, k + 1});
  EXPECT_GE(Lambda2(300, path), 2.0 - 2.0 * std::cos(core::kPiD / 300.0) - 1e-12);
}

// The reference: every pair, straight from the formulas (docs/metrics.md).
SwarmFigures AllPairs(const World& world, const std::vector<Uav>& uavs) {
  const SwarmMetricParams p = SwarmMetricParamsOf(world);
  const std::size_t n = uavs.size();
  std::vector<Vec3> unit(n);
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), std::size_t{0});
  auto find = [&](std::size_t k) {
    while (root[k] != k) k = root[k];
    return k;
  };
  double flying = 0, speed = 0, wall = 0, order = 0, corr = 0, links = 0, contacts = 0, lonely = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (uavs[i].failed) continue;
    const Vec3 v = uavs[i].v;
    const double s = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (s > p.still_mps) unit[i] = {v.x / s, v.y / s, v.z / s};
    flying += 1;
    speed += s;
    const Vec3 q = uavs[i].p;
    const double gx = std::max({p.inside.min.x - q.x, 0.0, q.x - p.inside.max.x});
    const double gy = std::max({p.inside.min.y - q.y, 0.0, q.y - p.inside.max.y});
    const double gz = std::max({p.inside.min.z - q.z, 0.0, q.z - p.inside.max.z});
    wall += std::sqrt(gx * gx + gy * gy + gz * gz);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (uavs[i].failed) continue;
    double align = 0;
    int count = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || uavs[j].failed) continue;
      const Vec3 e = uavs[j].p - uavs[i].p;
      const double d2 = e.x * e.x + e.y * e.y + e.z * e.z;
      if (d2 > p.neighbour_range_m * p.neighbour_range_m) continue;
      ++count;
      align += unit[i].x * unit[j].x + unit[i].y * unit[j].y + unit[i].z * unit[j].z;
      if (j > i) {
        if (d2 < p.contact_m * p.contact_m) contacts += 1;
        root[find(i)] = find(j);
      }
    }
    order += count > 0 ? align / count : 1.0;
    corr += align;
    links += count;
    if (count == 0) lonely += 1;
  }
  std::vector<int> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!uavs[i].failed) ++size[find(i)];
  }
  double components = 0, smallest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (size[i] == 0) continue;
    smallest = components == 0 ? size[i] : std::min<double>(smallest, size[i]);
    components += 1;
  }
  SwarmFigures f;
  const double pairs = flying * (flying - 1) / 2;
  f.phi_coll = contacts / pairs;
  f.safety = 1 - f.phi_coll;
  f.order = order / flying;
  f.union_share = (flying - components) / (flying - 1);
  f.phi_vel = speed / flying;
  f.phi_corr = corr / links;
  f.phi_wall = wall / flying;
  f.phi_disc = lonely;
  f.phi_cluster = smallest;
  return f;
}

TEST(SwarmMetrics, GridMatchesAllPairsOnFiveHundredUavs) {
  // 500 UAVs at random in a 30 x 30 x 3 m box (a few outside the arena's
  // inner limits), random velocities, every 17th failed: many clusters
  WorldDef def = HandWorld(500);
  def.arena = {{-15, -15, 0}, {15, 15, 3}};
  const World world = BuildWorld(def);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Uav> uavs(500);
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    uavs[i].p = {-15.5 + 31 * u(rng), -15.5 + 31 * u(rng), 3.1 * u(rng)};
    uavs[i].v = i % 11 == 0 ? Vec3{0, 0, 0} : Vec3{u(rng) - 0.5, u(rng) - 0.5, 0.2 * (u(rng) - 0.5)};
    uavs[i].failed = i % 17 == 0;
  }
  // a few pairs in contact
  for (std::size_t i = 1; i < 40; i += 13) uavs[i + 1].p = uavs[i].p + Vec3{0.1, 0.05, 0};
  const SwarmFigures want = AllPairs(world, uavs);
  const SwarmFigures got = Measure(world, uavs);
  EXPECT_GT(want.phi_coll, 0.0);
  EXPECT_GT(want.phi_disc, 10.0);
  EXPECT_GT(want.union_share, 0.3);
  EXPECT_NEAR(got.phi_coll, want.phi_coll, 1e-15);
  EXPECT_NEAR(got.safety, want.safety, 1e-15);
  EXPECT_NEAR(got.order, want.order, 1e-6);   // headings are kept as floats
  EXPECT_NEAR(got.phi_corr, want.phi_corr, 1e-6);
  EXPECT_NEAR(got.phi_vel, want.phi_vel, 1e-9);
  EXPECT_NEAR(got.phi_wall, want.phi_wall, 1e-9);
  EXPECT_EQ(got.union_share, want.union_share);
  EXPECT_EQ(got.phi_disc, want.phi_disc);
  EXPECT_EQ(got.phi_cluster, want.phi_cluster);
  EXPECT_EQ(got.connectivity, 0.0);
  // the same bits on three threads
  const SwarmFigures three = Measure(world, uavs, 3);
  EXPECT_EQ(std::memcmp(&three, &got, sizeof got), 0);

}

TEST(SwarmMetrics, PairSweepBeyondACellAndAcrossThreadsMatchesAllPairs) {
  // the neighbour range wider than the grid's cells (2 cells of reach), flat
  // and divided in height, many UAVs a cell: every pair once, and both ends'
  // sums the same bits whichever rows each thread sweeps
  struct Case {
    double spacing;
    Box arena;
  };
  for (const Case& c : {Case{2.0, {{-15, -15, 0}, {15, 15, 3}}}, Case{1.0, {{-10, -10, 0}, {10, 10, 20}}}}) {
    WorldDef def = HandWorld(2000);
    def.swarm.spacing = c.spacing;
    def.arena = {c.arena.min, c.arena.max};
    const World world = BuildWorld(def);
    ASSERT_GT(SwarmMetricParamsOf(world).neighbour_range_m, world.uav_cell_m);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vec3 size = c.arena.max - c.arena.min;
    std::vector<Uav> uavs(2000);
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      uavs[i].p = c.arena.min + Vec3{size.x * u(rng), size.y * u(rng), size.z * u(rng)};
      uavs[i].v = i % 7 == 0 ? Vec3{0, 0, 0} : Vec3{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      uavs[i].failed = i % 23 == 0;
    }
    const SwarmFigures want = AllPairs(world, uavs);
    const SwarmFigures got = Measure(world, uavs);
    EXPECT_GT(want.phi_corr, -1.0);
    EXPECT_NEAR(got.phi_coll, want.phi_coll, 1e-15);
    EXPECT_NEAR(got.order, want.order, 1e-6);
    EXPECT_NEAR(got.phi_corr, want.phi_corr, 1e-6);
    EXPECT_EQ(got.union_share, want.union_share);
    EXPECT_EQ(got.phi_disc, want.phi_disc);
    EXPECT_EQ(got.phi_cluster, want.phi_cluster);
    for (int threads : {2, 3}) {
      const SwarmFigures more = Measure(world, uavs, threads);
      EXPECT_EQ(std::memcmp(&more, &got, sizeof got), 0) << threads << " threads, spacing " << c.spacing;
    }
  }
}

TEST(SwarmMetrics, ContactSweepsListMatchesThePairSweep) {
  // a neighbour range narrower than the cells (spacing 0.5 m: 0.75 m; cells
  // of at least 1 m): a one-thread flight takes the neighbour pairs from the
  // contact sweep's list; the same bits as the metrics' own sweep
  WorldDef def = HandWorld(600);
  def.swarm.spacing = 0.5;
  def.arena = {{-10, -10, 0}, {10, 10, 3}};
  const World world = BuildWorld(def);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Uav> uavs(600);
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    uavs[i].p = {-10 + 20 * u(rng), -10 + 20 * u(rng), 3 * u(rng)};
    uavs[i].v = i % 9 == 0 ? Vec3{0, 0, 0} : Vec3{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
    uavs[i].failed = i % 19 == 0;
  }
  for (std::size_t i = 1; i < 60; i += 11) uavs[i + 1].p = uavs[i].p + Vec3{0.1, 0.05, 0};
  const SwarmFigures want = AllPairs(world, uavs);
  const SwarmFigures got = Measure(world, uavs);
  const SwarmFigures listed = Measure(world, uavs, 1, 0, true);
  EXPECT_GT(want.phi_coll, 0.0);
  EXPECT_NEAR(got.order, want.order, 1e-6);
  EXPECT_EQ(got.phi_cluster, want.phi_cluster);
  EXPECT_EQ(std::memcmp(&listed, &got, sizeof got), 0);
}

TEST(SwarmMetrics, ObserverReportsThemAndTheFlightIsTheSame) {
  // one UAV starting 0.05 m from a box (touching it), another box far away:
  // the first step's obstacle safety is 1 - 1 / (1 x 2)
  WorldDef def = testing::SoloWorld({1, 0, 1}, {8, 0, 1}, {{{1.15, 2, 0}, {2, 3, 3}}, {{-1.5, -1, 0}, {0.95, 1, 3}}});
  const World world = BuildWorld(def);
  Simulation on(world, 1), off(world, 1);
  off.set_swarm_metrics(false);
  on.Step();
  off.Step();
  ASSERT_TRUE(on.last_summary().swarm.has_value());
  EXPECT_DOUBLE_EQ(on.last_summary().swarm->obstacle_safety, 0.5);
  EXPECT_FALSE(off.last_summary().swarm.has_value());
  for (int k = 0; k < 200; ++k) {
    on.Step();
    off.Step();
  }
  EXPECT_EQ(on.x(), off.x());
  EXPECT_EQ(on.y(), off.y());
  EXPECT_EQ(on.z(), off.z());
  const Metrics m = on.metrics();
  ASSERT_TRUE(m.swarm.has_value());
  EXPECT_FALSE(off.metrics().swarm.has_value());
  ExpectFinite(*m.swarm);
  EXPECT_EQ(m.swarm->phi_disc, 1.0);  // alone all the way
  EXPECT_GT(m.swarm->phi_vel, 0.0);
}

}  // namespace
}  // namespace triflock::sim
