// Worlds of many independent teams (the `triflock bench` world): layout, each
// team's own goal, and bit-identical results for any number of threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <random>

#include "../core/alloc_counter.hpp"
#include "triflock/io/bench.hpp"
#include "triflock/sim/geometry.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {
namespace {

void ExpectNear(triflock::sim::Vec3 a, triflock::sim::Vec3 b) {
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(a[axis], b[axis], 1e-6) << "axis " << axis;
}

WorldDef OpenArena() {
  WorldDef def;
  def.name = "groups";
  def.arena = {{-5, -10, 0}, {20, 10, 3}};
  def.sim.max_time = 60;
  return def;
}

TEST(GroupWorld, TrianglesOfThreeWithTheirOwnLeadersAndGoals) {
  const std::vector<GroupDef> groups = {{{0, -5, 1.2}, {10, -5, 1.2}, 3},
                                        {{0, 0, 1.2}, {12, 2, 1.5}, 3},
                                        {{0, 5, 1.2}, {8, 6, 1.0}, 2}};
  const World world = BuildGroupWorld(OpenArena(), groups);
  ASSERT_EQ(world.count, 8);
  ASSERT_EQ(world.team_count(), 3);
  EXPECT_EQ(world.team_leader, (std::vector<std::int32_t>{0, 3, 6}));
  for (std::int32_t root : world.team_leader) EXPECT_EQ(world.Link(root).leader, -1);
  EXPECT_EQ(world.Link(1).leader, 0);
  EXPECT_EQ(world.Link(2).leader, 0);
  EXPECT_EQ(world.Link(4).leader, 3);
  EXPECT_EQ(world.Link(7).leader, 6);
  EXPECT_EQ(world.TeamSize(2), 2);
  // followers start on their slots behind their own leader
  // (to float precision: a start is where its controller, in float, holds it)
  ExpectNear(world.Start(4), world.Start(3) + core::ToWorld(world.slot_offset_of_side[static_cast<int>(world.Link(4).side)]));
  ExpectNear(world.Start(7), (Vec3{0, 5, 1.2}) + world.Slot(7));
  // each UAV's parameters carry its team's goal
  EXPECT_EQ(world.Params(3).waypoints[0], core::ToCore(Vec3{12, 2, 1.5}));
  EXPECT_EQ(world.Params(4).waypoints[0], core::ToCore(Vec3{12, 2, 1.5}));
  EXPECT_EQ(world.Params(7).waypoints[0], core::ToCore(Vec3{8, 6, 1.0}));
  EXPECT_EQ(world.Params(0).leader, -1);
  EXPECT_TRUE(world.Params(0).relays);
  EXPECT_FALSE(world.Params(1).relays);
}

TEST(GroupWorld, EveryTeamReachesItsOwnGoal) {
  const std::vector<GroupDef> groups = {{{0, -5, 1.2}, {6, -5, 1.2}, 3}, {{0, 3, 1.2}, {5, 4, 1.2}, 3}};
  const World world = BuildGroupWorld(OpenArena(), groups);
  Simulation sim(world, 1);
  std::vector<std::int32_t> team_goals;
  while (!sim.Finished()) {
    sim.Step();
    for (const Event& e : sim.events()) {
      if (e.type == Event::Type::kTeamGoal) team_goals.push_back(e.uav);
    }
  }
  const Metrics m = sim.metrics();
  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.goals_reached, 6);
  ASSERT_TRUE(m.time_to_goal_s.has_value());  // when the last team got there
  EXPECT_EQ(team_goals.size(), 2u);
  const double d0 = std::hypot(sim.x()[0] - 6.0, sim.y()[0] + 5.0);
  const double d3 = std::hypot(sim.x()[3] - 5.0, sim.y()[3] - 4.0);
  EXPECT_LE(d0, 0.11);
  EXPECT_LE(d3, 0.11);
}

