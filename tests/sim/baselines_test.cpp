// The baselines (docs/baselines.md): each rule on a configuration computed by
// hand, and each paper's signature behaviour flown by the simulator.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "triflock/scenario/scenario.hpp"
#include "triflock/sim/baselines.hpp"
#include "triflock/sim/random.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/swarm_controller.hpp"

namespace triflock::sim {
namespace {

constexpr double kTight = 1e-9;

void ExpectNear(Vec3 got, Vec3 want, double tolerance = kTight) {
  EXPECT_NEAR(got.x, want.x, tolerance);
  EXPECT_NEAR(got.y, want.y, tolerance);
  EXPECT_NEAR(got.z, want.z, tolerance);
}

double Distance(Vec3 a, Vec3 b) { return std::sqrt(Dot(a - b, a - b)); }

// --- the rules, by hand

TEST(ReynoldsRule, OneNeighbourSeparatesAlignsAndCoheres) {
  ReynoldsParams p;
  p.r_sep = 1.0;
  p.r_neighbour = 2.0;
  p.v_max = 0.5;
  p.f_max = 2.0;
  const FlockAgent self{{0, 0, 0}, {0, 0, 0}};
  const FlockAgent neighbour{{0.5, 0, 0}, {0, 0.5, 0}};
  // separation: unit(-x) at v_max, (desired - v) / dt = 25 m/s² limited to 2, weight 1.5: -3 x
  // alignment: +y at v_max, limited to 2: +2 y; cohesion: toward (0.5, 0, 0), limited: +2 x
  // goal: at the UAV itself, nothing. a = (-1, 2, 0); v' = v + dt a
  const Vec3 v = ReynoldsVelocity(p, self, std::span(&neighbour, 1), {}, self.position, 0.02);
  ExpectNear(v, {-0.02, 0.04, 0});
  // beyond R nothing acts
  const FlockAgent far{{2.5, 0, 0}, {0, 0.5, 0}};
  ExpectNear(ReynoldsVelocity(p, self, std::span(&far, 1), {}, self.position, 0.02), {0, 0, 0});
}

TEST(ReynoldsRule, AnObstacleReadingIsANeighbourInTheSeparation) {
  ReynoldsParams p;
  p.r_sep = 1.0;
  p.r_neighbour = 2.0;
  p.v_max = 0.5;
  p.f_max = 2.0;
  const FlockAgent self{{1, 1, 1}, {0, 0, 0}};
  const ProximityPoint wall{{1, 0, 0}, 0.4};
  // separation away from the wall (-x), limited to 2 m/s², weight 1.5; the goal term seeks +y
  const Vec3 goal{1, 5, 1};
  const Vec3 v = ReynoldsVelocity(p, self, {}, std::span(&wall, 1), goal, 0.02);
  ExpectNear(v, {-0.06, 0.04, 0});
}

TEST(OlfatiSaberRule, SigmaNormBumpAndActionFunction) {
  using namespace olfati_saber;
  EXPECT_NEAR(SigmaNorm({7, 0, 0}, 0.1), 14.289915602982237, 1e-12);  // (sqrt(5.9) - 1) / 0.1
  EXPECT_NEAR(SigmaNorm({3, 4, 0}, 0.1), (std::sqrt(3.5) - 1) / 0.1, 1e-12);
  EXPECT_EQ(Bump(0.1, 0.2), 1.0);
  EXPECT_NEAR(Bump(0.6, 0.2), 0.5, 1e-12);  // 1/2 (1 + cos(pi 0.4 / 0.8))
  EXPECT_EQ(Bump(1.1, 0.2), 0.0);
  EXPECT_EQ(Phi(0, 5, 5), 0.0);             // a = b: c = 0, phi(0) = 0
  EXPECT_NEAR(Phi(1, 5, 5), 5 / std::sqrt(2.0), 1e-12);
  // phi_alpha vanishes at the lattice distance and beyond r
  EXPECT_NEAR(PhiAlpha(14.289915602982237, 18.383, 14.289915602982237, 0.2, 5, 5), 0.0, 1e-12);
  EXPECT_EQ(PhiAlpha(19.0, 18.383, 14.29, 0.2, 5, 5), 0.0);
}

OlfatiSaberParams PaperOlfatiSaber() {
  WorldDef def;
  def.swarm.spacing = 1.0;
  return ResolveOlfatiSaber(def);  // d = 1: 7 paper units a metre
}

TEST(OlfatiSaberRule, OneNeighbourAtHalfTheSpacingPushesAway) {
  const OlfatiSaberParams p = PaperOlfatiSaber();
  const FlockAgent self{{0, 0, 0}, {0, 0, 0}};
  const FlockAgent neighbour{{0.5, 0, 0}, {0, 0, 0}};
  // z = 3.5 units: |z|_s = 4.91643, r_a = 18.38309, d_a = 14.28992; rho(0.26744) = 0.98257,
  // phi(-9.37348) = -4.97178; n = 2.34641; u = 3 (-4.88511)(2.34641) = -34.3873 units/s² = -4.91248 m/s²
  const Vec3 u = OlfatiSaberAcceleration(p, self, std::span(&neighbour, 1), {}, self.position);
  ExpectNear(u, {-4.912476714883067, 0, 0}, 1e-9);
  // at the lattice distance the gradient term is zero; the consensus term pulls velocities together
  const FlockAgent at_d{{1.0, 0, 0}, {0.1, 0, 0}};
  const Vec3 u_d = OlfatiSaberAcceleration(p, self, std::span(&at_d, 1), {}, self.position);
  const double a_ij = olfati_saber::Bump(olfati_saber::SigmaNorm({7, 0, 0}, 0.1) / 18.383093559370867, 0.2);
  ExpectNear(u_d, {p.c2_alpha * a_ij * 0.1, 0, 0}, 1e-9);
}

TEST(OlfatiSaberRule, BetaAgentAtAReadingAndGammaAgentAtTheGoal) {
  const OlfatiSaberParams p = PaperOlfatiSaber();
  const FlockAgent self{{0, 0, 0}, {0, 0, 0}};
  const ProximityPoint wall{{1, 0, 0}, 0.3};
  // z = 2.1 units: |z|_s = 2.00417, d_b = 6.62528, b = 1, phi_b = sigma1(-4.62111) - 1 = -1.97738,
  // n = 1.74935; u = 20 (-1.97738)(1.74935) / 7 = -9.88346 m/s²
  ExpectNear(OlfatiSaberAcceleration(p, self, {}, std::span(&wall, 1), self.position), {-9.8834561520883, 0, 0}, 1e-9);
  // a reading beyond r' = 0.72 m makes no beta-agent
  const ProximityPoint far_wall{{1, 0, 0}, 0.8};
  ExpectNear(OlfatiSaberAcceleration(p, self, {}, std::span(&far_wall, 1), self.position), {0, 0, 0});
  // the goal 1 m ahead: e = -7 units, -c1 e / sqrt(1 + 49) = 4.94975 units/s² = 0.70711 m/s²
  ExpectNear(OlfatiSaberAcceleration(p, self, {}, {}, {1, 0, 0}), {5.0 / std::sqrt(50.0), 0, 0}, 1e-12);
  // damping toward the goal at rest: -c2_gamma v
  const FlockAgent moving{{1, 0, 0}, {0.5, 0, 0}};
  ExpectNear(OlfatiSaberAcceleration(p, moving, {}, {}, {1, 0, 0}), {-p.c2_gamma * 0.5, 0, 0}, 1e-12);
}

TEST(VasarhelyiRule, BrakingCurve) {
  EXPECT_EQ(VasarhelyiBraking(-1, 1, 1), 0.0);
  EXPECT_EQ(VasarhelyiBraking(0.5, 1, 1), 0.5);              // r p < a / p: linear
  EXPECT_NEAR(VasarhelyiBraking(2, 1, 1), std::sqrt(3.0), 1e-12);  // sqrt(2 a r - a² / p²)
}

VasarhelyiParams HandVasarhelyi() {
  VasarhelyiParams p;
  p.v_flock = 0.3;
  p.v_max = 2;
  p.r0_rep = 1;
  p.p_rep = 0.4;
  p.v_rep = 1;
  p.r0_frict = 1.5;
  p.p_frict = 1;
  p.a_frict = 1;
  p.v_frict = 0.1;
  p.c_frict = 0.5;
  p.v_shill = 1;
  p.r0_shill = 0;
  p.p_shill = 1;
  p.a_shill = 1;
  return p;
}
const ArenaDef kFarArena{{-1000, -1000, -1000}, {1000, 1000, 1000}};

TEST(VasarhelyiRule, RepulsionFrictionAndShill) {
  const VasarhelyiParams p = HandVasarhelyi();
  const FlockAgent self{{0, 0, 0}, {0, 0, 0}};
  // repulsion: min(0.4 (1 - 0.5), 1) = 0.2 away from the neighbour
  const FlockAgent close{{0.5, 0, 0}, {0, 0, 0}};
  ExpectNear(VasarhelyiVelocity(p, self, std::span(&close, 1), {}, kFarArena, self.position), {-0.2, 0, 0});
  // friction: |v_j - v_i| = 1 > max(0.1, D(2 - 1.5, 1, 1) = 0.5): + 0.5 (1 - 0.5) toward v_j
  const FlockAgent fast{{2, 0, 0}, {1, 0, 0}};
  ExpectNear(VasarhelyiVelocity(p, self, std::span(&fast, 1), {}, kFarArena, self.position), {0.25, 0, 0});
  // a shill 0.3 m ahead moving away at 1 m/s: (1 - D(0.3, 1, 1) = 0.3) = 0.7 back
  const ProximityPoint wall{{1, 0, 0}, 0.3};
  ExpectNear(VasarhelyiVelocity(p, self, {}, std::span(&wall, 1), kFarArena, self.position), {-0.7, 0, 0});
  // self-propulsion toward the goal at v_flock, all clamped to v_max
  ExpectNear(VasarhelyiVelocity(p, self, {}, {}, kFarArena, {0, 10, 0}), {0, 0.3, 0});
}

TEST(VasarhelyiRule, ArenaFacesAreShillsAndNotCountedTwice) {
  const VasarhelyiParams p = HandVasarhelyi();
  const ArenaDef arena{{-1000, -1000, -1000}, {0.3, 1000, 1000}};
  const FlockAgent self{{0, 0, 0}, {0, 0, 0}};
  ExpectNear(VasarhelyiVelocity(p, self, {}, {}, arena, self.position), {-0.7, 0, 0});
  // the +x sensor reading the same face adds nothing more
  const ProximityPoint face{{1, 0, 0}, 0.3};
  ExpectNear(VasarhelyiVelocity(p, self, {}, std::span(&face, 1), arena, self.position), {-0.7, 0, 0});
}

TEST(BaselineDefaults, ScaledToSpacingAndSpeed) {
  WorldDef def;
  def.swarm.spacing = 2.0;
  def.uav.speed = 0.8;
  def.uav.accel = 3.0;
  const ReynoldsParams r = ResolveReynolds(def);
  EXPECT_EQ(r.r_sep, 2.0);
  EXPECT_EQ(r.r_neighbour, 4.0);
  EXPECT_EQ(r.v_max, 0.8);
  EXPECT_EQ(r.f_max, 3.0);
  const OlfatiSaberParams o = ResolveOlfatiSaber(def);
  EXPECT_EQ(o.d, 2.0);
  EXPECT_NEAR(o.r, 2.4, 1e-12);
  EXPECT_NEAR(o.d_beta, 1.2, 1e-12);
  EXPECT_NEAR(o.c2_alpha, 2 * std::sqrt(o.c1_alpha), 1e-12);
  EXPECT_GT(o.c1_beta, o.c1_gamma);
  EXPECT_GT(o.c1_gamma, o.c1_alpha);
  const VasarhelyiParams v = ResolveVasarhelyi(def);
  const double s = 2.0 / 25.67, k = 0.8 / 4;
  EXPECT_NEAR(v.r0_rep, 2.0, 1e-12);
  EXPECT_NEAR(v.v_max, 0.8, 1e-12);
  EXPECT_NEAR(v.v_flock, 0.8, 1e-12);
  EXPECT_NEAR(v.r0_frict, 2.0 + 10 * s, 1e-12);
  EXPECT_NEAR(v.p_rep, 0.4 * k / s, 1e-12);
  EXPECT_NEAR(v.a_frict, 2.5 * k * k / s, 1e-12);
  EXPECT_EQ(v.c_frict, 0.0238);
  // a parameter the scenario gives is kept
  def.algorithms.vasarhelyi.p_rep = 0.4;
  EXPECT_EQ(ResolveVasarhelyi(def).p_rep, 0.4);
}

// --- flown by the simulator

std::string Scenario(const std::string& algorithm, const std::string& body, const std::string& swarm = "") {
  return "format: triflock/1\n"
         "swarm: {count: 10, algorithm: " + algorithm + swarm + "}\n" + body;
}

WorldDef Load(const std::string& text) { return scenario::LoadScenarioText(text, "baseline.yaml"); }

// the pairs of UAVs closer than `range`
struct Pair {
  std::size_t i, j;
  double d;
};
std::vector<Pair> PairsWithin(const Simulation& sim, double range) {
  std::vector<Pair> pairs;
  const std::size_t n = sim.x().size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d = Distance({sim.x()[i], sim.y()[i], sim.z()[i]}, {sim.x()[j], sim.y()[j], sim.z()[j]});
      if (d < range) pairs.push_back({i, j, d});
    }
  }
  return pairs;
}

