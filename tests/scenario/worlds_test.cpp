// `triflock worlds` (docs/worlds.md): deterministic, valid, reachable worlds.
#include "triflock/scenario/worlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "triflock/scenario/optimum.hpp"
#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario {
namespace {

WorldsOptions Small(int count, std::uint64_t seed) {
  WorldsOptions o;
  o.count = count;
  o.seed = seed;
  o.uavs = {3, 5, 15};
  return o;
}

double Manhattan(sim::Vec3 a, sim::Vec3 b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z); }

TEST(Worlds, SameSeedSameBytesOtherSeedOtherBytes) {
  const auto a = GenerateWorlds(Small(6, 7));
  const auto b = GenerateWorlds(Small(6, 7));
  const auto c = GenerateWorlds(Small(6, 8));
  ASSERT_EQ(a.size(), 6u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].text, b[i].text) << i;
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_NE(a[i].text, c[i].text) << i;
  }
  EXPECT_EQ(WorldsCsv(a), WorldsCsv(b));
  // a world does not depend on how many come before or after it
  EXPECT_EQ(GenerateWorld(Small(1, 7), 4).text, a[4].text);
}

TEST(Worlds, EveryWorldLoadsAndItsOptimumIsFiniteAndAtLeastManhattan) {
  WorldsOptions o = Small(18, 3);
  for (const GeneratedWorld& w : GenerateWorlds(o)) {
    SCOPED_TRACE(w.name);
    const sim::WorldDef def = LoadScenarioText(w.text, w.name + ".yaml");
    EXPECT_EQ(def.name, w.name);
    EXPECT_EQ(def.swarm.count, w.uavs);
    EXPECT_TRUE(w.uavs == 3 || w.uavs == 5 || w.uavs == 15);
    EXPECT_NE(w.name.find(std::string(WorldKindName(w.kind))), std::string::npos);
    EXPECT_FALSE(def.obstacles.empty());
    EXPECT_GT(def.sim.max_time, 0.0);
    const Reachability r = CheckReachability(def);
    ASSERT_TRUE(r.reachable) << r.why;
    EXPECT_DOUBLE_EQ(r.leader_m, w.optimum_m);
    EXPECT_TRUE(std::isfinite(w.optimum_m));
    double bound = 0;
    sim::Vec3 at = def.swarm.leader_start;
    for (const sim::Vec3& p : def.mission.waypoints) {
      bound += Manhattan(at, p);
      at = p;
    }
    EXPECT_GE(w.optimum_m, bound - 1e-6);
    // generous but finite: the leader can fly its optimum twice over
    EXPECT_GT(def.sim.max_time, 2 * w.optimum_m / def.uav.speed);
  }
}

TEST(Worlds, EveryKindGenerates) {
  for (WorldKind kind : kAllWorldKinds) {
    WorldsOptions o = Small(2, 11);
    o.kinds = {kind};
    o.uavs = {3, 15};
    for (const GeneratedWorld& w : GenerateWorlds(o)) {
      SCOPED_TRACE(w.name);
      EXPECT_EQ(w.kind, kind);
      EXPECT_NO_THROW(LoadScenarioText(w.text, "k.yaml"));
      EXPECT_GT(w.optimum_m, 0.0);
    }
  }
}

TEST(Worlds, BatchesHoldWaypointsIndividualGoalsAndScatteredStarts) {
  bool waypoints = false, individual = false, starts = false;
  for (const GeneratedWorld& w : GenerateWorlds(Small(40, 1))) {
    waypoints = waypoints || w.text.find("waypoints:") != std::string::npos;
    individual = individual || w.text.find("individual:") != std::string::npos;
    starts = starts || w.text.find("starts:") != std::string::npos;
  }
  EXPECT_TRUE(waypoints);
  EXPECT_TRUE(individual);
  EXPECT_TRUE(starts);
}

TEST(Worlds, LargeSwarmFitsItsArena) {
  WorldsOptions o = Small(1, 5);
  o.uavs = {300};
  const GeneratedWorld w = GenerateWorld(o, 0);
  const sim::WorldDef def = LoadScenarioText(w.text, "large.yaml");  // every slot start checked by the loader
  EXPECT_EQ(def.swarm.count, 300);
  EXPECT_GT(w.optimum_m, 0.0);
}

TEST(Worlds, KindsParseByName) {
  for (WorldKind k : kAllWorldKinds) EXPECT_EQ(ParseWorldKind(WorldKindName(k)), k);
  EXPECT_THROW(ParseWorldKind("jungle"), std::invalid_argument);
  WorldsOptions o = Small(1, 1);
  o.uavs = {0};
  EXPECT_THROW(GenerateWorld(o, 0), std::invalid_argument);
}

TEST(Worlds, CsvHasOneRowAWorld) {
  const auto worlds = GenerateWorlds(Small(3, 2));
  const std::string csv = WorldsCsv(worlds);
  EXPECT_EQ(csv.rfind("name,uavs,kind,optimum_m\n", 0), 0u);
  std::set<std::string> names;
  for (const auto& w : worlds) {
    names.insert(w.name);
    EXPECT_NE(csv.find("\n" + w.name + "," + std::to_string(w.uavs) + "," + std::string(WorldKindName(w.kind)) + ","),
              std::string::npos);
  }
  EXPECT_EQ(names.size(), 3u);
}

}  // namespace
}  // namespace triflock::scenario