TEST(GroupWorld, AFailedTeamLeaderIsReplacedFromItsOwnTeam) {
  // the second team's leader fails on the way: its lowest-id follower (4)
  // takes the lead and the other (5) re-attaches to it; the first team flies on
  const std::vector<GroupDef> groups = {{{0, -5, 1.2}, {8, -5, 1.2}, 3}, {{0, 3, 1.2}, {8, 4, 1.2}, 3}};
  WorldDef def = OpenArena();
  def.faults.uav_failures = {{3, 2.0}};
  const World world = BuildGroupWorld(def, groups);
  Simulation sim(world, 1);
  std::vector<std::pair<std::int32_t, std::int32_t>> repairs;  // uav, new leader
  while (!sim.Finished()) {
    sim.Step();
    for (const Event& e : sim.events()) {
      if (e.type == Event::Type::kRepair) repairs.emplace_back(e.uav, e.other);
    }
  }
  const std::vector<std::pair<std::int32_t, std::int32_t>> expected = {{4, -1}, {5, 4}};
  EXPECT_EQ(repairs, expected);
  EXPECT_EQ(sim.leaders()[5], 4);
  // the slot 5 holds now is its plan slot relative to 4's
  ExpectNear(world.SlotOffset(5, 4), world.Slot(5) - world.Slot(4));
  const Metrics m = sim.metrics();
  EXPECT_EQ(m.uav_failures, 1);
  EXPECT_EQ(m.repairs, 2);
  EXPECT_TRUE(m.success);  // every surviving UAV at its goal
  EXPECT_LE(std::hypot(sim.x()[4] - 8.0, sim.y()[4] - 4.0), 0.11);
}

double HeapBytesPerUav(std::int32_t memory_kib) {
  io::BenchOptions o;
  o.uavs = 100000;     // large enough for the fixed costs (index cells, scratch) to be small
  o.obstacles = 1000;  // the pillars per UAV of the 10^6-UAV memory figure
  io::BenchWorldDef def = io::MakeBenchWorld(o);
  def.base.planner.memory_kib = memory_kib;
  std::int64_t bytes = 0;
  {
    triflock::testing::AllocationCounter counter;
    const World world = BuildGroupWorld(def.base, def.groups);
    const Simulation sim(world, 1);
    bytes = counter.bytes();
  }
  return static_cast<double>(bytes) / static_cast<double>(o.uavs);
}

TEST(GroupWorld, AUavAsksTheHeapForAtMost425Bytes) {
  // what lets a million UAVs fly in 400 MiB with the paper's memoryless rules:
  // world, simulator and controllers together ask the heap for about 419 bytes
  // a UAV (an upper bound of what stays, as reserved pages are touched only
  // when used: the bench world at N = 10^6 peaks at about 396 MiB). A new
  // 8-byte array per UAV in any of them fails this.
  const double per_uav = HeapBytesPerUav(0);
  EXPECT_LE(per_uav, 425.0);
  EXPECT_GE(per_uav, 300.0);  // the count sees the big arrays at all
  RecordProperty("heap_bytes_per_uav", std::to_string(per_uav));
}

TEST(GroupWorld, PlanningMemoryAddsOneWorkspaceAUav) {
  // with planning memory (the default) each UAV also has its workspace (the
  // leader's trail, the map's header) and a pointer to its map's words, which
  // are allocated only when it first stalls: a million UAVs stay within 1 GiB
  // (0.6 % of the bench world's UAVs have a map of 8 KiB by step 1,200: 50 MiB more)
  const double per_uav = HeapBytesPerUav(8);
  EXPECT_LE(per_uav, 425.0 + static_cast<double>(sizeof(core::ControllerWorkspace)) + 16.0);
  EXPECT_GE(per_uav, 300.0 + static_cast<double>(sizeof(core::ControllerWorkspace)));
  EXPECT_LE(per_uav * 1e6, 1024.0 * 1024 * 1024 * 0.9);
  RecordProperty("heap_bytes_per_uav", std::to_string(per_uav));
}