std::size_t Components(std::size_t n, const std::vector<Pair>& pairs) {
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::size_t components = n;
  for (const Pair& p : pairs) {
    const std::size_t a = find(p.i), b = find(p.j);
    if (a != b) {
      parent[a] = b;
      --components;
    }
  }
  return components;
}

// `count` random starts in the box [0, size] + (0, 0, 10), at least `gap` apart, whose
// neighbour graph at `range` is connected, as a YAML list (deterministic for a seed)
std::string RandomConnectedStarts(std::uint64_t seed, Vec3 size, std::size_t count, double gap, double range) {
  std::uint64_t draw = seed;
  std::vector<Vec3> starts;
  for (int attempt = 0; attempt < 100000; ++attempt) {
    starts.clear();
    while (starts.size() < count) {
      const Vec3 p{size.x * UnitFromBits(SplitMix64(draw++)), size.y * UnitFromBits(SplitMix64(draw++)),
                   10 + size.z * UnitFromBits(SplitMix64(draw++))};
      if (std::all_of(starts.begin(), starts.end(), [&](Vec3 q) { return Distance(p, q) >= gap; })) starts.push_back(p);
    }
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      for (std::size_t j = i + 1; j < starts.size(); ++j) {
        if (Distance(starts[i], starts[j]) < range) pairs.push_back({i, j, 0});
      }
    }
    if (Components(starts.size(), pairs) == 1) break;
  }
  std::string list;
  for (const Vec3& p : starts) list += fmt::format("{}[{}, {}, {}]", list.empty() ? "" : ", ", p.x, p.y, p.z);
  return list;
}

