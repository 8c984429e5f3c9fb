// ResolvedYaml writes every value used; loading it back gives the same
// WorldDef, field by field, and the same bytes again.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "triflock/scenario/fields.hpp"
#include "triflock/scenario/scenario.hpp"
#include "triflock/sim/baselines.hpp"

namespace triflock::scenario {
namespace {

// Compares every member of WorldDef, written out by hand so that a field the
// field lists forget shows up here.
void ExpectSameWorld(const sim::WorldDef& a, const sim::WorldDef& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.sim.dt, b.sim.dt);
  EXPECT_EQ(a.sim.max_time, b.sim.max_time);
  EXPECT_EQ(a.arena.min, b.arena.min);
  EXPECT_EQ(a.arena.max, b.arena.max);
  EXPECT_EQ(a.uav.radius, b.uav.radius);
  EXPECT_EQ(a.uav.speed, b.uav.speed);
  EXPECT_EQ(a.uav.boost, b.uav.boost);
  EXPECT_EQ(a.uav.accel, b.uav.accel);
  EXPECT_EQ(a.sensors.range, b.sensors.range);
  EXPECT_EQ(a.sensors.fov_deg, b.sensors.fov_deg);
  EXPECT_EQ(a.sensors.rate_hz, b.sensors.rate_hz);
  EXPECT_EQ(a.sensors.detect_uavs, b.sensors.detect_uavs);
  EXPECT_EQ(a.planner.step, b.planner.step);
  EXPECT_EQ(a.planner.weights, b.planner.weights);
  EXPECT_EQ(a.planner.accuracy, b.planner.accuracy);
  EXPECT_EQ(a.comms.range, b.comms.range);
  EXPECT_EQ(a.comms.latency, b.comms.latency);
  EXPECT_EQ(a.comms.loss, b.comms.loss);
  EXPECT_EQ(a.swarm.count, b.swarm.count);
  EXPECT_EQ(a.swarm.leader_start, b.swarm.leader_start);
  EXPECT_EQ(a.swarm.spacing, b.swarm.spacing);
  EXPECT_EQ(a.swarm.half_angle_deg, b.swarm.half_angle_deg);
  ASSERT_EQ(a.swarm.formation.size(), b.swarm.formation.size());
  for (std::size_t i = 0; i < a.swarm.formation.size(); ++i) {
    EXPECT_EQ(a.swarm.formation[i].leader, b.swarm.formation[i].leader) << i;
    EXPECT_EQ(a.swarm.formation[i].side, b.swarm.formation[i].side) << i;
  }
  EXPECT_EQ(a.swarm.slot_tolerance, b.swarm.slot_tolerance);
  EXPECT_EQ(a.swarm.starts, b.swarm.starts);
  EXPECT_EQ(a.swarm.algorithm, b.swarm.algorithm);
  // (a baseline's parameters are written resolved: the same values flown)
  EXPECT_TRUE(sim::ResolvedAlgorithms(a) == sim::ResolvedAlgorithms(b));
  EXPECT_EQ(a.output, b.output);
  EXPECT_EQ(a.mission.waypoints, b.mission.waypoints);
  ASSERT_EQ(a.mission.individual.size(), b.mission.individual.size());
  for (std::size_t i = 0; i < a.mission.individual.size(); ++i) {
    EXPECT_EQ(a.mission.individual[i].uav, b.mission.individual[i].uav);
    EXPECT_EQ(a.mission.individual[i].goal, b.mission.individual[i].goal);
  }
  EXPECT_EQ(a.faults.sensor_noise, b.faults.sensor_noise);
  EXPECT_EQ(a.faults.sensor_dropout, b.faults.sensor_dropout);
  ASSERT_EQ(a.faults.uav_failures.size(), b.faults.uav_failures.size());
  for (std::size_t i = 0; i < a.faults.uav_failures.size(); ++i) {
    EXPECT_EQ(a.faults.uav_failures[i].uav, b.faults.uav_failures[i].uav) << i;
    EXPECT_EQ(a.faults.uav_failures[i].at, b.faults.uav_failures[i].at) << i;
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].min, b.obstacles[i].min) << i;
    EXPECT_EQ(a.obstacles[i].max, b.obstacles[i].max) << i;
  }
}

