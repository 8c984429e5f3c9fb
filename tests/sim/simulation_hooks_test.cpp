// What the Python module asks of the simulator (docs/python.md): Fail and SetGoal
// between steps, the kinematics record, and whole-swarm controllers.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <vector>

#include "triflock/scenario/scenario.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(TRIFLOCK_SOURCE_DIR) / "scenarios";

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(SimulationHooks, TheKinematicsRecordHoldsThePositionsAndChangesNoBit) {
  const World world = BuildWorld(scenario::LoadScenarioFile(kScenarios / "paper-five-uavs.yaml"));
  Simulation recorded(world, 1), plain(world, 1);
  EXPECT_EQ(plain.recorded_positions(), nullptr);
  recorded.set_kinematics_record(true);
  const double* p = recorded.recorded_positions();
  const double* v = recorded.recorded_velocities();
  ASSERT_NE(p, nullptr);
  std::vector<double> before(p, p + 3 * world.count);
  for (int k = 0; k < 400; ++k) {
    recorded.Step();
    plain.Step();
    ASSERT_EQ(recorded.recorded_positions(), p) << "the record stays where it is";
    for (std::int32_t i = 0; i < world.count; ++i) {
      const auto u = static_cast<std::size_t>(i);
      ASSERT_EQ(p[3 * u], recorded.x()[u]);
      ASSERT_EQ(p[3 * u + 1], recorded.y()[u]);
      ASSERT_EQ(p[3 * u + 2], recorded.z()[u]);
      for (int a = 0; a < 3; ++a) {
        ASSERT_NEAR(v[3 * u + a], (p[3 * u + a] - before[3 * u + a]) / world.def.sim.dt, 1e-9);
      }
    }
    before.assign(p, p + 3 * world.count);
  }
  EXPECT_TRUE(SameBits(recorded.x(), plain.x()) && SameBits(recorded.y(), plain.y()) &&
              SameBits(recorded.z(), plain.z()));
}

TEST(SimulationHooks, FailIsTheScenariosFailureAtTheSameStep) {
  const WorldDef def = scenario::LoadScenarioFile(kScenarios / "follower-failure.yaml");
  const World planned = BuildWorld(def);
  ASSERT_EQ(planned.failures.size(), 1u);
  WorldDef healthy = def;
  healthy.faults.uav_failures.clear();
  const World asked = BuildWorld(healthy);
  Simulation a(planned, 1), b(asked, 1);
  while (!a.Finished()) {
    if (b.step() == planned.failures[0].step) b.Fail(planned.failures[0].uav);
    a.Step();
    b.Step();
    ASSERT_TRUE(SameBits(a.x(), b.x()) && SameBits(a.z(), b.z())) << "step " << a.step();
  }
  EXPECT_EQ(a.metrics().uav_failures, 1);
  EXPECT_EQ(b.metrics().uav_failures, 1);
  EXPECT_EQ(a.metrics().repairs, b.metrics().repairs);
  EXPECT_THROW(b.Fail(5), std::out_of_range);
}

TEST(SimulationHooks, SetGoalMovesTheTeamGoalAndGivesAFollowerItsOwn) {
  World world = BuildWorld(scenario::LoadScenarioFile(kScenarios / "free-space.yaml"));
  SetGoal(world, 0, {12, -1, 1});
  SetGoal(world, 4, {11, -2, 0.6});
  EXPECT_EQ(world.waypoints.back(), (Vec3{12, -1, 1}));
  EXPECT_TRUE(world.Params(4).has_individual_goal);
  EXPECT_FALSE(world.Params(3).has_individual_goal);
  Simulation sim(world, 1);
  while (!sim.Finished()) sim.Step();
  EXPECT_TRUE(sim.MissionAccomplished());
  EXPECT_NEAR(sim.x()[0], 12, 0.1);
  EXPECT_NEAR(sim.y()[4], -2, 0.1);
  EXPECT_NEAR(sim.z()[4], 0.6, 0.1);
  EXPECT_THROW(SetGoal(world, 9, {1, 1, 1}), std::out_of_range);
}

// hovers every UAV, counting its calls
class WholeSwarmHover final : public SwarmController {
 public:
  void Init(const World& world) override { count_ = world.count; }
  void Step(const World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
            core::ControllerOutput* outputs) override {
    EXPECT_EQ(begin, 0);
    EXPECT_EQ(end, count_);
    for (std::int32_t i = begin; i < end; ++i) {
      outputs[i] = core::ControllerOutput{};
      outputs[i].target = inputs[i].position;
      outputs[i].speed_mps = static_cast<core::Real>(world.def.uav.speed);
      outputs[i].leader = world.Link(i).leader;
    }
    ++calls;
  }
  std::uint64_t FaultCount() const override { return 0; }
  bool WholeSwarm() const override { return true; }
  int calls = 0;

 private:
  std::int32_t count_ = 0;
};

TEST(SimulationHooks, AWholeSwarmControllerGetsEveryUavInOneCallOnOneThread) {
  scenario::LoadOptions options;
  options.overrides = {"swarm.count=600", "arena={min: [-40, -40, 0], max: [40, 40, 3]}", "obstacles=[]"};
  const WorldDef def = scenario::LoadScenarioFile(kScenarios / "lattice-63.yaml", options);  // 600: over a block
  const World world = BuildWorld(def);
  auto controller = std::make_unique<WholeSwarmHover>();
  WholeSwarmHover* hover = controller.get();
  Simulation sim(world, 2, std::move(controller));
  EXPECT_EQ(sim.threads(), 1);
  for (int k = 0; k < 5; ++k) sim.Step();
  EXPECT_EQ(hover->calls, 5);
}

}  // namespace
}  // namespace triflock::sim