// Olfati-Saber: from random starts in free space to an alpha-lattice.
TEST(OlfatiSaberFlock, ConvergesToAnAlphaLatticeWithoutContact) {
  // random starts in a 2.5 m cube, at least 0.4 m apart, whose neighbour graph (r = 1.2 m) is connected
  const double d = 1.0, r = 1.2;
  const std::string list = RandomConnectedStarts(7, {2.5, 2.5, 2.5}, 10, 0.4, r);
  const WorldDef def = Load("format: triflock/1\n"
                            "arena: {min: [-20, -20, 0], max: [120, 20, 30]}\n"
                            "sensors: {detect_uavs: false}\n"
                            "sim: {max_time: 200}\n"
                            "mission: {goal: [100, 1.25, 11.25]}\n"
                            "swarm: {count: 10, algorithm: olfati-saber, starts: [" + list + "]}\n");
  const World world = BuildWorld(def);
  Simulation sim(world, 2);
  // the deviation energy (Olfati-Saber's eq. 7), each second
  const auto energy = [&] {
    const std::vector<Pair> pairs = PairsWithin(sim, r * d);
    double e = 0;
    for (const Pair& p : pairs) e += (p.d - d) * (p.d - d);
    return e / static_cast<double>(pairs.size() + 1);
  };
  std::vector<double> energies{energy()};
  const std::int64_t second = std::llround(1.0 / def.sim.dt);
  for (int s = 0; s < 120; ++s) {
    for (std::int64_t k = 0; k < second; ++k) sim.Step();
    energies.push_back(energy());
  }
  ASSERT_FALSE(sim.Finished());
  const std::vector<Pair> pairs = PairsWithin(sim, r * d);
  EXPECT_EQ(Components(10, pairs), 1u);
  for (const Pair& p : pairs) EXPECT_NEAR(p.d, d, 0.1 * d) << p.i << "-" << p.j;
  // falling: the lattice settles within seconds, and rearranges when a pair enters the range
  // (a small jump, which falls again); the last 20 s are far below the first and the end is a
  // lattice (rms deviation 1 % of d)
  const auto mean = [&](std::size_t from, std::size_t to) {
    return std::accumulate(energies.begin() + static_cast<std::ptrdiff_t>(from),
                           energies.begin() + static_cast<std::ptrdiff_t>(to), 0.0) / static_cast<double>(to - from);
  };
  EXPECT_LT(mean(100, 121), 0.01 * energies.front());
  EXPECT_LT(mean(100, 121), 0.1 * mean(0, 20));
  EXPECT_LT(energies.back(), 1e-4 * d * d);
  const Metrics m = sim.metrics();
  EXPECT_EQ(m.collisions_uav_uav, 0);
  EXPECT_EQ(m.collisions_uav_obstacle, 0);
  EXPECT_GT(m.messages_sent, 0);
}