// Every key set away from its default, with doubles that print long.
constexpr const char* kEverything =
    "format: triflock/1\n"
    "name: \"a \\\"quoted\\\" name: #1 \\\\ ok\"\n"
    "seed: 18446744073709551000\n"
    "sim: {dt: 0.01, max_time: 123.456}\n"
    "arena: {min: [-3.3, -4.1, 0.2], max: [14.000000000000002, 4.7, 3.1]}\n"
    "uav: {radius: 0.125, speed: 0.7, boost: 1.5}\n"
    "sensors: {range: 0.6, fov_deg: 30.5, rate_hz: 20, detect_uavs: false}\n"
    "planner: {step: 0.15, weights: [2, 4, 0.30000000000000004], accuracy: 0.1}\n"
    "comms: {range: 12.5, latency: 0.02, loss: 0.1}\n"
    "faults:\n"
    "  sensor_noise: 0.010000000000000002\n"
    "  sensor_dropout: 0.05\n"
    "  uav_failures: [{uav: 2, at: 6.1}, {uav: 0, at: 0.30000000000000004}]\n"
    "swarm:\n"
    "  count: 4\n"
    "  leader_start: [0.5, 0.25, 1.3]\n"
    "  spacing: 1.1\n"
    "  half_angle_deg: 35\n"
    "  formation:\n"
    "    - {leader: 0, side: right}\n"
    "    - {leader: 1, side: left}\n"
    "    - {leader: 0, side: left}\n"
    "  slot_tolerance: 0.3\n"
    "  starts: [[0.5, 0.25, 1.3], [-1, -1, 1], [-2, 1, 1], [-1, 1.5, 2]]\n"
    "mission:\n"
    "  waypoints: [[5, 0, 1.3], [12, 1e-7, 1.3]]\n"
    "  individual:\n"
    "    - {uav: 2, goal: [12, 2, 0.5]}\n"
    "    - {uav: 0, goal: [12, -2, 0.5]}\n"
    "obstacles:\n"
    "  - box: {min: [4, -1, 0.2], max: [4.5, 1, 2]}\n"
    "  - wall: {from: [6, -3], to: [6, 3], height: 2, thickness: 0.1}\n"
    "  - table: {center: [9, 2.5], size: [1.2, 0.8], height: 0.75}\n"
    "  - pillar: {at: [3, 2], size: 0.2, height: 3}\n"
    "  - forest: {count: 12, min: [7, -3], max: [11, 0], size: 0.15, height: 2.5, seed: 9}\n";

TEST(ScenarioResolved, RoundTripsEveryField) {
  const sim::WorldDef world = LoadScenarioText(kEverything, "everything.yaml");
  const std::string yaml = ResolvedYaml(world);
  const sim::WorldDef again = LoadScenarioText(yaml, "resolved.yaml");
  ExpectSameWorld(world, again);
  EXPECT_EQ(ResolvedYaml(again), yaml);  // a fixed point: same bytes
  EXPECT_EQ(world.name, "a \"quoted\" name: #1 \\ ok");
  EXPECT_EQ(world.obstacles.size(), 1u + 1u + 5u + 1u + 12u);
}

