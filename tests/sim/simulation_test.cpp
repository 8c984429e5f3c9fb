// The simulator as a whole: determinism across runs and thread counts, the
// radio (range, loss, latency), swarm missions, and no per-step allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "../core/alloc_counter.hpp"
#include "sim_harness.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {
namespace {

// The paper's five UAVs (or more, in the lattice) in a 14 m arena with a few
// pillars and a wall on the way.
WorldDef SwarmWorld(std::int32_t count, double max_time = 120) {
  WorldDef def;
  def.name = "swarm";
  def.sim.max_time = max_time;
  const double rows = std::ceil(std::sqrt(2.0 * count)) + 1;
  def.arena = {{-1.0 - rows, -2.0 - rows / 2, 0}, {16, 2.0 + rows / 2, 3}};
  def.swarm.count = count;
  def.swarm.leader_start = {0, 0, 1.2};
  def.mission.waypoints = {{12, 0, 1.2}};
  def.obstacles = {
      {{3, 1.0, 0}, {3.2, 1.2, 3}},     // pillar
      {{4.5, -1.3, 0}, {4.7, -1.1, 3}}, // pillar
      {{7, -1, 0}, {7.1, 1, 2}},        // wall
  };
  return def;
}

// Bit-exact fingerprint of the swarm's state after one step.
struct Snapshot {
  std::vector<double> x, y, z;
  std::vector<core::Mode> modes;
  bool operator==(const Snapshot& o) const {
    auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
      return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
    };
    return same(x, o.x) && same(y, o.y) && same(z, o.z) && modes == o.modes;
  }
};

Snapshot Take(const Simulation& sim) { return {sim.x(), sim.y(), sim.z(), sim.modes()}; }

struct Recording {
  std::vector<Snapshot> snapshots;  // every `every` steps, and the last
  Metrics metrics;
};

Recording RunWorld(const World& world, int threads, std::int64_t max_steps, int every = 1) {
  Simulation sim(world, threads);
  Recording r;
  while (!sim.Finished() && sim.step() < max_steps) {
    sim.Step();
    if (sim.step() % every == 0) r.snapshots.push_back(Take(sim));
  }
  r.snapshots.push_back(Take(sim));
  r.metrics = sim.metrics();
  return r;
}

void ExpectSameMetrics(const Metrics& a, const Metrics& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.uav_count, b.uav_count);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.time_to_goal_s, b.time_to_goal_s);
  EXPECT_EQ(a.completion_time_s, b.completion_time_s);
  EXPECT_EQ(a.collisions_uav_obstacle, b.collisions_uav_obstacle);
  EXPECT_EQ(a.collisions_uav_uav, b.collisions_uav_uav);
  EXPECT_EQ(a.min_separation_m, b.min_separation_m);
  EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);
  EXPECT_EQ(a.path_length_mean_m, b.path_length_mean_m);
  EXPECT_EQ(a.path_length_max_m, b.path_length_max_m);
  EXPECT_EQ(a.formation_error_rms_m, b.formation_error_rms_m);
  EXPECT_EQ(a.formation_error_max_m, b.formation_error_max_m);
  EXPECT_EQ(a.messages_sent, b.messages_sent);
  EXPECT_EQ(a.messages_delivered, b.messages_delivered);
  EXPECT_EQ(a.message_bytes, b.message_bytes);
  EXPECT_EQ(a.follower_wait_mean_s, b.follower_wait_mean_s);
  EXPECT_EQ(a.follower_wait_max_s, b.follower_wait_max_s);
  EXPECT_EQ(a.passage_flow_uavs_per_s, b.passage_flow_uavs_per_s);
  EXPECT_EQ(a.passage_uavs, b.passage_uavs);
  EXPECT_EQ(a.nan_readings, b.nan_readings);
  EXPECT_EQ(a.goals_reached, b.goals_reached);
}

void ExpectSameRuns(const Recording& a, const Recording& b) {
  ASSERT_EQ(a.snapshots.size(), b.snapshots.size());
  for (std::size_t i = 0; i < a.snapshots.size(); ++i) {
    ASSERT_TRUE(a.snapshots[i] == b.snapshots[i]) << "runs differ at snapshot " << i;
  }
  ExpectSameMetrics(a.metrics, b.metrics);
}

// --- missions -----------------------------------------------------------------

TEST(Simulation, FiveUavsReachTheTeamGoalWithoutCollisions) {
  const World world = BuildWorld(SwarmWorld(5));
  const Recording r = RunWorld(world, 1, world.max_steps, 50);
  EXPECT_TRUE(r.metrics.success);
  ASSERT_TRUE(r.metrics.time_to_goal_s.has_value());
  EXPECT_EQ(r.metrics.collisions_uav_obstacle, 0);
  EXPECT_EQ(r.metrics.collisions_uav_uav, 0);
  EXPECT_EQ(r.metrics.goals_reached, 5);
  EXPECT_GT(r.metrics.messages_delivered, 0);
  EXPECT_EQ(r.metrics.message_bytes, r.metrics.messages_sent * static_cast<std::int64_t>(core::kMessageBytes));
  // the leader ended at the team goal
  const Snapshot& last = r.snapshots.back();
  EXPECT_NEAR(last.x[0], 12, 0.1 + 1e-9);
  EXPECT_NEAR(last.y[0], 0, 0.1 + 1e-9);
}