// Vásárhelyi: laps of a walled square arena at the default parameters, the flock's outer UAVs
// within the walls' reach (their sensors and shill agents).
TEST(VasarhelyiFlock, StaysOrderedInsideTheWallsAndContactFree) {
  std::string laps;
  for (int lap = 0; lap < 3; ++lap) {
    laps += std::string(laps.empty() ? "" : ", ") + "[6, -6, 2], [6, 6, 2], [-6, 6, 2], [-6, -6, 2]";
  }
  const WorldDef def = Load(Scenario("vasarhelyi",
                                     "arena: {min: [-8, -8, 0], max: [8, 8, 4]}\n"
                                     "sim: {max_time: 600}\n"
                                     "mission: {waypoints: [" + laps + "]}\n",
                                     ", leader_start: [-2, -6, 2]"));
  const World world = BuildWorld(def);
  Simulation sim(world, 2);
  sim.set_kinematics_record(true);
  const double radius = def.uav.radius;
  const double range = 1.5 * def.swarm.spacing;  // the metrics' neighbour range (docs/metrics.md)
  const std::int64_t transient = std::llround(20.0 / def.sim.dt);
  double corr_sum = 0;
  std::int64_t corr_steps = 0;
  bool inside = true;
  bool lapping = true;  // until the first UAV is at the last waypoint
  double closest_wall = 1e9;
  while (!sim.Finished()) {
    sim.Step();
    const std::size_t n = sim.x().size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 p{sim.x()[i], sim.y()[i], sim.z()[i]};
      for (int a = 0; a < 3; ++a) {
        inside = inside && p[a] >= def.arena.min[a] + radius && p[a] <= def.arena.max[a] - radius;
        if (a < 2) closest_wall = std::min({closest_wall, p[a] - def.arena.min[a], def.arena.max[a] - p[a]});
      }
      lapping = lapping && sim.modes()[i] != core::Mode::kDone;
    }
    if (sim.step() < transient || !lapping) continue;
    const double* v = sim.recorded_velocities();
    const auto heading = [&](std::size_t i) {
      const Vec3 u{v[3 * i], v[3 * i + 1], v[3 * i + 2]};
      const double s = std::sqrt(Dot(u, u));
      return s > 0 ? (1.0 / s) * u : Vec3{};
    };
    double sum = 0;
    const std::vector<Pair> pairs = PairsWithin(sim, range);
    for (const Pair& p : pairs) sum += Dot(heading(p.i), heading(p.j));
    if (pairs.empty()) continue;
    corr_sum += sum / static_cast<double>(pairs.size());
    ++corr_steps;
  }
  const Metrics m = sim.metrics();
  EXPECT_TRUE(m.success);
  EXPECT_TRUE(inside);
  EXPECT_LT(closest_wall, def.sensors.range + radius);  // the walls were in play
  EXPECT_EQ(m.collisions_uav_uav, 0);
  EXPECT_EQ(m.collisions_uav_obstacle, 0);
  ASSERT_GT(corr_steps, 5000);
  EXPECT_GT(corr_sum / static_cast<double>(corr_steps), 0.9);
}