TEST(ScenarioResolved, RoundTripsDefaultsAndTheLattice) {
  const sim::WorldDef world = LoadScenarioText(
      "format: triflock/1\n"
      "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
      "swarm: {count: 10}\n"
      "mission: {goal: [12, 0, 1.2]}\n",
      "defaults.yaml");
  const std::string yaml = ResolvedYaml(world);
  ExpectSameWorld(world, LoadScenarioText(yaml, "other-name.yaml"));
  EXPECT_NE(yaml.find("name: \"defaults\""), std::string::npos);
  EXPECT_NE(yaml.find("dt: 0.02\n"), std::string::npos);
  EXPECT_NE(yaml.find("    - {leader: 0, side: left}\n"), std::string::npos);
  EXPECT_EQ(yaml.find("starts:"), std::string::npos);  // starts only when given
  EXPECT_EQ(yaml.find("obstacles:"), std::string::npos);
  EXPECT_EQ(yaml.find("goal:"), std::string::npos);  // the goal is written as the waypoint list
  EXPECT_NE(yaml.find("faults:\n  sensor_noise: 0\n  sensor_dropout: 0\n"), std::string::npos);
  EXPECT_EQ(yaml.find("uav_failures:"), std::string::npos);  // no failures: left out
}

TEST(ScenarioResolved, WritesTheFaults) {
  const sim::WorldDef world = LoadScenarioText(kEverything, "everything.yaml");
  const std::string yaml = ResolvedYaml(world);
  EXPECT_NE(yaml.find("faults:\n  sensor_noise: 0.010000000000000002\n  sensor_dropout: 0.05\n"
                      "  uav_failures:\n    - {uav: 2, at: 6.1}\n    - {uav: 0, at: 0.30000000000000004}\n"),
            std::string::npos)
      << yaml;
}

TEST(ScenarioResolved, OverridesAndSeedAreResolved) {
  LoadOptions options;
  options.overrides = {"swarm.count=3", "sim.dt=0.1"};
  options.seed = 12345;
  const sim::WorldDef world = LoadScenarioText(kEverything, "e.yaml", {});
  LoadOptions starts_free = options;
  starts_free.overrides.push_back("swarm.starts=[[0, 0, 1], [-1, 1, 1], [-1, -1, 1]]");
  starts_free.overrides.push_back("swarm.formation=lattice");
  starts_free.overrides.push_back("mission.individual=[]");
  const sim::WorldDef changed = LoadScenarioText(kEverything, "e.yaml", starts_free);
  const std::string yaml = ResolvedYaml(changed);
  EXPECT_NE(yaml.find("seed: 12345\n"), std::string::npos);
  EXPECT_NE(yaml.find("  count: 3\n"), std::string::npos);
  EXPECT_NE(yaml.find("  dt: 0.1\n"), std::string::npos);
  EXPECT_EQ(yaml.find("individual:"), std::string::npos);
  ExpectSameWorld(changed, LoadScenarioText(yaml, "r.yaml"));
  EXPECT_NE(ResolvedYaml(world), yaml);
}

TEST(ScenarioResolved, HandBuiltWorldWithEmptyFormationWritesTheLattice) {
  sim::WorldDef world;
  world.name = "built";
  world.arena = {{-5, -5, 0}, {15, 5, 3}};
  world.swarm.count = 5;
  world.mission.waypoints = {{12, 0, 1.2}};
  const sim::WorldDef loaded = LoadScenarioText(ResolvedYaml(world), "r.yaml");
  ASSERT_EQ(loaded.swarm.formation.size(), 4u);
  EXPECT_EQ(loaded.swarm.formation[2].leader, 1);
  EXPECT_EQ(StartPositions(loaded), StartPositions(world));
}

TEST(ScenarioResolved, ShippedScenariosRoundTrip) {
  const std::filesystem::path dir = std::filesystem::path(TRIFLOCK_SOURCE_DIR) / "scenarios";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no scenarios/ folder yet";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const sim::WorldDef world = LoadScenarioFile(entry.path());
    const std::string yaml = ResolvedYaml(world);
    ExpectSameWorld(world, LoadScenarioText(yaml, "resolved.yaml"));
  }
}