TEST(Simulation, StartsOnTheSlotsOfTheFormation) {
  const World world = BuildWorld(SwarmWorld(5));
  const Simulation sim(world, 1);
  for (std::int32_t i = 0; i < 5; ++i) {
    // (to float: a start is where its controller, in float, holds it)
    const Vec3 slot = world.def.swarm.leader_start + world.Slot(i);
    EXPECT_NEAR(sim.x()[static_cast<std::size_t>(i)], slot.x, 1e-6);
    EXPECT_NEAR(sim.y()[static_cast<std::size_t>(i)], slot.y, 1e-6);
    EXPECT_NEAR(sim.z()[static_cast<std::size_t>(i)], slot.z, 1e-6);
  }
}

TEST(Simulation, UavMovesAtMostItsSpeedPerStep) {
  const World world = BuildWorld(SwarmWorld(5, 30));
  Simulation sim(world, 1);
  const double dt = world.def.sim.dt;
  // a target within a micrometre beyond a step is reached in it (the targets are the core's floats,
  // docs/architecture.md): at most that much over speed x dt
  const double leader_max = world.def.uav.speed * dt + 1e-6 + 1e-9;
  const double follower_max = world.def.uav.speed * world.def.uav.boost * dt + 1e-6 + 1e-9;
  std::vector<double> px = sim.x(), py = sim.y(), pz = sim.z();
  while (!sim.Finished()) {
    sim.Step();
    for (std::size_t i = 0; i < 5; ++i) {
      const double d = std::sqrt((sim.x()[i] - px[i]) * (sim.x()[i] - px[i]) + (sim.y()[i] - py[i]) * (sim.y()[i] - py[i]) +
                                 (sim.z()[i] - pz[i]) * (sim.z()[i] - pz[i]));
      ASSERT_LE(d, i == 0 ? leader_max : follower_max) << "UAV " << i << " at step " << sim.step();
    }
    px = sim.x();
    py = sim.y();
    pz = sim.z();
  }
}

// --- determinism ----------------------------------------------------------------

TEST(SimulationDeterminism, TwoRunsAreBitIdentical) {
  const World world = BuildWorld(SwarmWorld(5));
  const Recording a = RunWorld(world, 1, 3000);
  const Recording b = RunWorld(world, 1, 3000);
  ExpectSameRuns(a, b);
  // and a world built again from the same definition
  const World again = BuildWorld(SwarmWorld(5));
  ExpectSameRuns(a, RunWorld(again, 1, 3000));
}

TEST(SimulationDeterminism, LossyRadioIsReproducibleFromTheSeed) {
  WorldDef def = SwarmWorld(5, 40);
  def.comms.loss = 0.3;
  const World world = BuildWorld(def);
  const Recording a = RunWorld(world, 1, 2000);
  const Recording b = RunWorld(world, 1, 2000);
  ExpectSameRuns(a, b);
  EXPECT_GT(a.metrics.messages_delivered, 0);
}

TEST(SimulationDeterminism, OneAndTwoThreadsAreBitIdenticalFor63Uavs) {
  const World world = BuildWorld(SwarmWorld(63, 60));
  const Recording one = RunWorld(world, 1, 1500, 10);
  const Recording two = RunWorld(world, 2, 1500, 10);
  ExpectSameRuns(one, two);
  EXPECT_GT(one.metrics.messages_delivered, 0);
}

TEST(SimulationDeterminism, OneAndTwoThreadsAreBitIdenticalFor600Uavs) {
  // above the pool's serial threshold: the work is really split
  const World world = BuildWorld(SwarmWorld(600, 60));
  const Recording one = RunWorld(world, 1, 400, 20);
  const Recording two = RunWorld(world, 2, 400, 20);
  const Recording three = RunWorld(world, 3, 400, 20);
  ExpectSameRuns(one, two);
  ExpectSameRuns(one, three);
  // the swarm did fly
  EXPECT_NE(one.snapshots.front().x[0], one.snapshots.back().x[0]);
  EXPECT_GT(one.metrics.messages_delivered, 0);
}

// --- radio ------------------------------------------------------------------------

// The step at which UAV `id` first moves from its start (-1: never).
std::int64_t FirstMoveStep(const World& world, std::int32_t id, std::int64_t max_steps) {
  Simulation sim(world, 1);
  const auto i = static_cast<std::size_t>(id);
  const Vec3 start = world.starts[i];
  while (!sim.Finished() && sim.step() < max_steps) {
    sim.Step();
    if (sim.x()[i] != start.x || sim.y()[i] != start.y || sim.z()[i] != start.z) return sim.step();
  }
  return -1;
}