// Reynolds: the flock flies to its goal as one connected component.
TEST(ReynoldsFlock, StaysOneConnectedComponent) {
  const WorldDef def = Load(Scenario("reynolds",
                                     "arena: {min: [-10, -10, 0], max: [30, 10, 6]}\n"
                                     "mission: {goal: [20, 0, 2]}\n",
                                     ", leader_start: [0, 0, 2]"));
  const World world = BuildWorld(def);
  Simulation sim(world, 2);
  const double range = ResolveReynolds(def).r_neighbour;
  std::size_t most = 1;
  while (!sim.Finished()) {
    sim.Step();
    most = std::max(most, Components(sim.x().size(), PairsWithin(sim, range)));
  }
  // (boids are not collision-free: where cohesion and the goal both pull inward, separation's
  // limited force can lose; docs/baselines.md)
  const Metrics m = sim.metrics();
  EXPECT_TRUE(m.completion_time_s.has_value());  // every UAV arrived
  EXPECT_EQ(most, 1u);
}

// Reynolds without a goal, pure boids: from random starts (their neighbour graph at R connected)
// the flock stays one connected component; it is cohesion that keeps it so
TEST(ReynoldsFlock, WithoutAGoalStaysOneConnectedComponent) {
  const std::string list = RandomConnectedStarts(11, {4, 4, 2}, 10, 0.6, 2.0);
  const WorldDef def = Load("format: triflock/1\n"
                            "arena: {min: [-20, -20, 0], max: [30, 20, 30]}\n"
                            "sim: {max_time: 60}\n"
                            "mission: {goal: [20, 0, 11]}\n"
                            "algorithms: {reynolds: {w_goal: 0}}\n"
                            "swarm: {count: 10, algorithm: reynolds, starts: [" + list + "]}\n");
  const World world = BuildWorld(def);
  Simulation sim(world, 2);
  const double range = ResolveReynolds(def).r_neighbour;
  std::size_t most = Components(10, PairsWithin(sim, range));
  ASSERT_EQ(most, 1u);
  while (!sim.Finished()) {
    sim.Step();
    most = std::max(most, Components(10, PairsWithin(sim, range)));
  }
  EXPECT_EQ(sim.step(), world.max_steps);
  EXPECT_EQ(most, 1u);
}

