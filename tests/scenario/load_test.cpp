// Loading scenario format 1: defaults, required keys, overrides, --seed,
// start positions and the error format.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "triflock/core/formation.hpp"
#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario {
namespace {

constexpr const char* kMinimal =
    "format: triflock/1\n"
    "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
    "swarm: {count: 5}\n"
    "mission: {goal: [12, 0, 1.2]}\n";

ScenarioError LoadError(std::string_view text, const LoadOptions& options = {}, std::string_view file = "t.yaml") {
  try {
    LoadScenarioText(text, file, options);
  } catch (const ScenarioError& error) {
    return error;
  }
  ADD_FAILURE() << "loaded, but must be rejected:\n" << text;
  return ScenarioError("", 0, 0, "", "");
}

TEST(ScenarioLoad, MinimalScenarioTakesEveryDefault) {
  const sim::WorldDef world = LoadScenarioText(kMinimal, "scenarios/minimal.yaml");
  const sim::WorldDef defaults;
  EXPECT_EQ(world.name, "minimal");  // the file's stem
  EXPECT_EQ(world.seed, 1u);
  EXPECT_EQ(world.sim.dt, 0.02);
  EXPECT_EQ(world.sim.max_time, 300);
  EXPECT_EQ(world.arena.min, (sim::Vec3{-5, -5, 0}));
  EXPECT_EQ(world.arena.max, (sim::Vec3{15, 5, 3}));
  EXPECT_EQ(world.uav.radius, 0.1);
  EXPECT_EQ(world.uav.speed, 0.5);
  EXPECT_EQ(world.uav.boost, 2.0);
  EXPECT_EQ(world.sensors.range, 0.5);
  EXPECT_EQ(world.sensors.fov_deg, 45);
  EXPECT_EQ(world.sensors.rate_hz, 0);
  EXPECT_TRUE(world.sensors.detect_uavs);
  EXPECT_EQ(world.planner.step, 0.1);
  EXPECT_EQ(world.planner.weights, (std::array<double, 3>{4, 2, 2}));
  EXPECT_EQ(world.planner.accuracy, 0.1);
  EXPECT_EQ(world.comms.range, 30);
  EXPECT_EQ(world.comms.latency, 0.0);
  EXPECT_EQ(world.comms.loss, 0.0);
  EXPECT_EQ(world.swarm.count, 5);
  EXPECT_EQ(world.swarm.leader_start, defaults.swarm.leader_start);
  EXPECT_EQ(world.swarm.spacing, 1.0);
  EXPECT_EQ(world.swarm.half_angle_deg, 30);
  EXPECT_EQ(world.swarm.slot_tolerance, 0.25);
  EXPECT_TRUE(world.swarm.starts.empty());
  ASSERT_EQ(world.mission.waypoints.size(), 1u);
  EXPECT_EQ(world.mission.waypoints[0], (sim::Vec3{12, 0, 1.2}));
  EXPECT_TRUE(world.mission.individual.empty());
  EXPECT_TRUE(world.obstacles.empty());
  EXPECT_EQ(world.faults.sensor_noise, 0);
  EXPECT_EQ(world.faults.sensor_dropout, 0);
  EXPECT_TRUE(world.faults.uav_failures.empty());
}

// A message relays the team's waypoint index in 16 bits (include/triflock/core/message.hpp):
// one more than 65 536 waypoints is refused at the list, with its key.
TEST(ScenarioLoad, WaypointsAreBoundedByTheMessagesIndex) {
  const auto scenario = [](std::size_t waypoints) {
    std::string text =
        "format: triflock/1\n"
        "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
        "swarm: {count: 1}\n"
        "mission:\n"
        "  waypoints: [";
    for (std::size_t i = 0; i < waypoints; ++i) text += i == 0 ? "[1, 0, 1]" : ", [1, 0, 1]";
    return text + "]\n";
  };
  EXPECT_EQ(LoadScenarioText(scenario(3), "w.yaml").mission.waypoints.size(), 3u);
  const ScenarioError error = LoadError(scenario(65537), {}, "w.yaml");
  EXPECT_EQ(error.file, "w.yaml");
  EXPECT_EQ(error.line, 5);
  EXPECT_EQ(error.column, 14);
  EXPECT_EQ(error.key, "mission.waypoints");
  EXPECT_NE(error.message.find("at most 65536"), std::string::npos) << error.message;
}

TEST(ScenarioLoad, LatticeIsResolvedToItsExplicitLinks) {
  const sim::WorldDef world = LoadScenarioText(kMinimal, "m.yaml");
  ASSERT_EQ(world.swarm.formation.size(), 4u);
  core::FormationLink links[5];
  core::LatticeFormation(5, links);
  for (int uav = 1; uav < 5; ++uav) {
    EXPECT_EQ(world.swarm.formation[uav - 1].leader, links[uav].leader);
    EXPECT_EQ(world.swarm.formation[uav - 1].side, links[uav].side);
  }
  // the paper's layout: 0 leads 1 (left) and 2 (right); 1 leads 3 and 4
  EXPECT_EQ(world.swarm.formation[2].leader, 1);
  EXPECT_EQ(world.swarm.formation[3].side, core::Side::kRight);
}

TEST(ScenarioLoad, ExplicitFormationAndWaypoints) {
  const sim::WorldDef world = LoadScenarioText(
      "format: triflock/1\n"
      "name: chain\n"
      "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
      "swarm:\n"
      "  count: 4\n"
      "  formation:\n"
      "    - {leader: 0, side: right}\n"
      "    - {leader: 1, side: right}\n"
      "    - {leader: 2, side: right}\n"
      "mission:\n"
      "  waypoints: [[5, 0, 1.2], [10, 2, 1.5]]\n"
      "  individual:\n"
      "    - {uav: 3, goal: [12, -2, 0.5]}\n",
      "x.yaml");
  EXPECT_EQ(world.name, "chain");
  ASSERT_EQ(world.swarm.formation.size(), 3u);
  EXPECT_EQ(world.swarm.formation[2].leader, 2);
  EXPECT_EQ(world.swarm.formation[2].side, core::Side::kRight);
  ASSERT_EQ(world.mission.waypoints.size(), 2u);
  EXPECT_EQ(world.mission.waypoints[1], (sim::Vec3{10, 2, 1.5}));
  ASSERT_EQ(world.mission.individual.size(), 1u);
  EXPECT_EQ(world.mission.individual[0].uav, 3);
  EXPECT_EQ(world.mission.individual[0].goal, (sim::Vec3{12, -2, 0.5}));
}

TEST(ScenarioLoad, StartPositionsFollowTheSlots) {
  const sim::WorldDef world = LoadScenarioText(kMinimal, "m.yaml");
  const std::vector<sim::Vec3> starts = StartPositions(world);
  ASSERT_EQ(starts.size(), 5u);
  EXPECT_EQ(starts[0], world.swarm.leader_start);
  // theta = 30 degrees: the leader and its two followers form an equilateral triangle of side I_d
  const auto distance = [](sim::Vec3 a, sim::Vec3 b) { return std::sqrt(core::Dot(a - b, a - b)); };
  EXPECT_NEAR(distance(starts[0], starts[1]), 1.0, 1e-12);
  EXPECT_NEAR(distance(starts[0], starts[2]), 1.0, 1e-12);
  EXPECT_NEAR(distance(starts[1], starts[2]), 1.0, 1e-12);
  EXPECT_GT(starts[1].y, 0);  // left is +y
  EXPECT_LT(starts[2].y, 0);
  EXPECT_NEAR(distance(starts[1], starts[3]), 1.0, 1e-12);  // UAV 1 leads 3 and 4
  EXPECT_NEAR(distance(starts[1], starts[4]), 1.0, 1e-12);
  for (const sim::Vec3& start : starts) EXPECT_EQ(start.z, 1.2);
}

TEST(ScenarioLoad, ExplicitStartsAreKept) {
  const sim::WorldDef world = LoadScenarioText(
      "format: triflock/1\n"
      "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
      "swarm: {count: 3, starts: [[0, 0, 1], [-2, 3, 1], [-2, -3, 0.5]]}\n"
      "mission: {goal: [12, 0, 1.2]}\n",
      "s.yaml");
  ASSERT_EQ(world.swarm.starts.size(), 3u);
  EXPECT_EQ(StartPositions(world), world.swarm.starts);
  EXPECT_EQ(world.swarm.starts[2], (sim::Vec3{-2, -3, 0.5}));
}

TEST(ScenarioLoad, WhatNamesFileLineColumnAndKey) {
  const ScenarioError error = LoadError(
      "format: triflock/1\n"
      "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
      "swarm:\n"
      "  count: 5\n"
      "  spacing: 0.4\n"
      "mission: {goal: [12, 0, 1.2]}\n",
      {}, "table.yaml");
  EXPECT_STREQ(error.what(), "table.yaml:5:12: swarm.spacing: must exceed sensors.range (0.5)");
  EXPECT_EQ(error.file, "table.yaml");
  EXPECT_EQ(error.line, 5);
  EXPECT_EQ(error.column, 12);
  EXPECT_EQ(error.key, "swarm.spacing");
  EXPECT_EQ(error.message, "must exceed sensors.range (0.5)");
}

TEST(ScenarioLoad, UnknownKeySuggestsTheNearestName) {
  const ScenarioError error = LoadError(std::string(kMinimal) + "sim: {dtt: 0.01}\n");
  EXPECT_EQ(error.key, "sim.dtt");
  EXPECT_EQ(error.line, 5);
  EXPECT_EQ(error.column, 7);
  EXPECT_NE(error.message.find("did you mean `dt`"), std::string::npos) << error.message;
}

TEST(ScenarioLoad, QuotedNamesAndNumbersWithSigns) {
  const sim::WorldDef world = LoadScenarioText(
      "format: \"triflock/1\"\n"
      "name: 'a: name # with symbols'\n"
      "seed: +42\n"
      "arena: {min: [-5, -5, -0.0], max: [+15, 5e0, 3.]}\n"
      "swarm: {count: 5}\n"
      "mission: {goal: [12, 0, 1.2]}\n",
      "q.yaml");
  EXPECT_EQ(world.name, "a: name # with symbols");
  EXPECT_EQ(world.seed, 42u);
  EXPECT_EQ(world.arena.max, (sim::Vec3{15, 5, 3}));
}

TEST(ScenarioLoad, SeedAcceptsTheFullUnsignedRange) {
  const sim::WorldDef world = LoadScenarioText(std::string(kMinimal) + "seed: 18446744073709551615\n", "s.yaml");
  EXPECT_EQ(world.seed, 18446744073709551615ull);
}

TEST(ScenarioFaults, SectionIsRead) {
  const sim::WorldDef world = LoadScenarioText(std::string(kMinimal) +
                                                   "comms: {range: 30, latency: 0.2, loss: 0.3}\n"
                                                   "faults:\n"
                                                   "  sensor_noise: 0.01\n"
                                                   "  sensor_dropout: 0.05\n"
                                                   "  uav_failures: [{uav: 2, at: 6.0}, {uav: 0, at: 0}]\n",
                                               "f.yaml");
  EXPECT_EQ(world.faults.sensor_noise, 0.01);
  EXPECT_EQ(world.faults.sensor_dropout, 0.05);
  ASSERT_EQ(world.faults.uav_failures.size(), 2u);
  EXPECT_EQ(world.faults.uav_failures[0].uav, 2);
  EXPECT_EQ(world.faults.uav_failures[0].at, 6.0);
  EXPECT_EQ(world.faults.uav_failures[1].uav, 0);  // the team leader may fail, at the start too
  EXPECT_EQ(world.faults.uav_failures[1].at, 0.0);
  EXPECT_EQ(world.comms.latency, 0.2);
  EXPECT_EQ(world.comms.loss, 0.3);
}

TEST(ScenarioFaults, BoundsAreInclusiveAndAnEmptyListIsNoFailure) {
  const sim::WorldDef world = LoadScenarioText(
      std::string(kMinimal) + "faults: {sensor_noise: 0, sensor_dropout: 1, uav_failures: []}\n", "f.yaml");
  EXPECT_EQ(world.faults.sensor_dropout, 1.0);
  EXPECT_TRUE(world.faults.uav_failures.empty());
  // a failure after max_time is allowed: it never happens
  LoadOptions late;
  late.overrides = {"faults.uav_failures=[{uav: 4, at: 1e6}]"};
  EXPECT_EQ(LoadScenarioText(kMinimal, "f.yaml", late).faults.uav_failures[0].at, 1e6);
}

TEST(ScenarioFaults, ErrorsNameTheKey) {
  struct Case {
    const char* faults;
    const char* what;
  };
  const Case cases[] = {
      {"faults: {sensor_noise: -0.01}", "t.yaml:5:24: faults.sensor_noise: must be >= 0 (got -0.01)"},
      {"faults: {sensor_dropout: 1.5}", "t.yaml:5:26: faults.sensor_dropout: must be in [0, 1] (got 1.5)"},
      {"faults: {sensor_noise: .nan}", "t.yaml:5:24: faults.sensor_noise: must be a finite number (got .nan)"},
      {"faults: {uav_failures: [{uav: 5, at: 1}]}",
       "t.yaml:5:31: faults.uav_failures[0].uav: UAV 5 is not in the swarm (count 5)"},
      {"faults: {uav_failures: [{uav: -1, at: 1}]}",
       "t.yaml:5:31: faults.uav_failures[0].uav: must be an integer in [0, 9999999] (got -1)"},
      {"faults: {uav_failures: [{uav: 1, at: -2}]}", "t.yaml:5:38: faults.uav_failures[0].at: must be >= 0 (got -2)"},
      {"faults: {uav_failures: [{uav: 1}]}", "t.yaml:5:25: faults.uav_failures[0].at: required key missing"},
      {"faults: {uav_failures: [{uav: 1, at: 2}, {uav: 1, at: 3}]}",
       "t.yaml:5:48: faults.uav_failures[1].uav: UAV 1 already fails at t = 2 s (faults.uav_failures[0])"},
      {"faults: {uav_failures: {uav: 1, at: 2}}", "t.yaml:5:24: faults.uav_failures: expected a list, got a mapping"},
      {"faults: {sensor_nois: 0.1}", "t.yaml:5:10: faults.sensor_nois: unknown key (did you mean `sensor_noise`?)"},
  };
  for (const Case& c : cases) {
    const ScenarioError error = LoadError(std::string(kMinimal) + c.faults + "\n");
    EXPECT_EQ(std::string(error.what()), c.what) << c.faults;
  }
}

TEST(ScenarioOutput, DefaultsAndTheSectionAreRead) {
  const sim::WorldDef defaults = LoadScenarioText(kMinimal, "o.yaml");
  EXPECT_EQ(defaults.output.every, 1);
  EXPECT_EQ(defaults.output.trajectory, sim::TrajectoryFormat::kCsv);
  EXPECT_TRUE(defaults.output.events);
  const sim::WorldDef world =
      LoadScenarioText(std::string(kMinimal) + "output: {every: 10, trajectory: hdf5, events: false}\n", "o.yaml");
  EXPECT_EQ(world.output.every, 10);
  EXPECT_EQ(world.output.trajectory, sim::TrajectoryFormat::kHdf5);
  EXPECT_FALSE(world.output.events);
  EXPECT_EQ(LoadScenarioText(std::string(kMinimal) + "output:\n  trajectory: none\n", "o.yaml").output.trajectory,
            sim::TrajectoryFormat::kNone);
  // --set like any other key
  LoadOptions options;
  options.overrides = {"output.every=25", "output.trajectory=none", "output.events=false"};
  const sim::WorldDef set = LoadScenarioText(kMinimal, "o.yaml", options);
  EXPECT_EQ(set.output.every, 25);
  EXPECT_EQ(set.output.trajectory, sim::TrajectoryFormat::kNone);
  EXPECT_FALSE(set.output.events);
}

TEST(ScenarioOutput, ErrorsNameTheKey) {
  struct Case {
    const char* output;
    const char* what;
  };
  const Case cases[] = {
      {"output: {every: 0}", "t.yaml:5:17: output.every: must be an integer in [1, 1000000000] (got 0)"},
      {"output: {every: -3}", "t.yaml:5:17: output.every: must be an integer in [1, 1000000000] (got -3)"},
      {"output: {every: 2.5}", "t.yaml:5:17: output.every: expected an integer, got '2.5'"},
      {"output: {every: 10000000000}", "t.yaml:5:17: output.every: must be an integer in [1, 1000000000] (got 10000000000)"},
      {"output: {trajectory: parquet}", "t.yaml:5:22: output.trajectory: expected csv, hdf5 or none, got 'parquet'"},
      {"output: {trajectory: [csv]}", "t.yaml:5:22: output.trajectory: expected a string, got a list"},
      {"output: {events: maybe}", "t.yaml:5:18: output.events: expected true or false, got 'maybe'"},
      {"output: {event: true}", "t.yaml:5:10: output.event: unknown key (did you mean `events`?)"},
      {"output: {every: }", "t.yaml:5:10: output.every: missing value (leave the key out to use the default)"},
      {"output: csv", "t.yaml:5:9: output: expected a mapping of keys, got 'csv'"},
  };
  for (const Case& c : cases) {
    const ScenarioError error = LoadError(std::string(kMinimal) + c.output + "\n");
    EXPECT_EQ(std::string(error.what()), c.what) << c.output;
  }
  LoadOptions options;
  options.overrides = {"output.every=0"};
  EXPECT_EQ(std::string(LoadError(kMinimal, options).what()),
            "--set:1:14: output.every: must be an integer in [1, 1000000000] (got 0)");
  options.overrides = {"output.trajectory=h5"};
  EXPECT_EQ(std::string(LoadError(kMinimal, options).what()),
            "--set:1:19: output.trajectory: expected csv, hdf5 or none, got 'h5'");
}

TEST(ScenarioAlgorithms, DefaultsAndTheKeysAreRead) {
  const sim::WorldDef defaults = LoadScenarioText(kMinimal, "t.yaml");
  EXPECT_EQ(defaults.swarm.algorithm, sim::SwarmAlgorithm::kEpbha);
  EXPECT_EQ(defaults.uav.accel, 2.0);
  EXPECT_TRUE(defaults.algorithms == sim::AlgorithmsDef{});
  const sim::WorldDef world = LoadScenarioText(
      "format: triflock/1\n"
      "arena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
      "uav: {accel: 3.5}\n"
      "swarm: {count: 5, algorithm: vasarhelyi}\n"
      "mission: {goal: [12, 0, 1.2]}\n"
      "algorithms: { vasarhelyi: { r0_rep: 1.0, p_rep: 0.4, v_frict: 0.1, c_frict: 0.05 },\n"
      "              olfati-saber: { d: 1.5 }, reynolds: { w_goal: 0 } }\n",
      "t.yaml");
  EXPECT_EQ(world.swarm.algorithm, sim::SwarmAlgorithm::kVasarhelyi);
  EXPECT_EQ(world.uav.accel, 3.5);
  EXPECT_EQ(world.algorithms.vasarhelyi.r0_rep, 1.0);
  EXPECT_EQ(world.algorithms.vasarhelyi.p_rep, 0.4);
  EXPECT_EQ(world.algorithms.vasarhelyi.v_frict, 0.1);
  EXPECT_EQ(world.algorithms.vasarhelyi.c_frict, 0.05);
  EXPECT_FALSE(world.algorithms.vasarhelyi.v_flock.has_value());  // its scaled default
  EXPECT_EQ(world.algorithms.olfati_saber.d, 1.5);
  EXPECT_EQ(world.algorithms.reynolds.w_goal, 0.0);
  const char* names[] = {"epbha", "reynolds", "olfati-saber", "vasarhelyi"};
  for (int k = 0; k < 4; ++k) {
    LoadOptions options;
    options.overrides = {std::string("swarm.algorithm=") + names[k], "algorithms.reynolds.r_sep=0.8", "uav.accel=1"};
    const sim::WorldDef set = LoadScenarioText(kMinimal, "t.yaml", options);
    EXPECT_EQ(set.swarm.algorithm, static_cast<sim::SwarmAlgorithm>(k));
    EXPECT_STREQ(sim::SwarmAlgorithmName(set.swarm.algorithm), names[k]);
    EXPECT_EQ(set.algorithms.reynolds.r_sep, 0.8);
    EXPECT_EQ(set.uav.accel, 1.0);
  }
}

TEST(ScenarioAlgorithms, ErrorsNameTheKey) {
  struct Case {
    const char* text;
    const char* what;
  };
  const Case cases[] = {
      {"swarm: {count: 5, algorithm: boids}",
       "t.yaml:5:30: swarm.algorithm: unknown algorithm (expected epbha, reynolds, olfati-saber or vasarhelyi), got 'boids'"},
      {"algorithms: {boids: {w_sep: 1}}", "t.yaml:6:14: algorithms.boids: unknown key (expected one of: reynolds, olfati-saber, vasarhelyi)"},
      {"algorithms: {vasarhelyi: {p_repp: 1}}", "t.yaml:6:27: algorithms.vasarhelyi.p_repp: unknown key (did you mean `p_rep`?)"},
      {"algorithms: {olfati-saber: {h_alpha: 1}}",
       "t.yaml:6:38: algorithms.olfati-saber.h_alpha: must be > 0 and < 1 (got 1)"},
      {"algorithms: {reynolds: {r_sep: x}}", "t.yaml:6:32: algorithms.reynolds.r_sep: expected a number, got 'x'"},
      {"uav: {accel: -1}", "t.yaml:5:14: uav.accel: must be > 0 (got -1)"},
  };
  for (const Case& c : cases) {
    const std::string text = std::string(c.text).rfind("algorithms", 0) == 0
                                 ? std::string(kMinimal) + "uav: {}\n" + c.text + "\n"
                                 : std::string(c.text).rfind("swarm", 0) == 0
                                       ? std::string("format: triflock/1\narena: {min: [-5, -5, 0], max: [15, 5, 3]}\n"
                                                     "mission: {goal: [12, 0, 1.2]}\nuav: {}\n") + c.text + "\n"
                                       : std::string(kMinimal) + c.text + "\n";
    const ScenarioError error = LoadError(text);
    EXPECT_EQ(std::string(error.what()), c.what) << c.text;
  }
  LoadOptions options;
  options.overrides = {"swarm.algorithm=boids"};
  EXPECT_EQ(std::string(LoadError(kMinimal, options).what()),
            "--set:1:17: swarm.algorithm: unknown algorithm (expected epbha, reynolds, olfati-saber or vasarhelyi), "
            "got 'boids'");
  options.overrides = {"algorithms.vasarhelyi.p_rep=-1"};
  EXPECT_EQ(std::string(LoadError(kMinimal, options).what()),
            "--set:1:29: algorithms.vasarhelyi.p_rep: must be >= 0 (got -1)");
}

TEST(ScenarioOverrides, SetReplacesValuesBeforeValidation) {
  LoadOptions options;
  options.overrides = {"swarm.count=15", "planner.weights=[1, 2, 3]", "sim.dt=0.01", "name=renamed",
                       "sensors.detect_uavs=false"};
  const sim::WorldDef world = LoadScenarioText(kMinimal, "m.yaml", options);
  EXPECT_EQ(world.swarm.count, 15);
  EXPECT_EQ(world.swarm.formation.size(), 14u);
  EXPECT_EQ(world.planner.weights, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(world.sim.dt, 0.01);  // `sim` was not in the file: the override creates it
  EXPECT_EQ(world.name, "renamed");
  EXPECT_FALSE(world.sensors.detect_uavs);
}

TEST(ScenarioOverrides, LaterOverridesWinAndListsCanBeIndexed) {
  LoadOptions options;
  options.overrides = {"swarm.spacing=2", "swarm={count: 3, spacing: 1.5}", "swarm.count=4",
                       "obstacles[0].box.max=[6, 1, 2]", "obstacles.1.pillar.height=2.5"};
  const sim::WorldDef world = LoadScenarioText(std::string(kMinimal) +
                                                   "obstacles:\n"
                                                   "  - box: {min: [4, -1, 0], max: [5, 1, 2]}\n"
                                                   "  - pillar: {at: [3, 1], size: 0.2, height: 3}\n",
                                               "m.yaml", options);
  EXPECT_EQ(world.swarm.spacing, 1.5);
  EXPECT_EQ(world.swarm.count, 4);
  ASSERT_EQ(world.obstacles.size(), 2u);
  EXPECT_EQ(world.obstacles[0].max, (sim::Vec3{6, 1, 2}));
  EXPECT_EQ(world.obstacles[1].max.z, 2.5);
}

TEST(ScenarioOverrides, ErrorsPointIntoTheOverrideText) {
  LoadOptions options;
  options.overrides = {"planner.weights=[4, 2, x]"};
  ScenarioError error = LoadError(kMinimal, options);
  EXPECT_EQ(error.file, "--set");
  EXPECT_EQ(error.line, 1);
  EXPECT_EQ(error.column, 24);
  EXPECT_EQ(error.key, "planner.weights[2]");

  options.overrides = {"sim.dtt=1"};
  error = LoadError(kMinimal, options);
  EXPECT_EQ(error.file, "--set");
  EXPECT_EQ(error.column, 5);
  EXPECT_EQ(error.key, "sim.dtt");
  EXPECT_EQ(std::string(error.what()).rfind("--set:1:5: sim.dtt: unknown key", 0), 0u) << error.what();

  options.overrides = {"swarm.spacing=0.3"};
  error = LoadError(kMinimal, options);
  EXPECT_STREQ(error.what(), "--set:1:15: swarm.spacing: must exceed sensors.range (0.5)");

  options.overrides = {"swarm.count"};
  error = LoadError(kMinimal, options);
  EXPECT_EQ(error.file, "--set");
  EXPECT_EQ(error.column, 1);

  options.overrides = {"swarm..count=3"};
  error = LoadError(kMinimal, options);
  EXPECT_EQ(error.column, 7);

  options.overrides = {"obstacles[3].box.min=[0, 0, 0]"};
  error = LoadError(std::string(kMinimal) + "obstacles: []\n", options);
  EXPECT_EQ(error.column, 10);
  EXPECT_EQ(error.key, "obstacles[3].box.min");

  options.overrides = {"mission.goal=[1, 2"};
  error = LoadError(kMinimal, options);
  EXPECT_EQ(error.file, "--set");
  EXPECT_EQ(error.key, "mission.goal");

  options.overrides = {"swarm.count.x=1"};
  error = LoadError(kMinimal, options);
  EXPECT_EQ(error.column, 13);
}

TEST(ScenarioOverrides, ErrorsInFileKeysStayInTheFile) {
  LoadOptions options;
  options.overrides = {"sim.dt=0.01"};
  const ScenarioError error = LoadError(std::string(kMinimal) + "sim: {dt: 0.02, max_time: -1}\n", options);
  EXPECT_EQ(error.file, "t.yaml");
  EXPECT_EQ(error.line, 5);
  EXPECT_EQ(error.key, "sim.max_time");
}

TEST(ScenarioSeed, SeedOptionOverridesTheFileAndSet) {
  LoadOptions options;
  options.overrides = {"seed=5"};
  EXPECT_EQ(LoadScenarioText(std::string(kMinimal) + "seed: 3\n", "m.yaml", options).seed, 5u);
  options.seed = 99;
  EXPECT_EQ(LoadScenarioText(std::string(kMinimal) + "seed: 3\n", "m.yaml", options).seed, 99u);
}

}  // namespace
}  // namespace triflock::scenario