TEST(Radio, TotalLossDeliversNothingAndFollowersStay) {
  WorldDef def = SwarmWorld(5, 20);
  def.comms.loss = 1.0;
  const World world = BuildWorld(def);
  Simulation sim(world, 1);
  while (!sim.Finished()) sim.Step();
  const Metrics m = sim.metrics();
  EXPECT_GT(m.messages_sent, 0);
  EXPECT_EQ(m.messages_delivered, 0);
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_EQ(sim.x()[i], world.starts[i].x) << "UAV " << i << " moved without a slot";
    EXPECT_EQ(sim.y()[i], world.starts[i].y);
    EXPECT_EQ(sim.modes()[i], core::Mode::kWait);
  }
  EXPECT_NE(sim.x()[0], world.starts[0].x);
}

TEST(Radio, PartialLossDeliversAboutThatShare) {
  // deliveries per message sent (a message goes to each of the sender's
  // followers): about half as many with half the messages lost
  auto per_message = [](double loss) {
    WorldDef def = SwarmWorld(5, 20);
    def.comms.loss = loss;
    const World world = BuildWorld(def);
    Simulation sim(world, 1);
    while (!sim.Finished()) sim.Step();
    const Metrics m = sim.metrics();
    EXPECT_GT(m.messages_sent, 50);
    return static_cast<double>(m.messages_delivered) / static_cast<double>(m.messages_sent);
  };
  const double lossless = per_message(0.0);
  const double half = per_message(0.5);
  EXPECT_GT(lossless, 1.0);  // the team leader and the relay have two followers each
  EXPECT_GT(half, 0.3 * lossless);
  EXPECT_LT(half, 0.7 * lossless);
}

TEST(Radio, RangeBelowTheSpacingDeliversNothing) {
  WorldDef def = SwarmWorld(5, 20);
  def.comms.range = 0.9 * def.swarm.spacing;
  const World world = BuildWorld(def);
  Simulation sim(world, 1);
  while (!sim.Finished()) sim.Step();
  EXPECT_GT(sim.metrics().messages_sent, 0);
  EXPECT_EQ(sim.metrics().messages_delivered, 0);
  for (std::size_t i = 1; i < 5; ++i) EXPECT_EQ(sim.x()[i], world.starts[i].x) << "UAV " << i;

  // just above the spacing, the followers hear their leaders
  def.comms.range = 1.1 * def.swarm.spacing;
  const World heard = BuildWorld(def);
  Simulation sim2(heard, 1);
  while (!sim2.Finished()) sim2.Step();
  EXPECT_GT(sim2.metrics().messages_delivered, 0);
  for (std::size_t i = 1; i < 5; ++i) EXPECT_NE(sim2.x()[i], heard.starts[i].x) << "UAV " << i;
}

TEST(Radio, LatencyDelaysTheFollowersReaction) {
  WorldDef def = SwarmWorld(5, 10);
  const double dt = def.sim.dt;
  def.comms.latency = 0.1;
  const World fast = BuildWorld(def);
  def.comms.latency = 0.3;
  const World slow = BuildWorld(def);
  for (std::int32_t id : {1, 2}) {
    const std::int64_t a = FirstMoveStep(fast, id, 500);
    const std::int64_t b = FirstMoveStep(slow, id, 500);
    ASSERT_GT(a, 0) << "UAV " << id << " never moved";
    ASSERT_GT(b, 0);
    EXPECT_EQ(b - a, std::llround(0.2 / dt)) << "UAV " << id << ": first moves at steps " << a << " and " << b;
    // and it cannot react before the message could arrive
    EXPECT_GE(a, std::llround(0.1 / dt));
  }
  // the second triangle hears its relay, which heard the team leader: twice the delay
  const std::int64_t a = FirstMoveStep(fast, 3, 500);
  const std::int64_t b = FirstMoveStep(slow, 3, 500);
  ASSERT_GT(a, 0);
  EXPECT_GE(b - a, std::llround(0.2 / dt));
}

// --- no allocation ------------------------------------------------------------------

TEST(SimulationNoAllocation, StepAllocatesNothingAfterWarmUp) {
  // Box2D's rule: after the first steps there are no further per-step allocations.
  const World world = BuildWorld(SwarmWorld(5));
  Simulation sim(world, 1);
  for (int i = 0; i < 200; ++i) sim.Step();
  ASSERT_FALSE(sim.Finished());
  triflock::testing::AllocationCounter counter;
  for (int i = 0; i < 500 && !sim.Finished(); ++i) sim.Step();
  ASSERT_FALSE(sim.Finished());
  const std::int64_t allocations = counter.allocations();
  EXPECT_EQ(allocations, 0) << counter.bytes() << " bytes in " << allocations << " allocations over 500 steps";
}

}  // namespace
}  // namespace triflock::sim