TEST(ScenarioResolved, OutputIsWrittenOnlyWhenNotTheDefaults) {
  constexpr const char* kBase =
      "format: triflock/1\n"
      "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
      "swarm: {count: 3}\n"
      "mission: {goal: [12, 0, 1.2]}\n";
  const std::string defaults = ResolvedYaml(LoadScenarioText(kBase, "d.yaml"));
  EXPECT_EQ(defaults.find("output"), std::string::npos);  // the bytes of a default run folder stay
  const sim::WorldDef world = LoadScenarioText(std::string(kBase) + "output: {every: 10, trajectory: hdf5}\n", "o.yaml");
  const std::string yaml = ResolvedYaml(world);
  EXPECT_NE(yaml.find("output:\n  every: 10\n  trajectory: hdf5\n  events: true\n"), std::string::npos) << yaml;
  const sim::WorldDef again = LoadScenarioText(yaml, "r.yaml");
  ExpectSameWorld(world, again);
  EXPECT_EQ(ResolvedYaml(again), yaml);
}

TEST(ScenarioResolved, ABaselineWritesEveryParameterItFlies) {
  for (const char* algorithm : {"reynolds", "olfati-saber", "vasarhelyi"}) {
    SCOPED_TRACE(algorithm);
    const std::string text = std::string("format: triflock/1\n"
                                         "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
                                         "uav: {speed: 0.7, accel: 3}\n"
                                         "swarm: {count: 3, spacing: 1.3, algorithm: ") +
                             algorithm + "}\nmission: {goal: [12, 0, 1.2]}\n"
                                         "algorithms: {vasarhelyi: {p_rep: 0.5}}\n";
    const sim::WorldDef world = LoadScenarioText(text, "b.yaml");
    const std::string yaml = ResolvedYaml(world);
    EXPECT_NE(yaml.find(std::string("  algorithm: ") + algorithm + "\n"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("  accel: 3\n"), std::string::npos) << yaml;
    // the parameters the scenario gave, and every parameter of the algorithm flown
    EXPECT_NE(yaml.find("    p_rep: 0.5\n"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find(std::string("  ") + algorithm + ":\n"), std::string::npos) << yaml;
    const sim::WorldDef again = LoadScenarioText(yaml, "r.yaml");
    ExpectSameWorld(world, again);
    EXPECT_EQ(ResolvedYaml(again), yaml);
  }
  // EPBHA writes no algorithms section unless the scenario gives one
  const sim::WorldDef epbha = LoadScenarioText(
      "format: triflock/1\narena: {min: [-5, -5, 0], max: [15, 5, 3]}\nswarm: {count: 3}\nmission: {goal: [12, 0, 1.2]}\n",
      "e.yaml");
  EXPECT_EQ(ResolvedYaml(epbha).find("algorithms"), std::string::npos);
}

// Every key of the field lists is described in the format reference.
struct KeyCollector {
  std::string prefix;
  std::vector<std::string>* keys;
  template <class T, class... Tags>
  void operator()(std::string_view key, T& value, const Tags&...) {
    const std::string path = prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
    keys->push_back(path);
    if constexpr (fields::HasFields<T>) {
      KeyCollector inner{path, keys};
      fields::Fields(inner, value);
    }
  }
};

TEST(ScenarioResolved, FormatReferenceNamesEveryKey) {
  std::ifstream in(std::filesystem::path(TRIFLOCK_SOURCE_DIR) / "docs" / "scenario-format.md");
  ASSERT_TRUE(in) << "docs/scenario-format.md is missing";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  std::vector<std::string> keys;
  sim::WorldDef world;
  KeyCollector top{"", &keys};
  fields::Fields(top, world);
  core::FormationLink link;
  KeyCollector formation{"swarm.formation[]", &keys};
  fields::Fields(formation, link);
  sim::IndividualGoal goal;
  KeyCollector individual{"mission.individual[]", &keys};
  fields::Fields(individual, goal);
  sim::UavFailure failure;
  KeyCollector failures{"faults.uav_failures[]", &keys};
  fields::Fields(failures, failure);
  for (const std::string& key : keys) {
    const std::string last = key.substr(key.rfind('.') + 1);
    EXPECT_NE(doc.find("`" + last + "`"), std::string::npos) << key << " is not described in docs/scenario-format.md";
  }
}

}  // namespace
}  // namespace triflock::scenario