// Same scenario and seed, the same flight at any thread count; a lossy, late radio included.
TEST(BaselineFlock, IsTheSameAtAnyThreadCount) {
  for (const char* algorithm : {"reynolds", "olfati-saber", "vasarhelyi"}) {
    SCOPED_TRACE(algorithm);
    const WorldDef def = Load(Scenario(algorithm,
                                       "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
                                       "comms: {latency: 0.05, loss: 0.2}\n"
                                       "sim: {max_time: 20}\n"
                                       "obstacles: [{pillar: {at: [4, 0.5], size: 0.3, height: 3}}]\n"
                                       "mission: {goal: [12, 0, 1.2]}\n"));
    const World world = BuildWorld(def);
    Simulation one(world, 1), three(world, 3);
    while (!one.Finished()) one.Step();
    while (!three.Finished()) three.Step();
    EXPECT_EQ(one.x(), three.x());
    EXPECT_EQ(one.y(), three.y());
    EXPECT_EQ(one.z(), three.z());
    EXPECT_EQ(one.metrics().messages_delivered, three.metrics().messages_delivered);
    EXPECT_GT(one.metrics().messages_delivered, 0);
    EXPECT_LT(one.metrics().messages_delivered, one.metrics().messages_sent * 9);  // some lost
  }
}

}  // namespace
}  // namespace triflock::sim