// Everything a step produces, bit for bit.
struct Trace {
  std::vector<double> x, y, z;
  std::vector<core::Mode> modes;
  std::vector<std::uint8_t> sensors, following;
  std::vector<Event> events;
  std::vector<StepSummary> summaries;
};

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

Trace Fly(const World& world, int threads, int steps) {
  Simulation sim(world, threads);
  Trace t;
  for (int s = 0; s < steps && !sim.Finished(); ++s) {
    sim.Step();
    t.events.insert(t.events.end(), sim.events().begin(), sim.events().end());
    t.summaries.push_back(sim.last_summary());
  }
  t.x = sim.x();
  t.y = sim.y();
  t.z = sim.z();
  t.modes = sim.modes();
  t.sensors = sim.sensor_bits();
  t.following = sim.following();
  const Metrics m = sim.metrics();
  t.summaries.push_back({m.sim_time_s, m.min_separation_m, m.formation_error_rms_m, m.formation_error_max_m,
                         m.messages_sent + 1000000 * m.messages_delivered});
  t.summaries.push_back({m.path_length_mean_m, m.min_clearance_m, m.follower_wait_mean_s, m.path_length_max_m,
                         m.collisions_uav_obstacle + 1000 * m.collisions_uav_uav});
  return t;
}

void ExpectSame(const Trace& a, const Trace& b) {
  EXPECT_TRUE(SameBits(a.x, b.x));
  EXPECT_TRUE(SameBits(a.y, b.y));
  EXPECT_TRUE(SameBits(a.z, b.z));
  EXPECT_EQ(a.modes, b.modes);
  EXPECT_EQ(a.sensors, b.sensors);
  EXPECT_EQ(a.following, b.following);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].step, b.events[i].step);
    EXPECT_EQ(a.events[i].type, b.events[i].type);
    EXPECT_EQ(a.events[i].uav, b.events[i].uav);
    EXPECT_EQ(a.events[i].other, b.events[i].other);
    EXPECT_EQ(a.events[i].mode, b.events[i].mode);
  }
  ASSERT_EQ(a.summaries.size(), b.summaries.size());
  for (std::size_t i = 0; i < a.summaries.size(); ++i) {
    const StepSummary& p = a.summaries[i];
    const StepSummary& q = b.summaries[i];
    EXPECT_EQ(std::memcmp(&p.t, &q.t, sizeof p.t), 0) << i;
    EXPECT_EQ(p.min_separation_m, q.min_separation_m) << i;
    EXPECT_EQ(std::memcmp(&p.formation_error_rms_m, &q.formation_error_rms_m, sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&p.formation_error_max_m, &q.formation_error_max_m, sizeof(double)), 0) << i;
    EXPECT_EQ(p.messages_sent, q.messages_sent) << i;
  }
}

TEST(GroupWorldDeterminism, BenchWorldIsBitIdenticalForOneTwoAndThreeThreads) {
  // the `triflock bench` world, large enough that every loop is really split
  io::BenchOptions options;
  options.uavs = 6000;
  options.obstacles = 600;
  const World world = io::BuildBenchWorld(options);
  const Trace one = Fly(world, 1, 150);
  const Trace two = Fly(world, 2, 150);
  const Trace three = Fly(world, 3, 150);
  ExpectSame(one, two);
  ExpectSame(one, three);
  // and it was a real flight: UAVs avoided pillars and one another, and talked
  std::size_t avoiding = 0;
  for (core::Mode m : one.modes) avoiding += (m == core::Mode::kAvoidEasy || m == core::Mode::kAvoidMedium ||
                                              m == core::Mode::kAvoidHard);
  EXPECT_GT(avoiding, 0u);
  EXPECT_GT(one.summaries.back().t, 0.0);
}

TEST(BenchWorld, FivePercentPillarsAndClearStarts) {
  io::BenchOptions options;
  options.uavs = 3001;  // the last group has the remainder
  options.obstacles = 500;
  const io::BenchWorldDef def = io::MakeBenchWorld(options);
  ASSERT_EQ(def.groups.size(), 1001u);
  EXPECT_EQ(def.groups.back().size, 1);
  const World world = BuildGroupWorld(def.base, def.groups);
  EXPECT_EQ(world.count, 3001);
  const Vec3 size = world.def.arena.max - world.def.arena.min;
  double volume = 0.0;
  for (const Box& b : world.def.obstacles) volume += (b.max.x - b.min.x) * (b.max.y - b.min.y) * (b.max.z - b.min.z);
  EXPECT_NEAR(volume / (size.x * size.y * size.z), 0.05, 1e-9);
  EXPECT_EQ(world.def.obstacles.size(), 500u);
  // no UAV starts within sensing reach of a pillar's side
  for (const Vec3& p : world.starts) {
    for (const Box& b : world.def.obstacles) {
      const double gx = std::max({b.min.x - p.x, 0.0, p.x - b.max.x});
      const double gy = std::max({b.min.y - p.y, 0.0, p.y - b.max.y});
      ASSERT_GT(gx * gx + gy * gy, 0.59 * 0.59);
    }
  }
}

TEST(BenchWorld, FixedPillarSizeMakesItsOwnForestAroundTheSwarm) {
  io::BenchOptions options;
  options.uavs = 300;
  options.obstacles = 20000;
  options.pillar_size_m = 1.0;
  const io::BenchWorldDef def = io::MakeBenchWorld(options);
  EXPECT_EQ(def.pillar_size_m, 1.0);
  // 20 000 pillars of 1 m at 5%: a 632 m square, much larger than the swarm's
  const Vec3 size = def.base.arena.max - def.base.arena.min;
  EXPECT_NEAR(size.x, std::sqrt(20000.0 / 0.05), 1e-6);
  for (const Box& b : def.base.obstacles) {
    EXPECT_NEAR(b.max.x - b.min.x, 1.0, 1e-9);
    EXPECT_GE(b.min.x, def.base.arena.min.x);
    EXPECT_LE(b.max.y, def.base.arena.max.y);
  }
  // the swarm sits in the middle
  const World world = BuildGroupWorld(def.base, def.groups);
  for (const Vec3& p : world.starts) {
    EXPECT_GT(p.x, def.base.arena.min.x + 0.4 * size.x);
    EXPECT_LT(p.x, def.base.arena.max.x - 0.4 * size.x);
  }
}

}  // namespace
}  // namespace triflock::sim

namespace triflock::sim {
namespace {

TEST(SenseSphere, SameBitsAsTheSixConesOfConeToSphere) {
  // the shortcut's rejections never change a reading, at any relative position
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coordinate(-0.7, 0.7);
  const double half = 22.5 * core::kPiD / 180.0;
  const double cos_half = std::cos(half);
  const double sin_half = std::sin(half);
  for (int k = 0; k < 200000; ++k) {
    const Vec3 p{coordinate(rng), coordinate(rng), coordinate(rng)};
    Vec3 c{coordinate(rng), coordinate(rng), coordinate(rng)};
    if (k % 5 == 0) c = p + Vec3{0.1 * (k % 3), -0.1 * (k % 2), 0.1};  // on the lattice, and touching
    const double radius = k % 7 == 0 ? 0.25 : 0.1;
    double fast[core::kDirCount];
    double slow[core::kDirCount];
    for (int d = 0; d < core::kDirCount; ++d) fast[d] = slow[d] = 1e300;
    SenseSphere(c, radius, p, cos_half, sin_half, fast);
    for (int d = 0; d < core::kDirCount; ++d) {
      const double r = ConeToSphere(c, radius, p, static_cast<core::Dir>(d), cos_half, sin_half);
      if (r >= 0.0 && r < slow[d]) slow[d] = r;
    }
    ASSERT_EQ(std::memcmp(fast, slow, sizeof fast), 0) << k;
  }
}

}  // namespace
}  // namespace triflock::sim
