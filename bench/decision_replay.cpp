// triflock_decision_replay: flies scenarios, records every controller tick
// that decides a new lattice coordinate (output.decided), then replays each
// of those ticks alone from the same parameters, state and input. Under
// valgrind (tools/controller-instructions.sh) every replayed tick is one
// callgrind dump, so the instructions of each decision can be counted.
//   triflock_decision_replay SCENARIO...   -> prints the number of decisions
#include <cstdio>
#include <exception>
#include <memory>
#include <vector>

#include <valgrind/callgrind.h>

#include "triflock/scenario/scenario.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/swarm_controller.hpp"
#include "triflock/sim/world.hpp"

namespace {

using namespace triflock;

struct Decision {
  core::ControllerParams params;  // waypoints point into the world, which outlives the replay
  core::ControllerState state;    // before the tick
  core::ControllerInput input;
  std::vector<core::Message> inbox;
  // planning memory (docs/algorithm.md §12): the workspace before the tick, when there is one
  std::shared_ptr<const core::ControllerWorkspace> workspace;
  // ... and its planning map with the map's words, once it has one
  std::shared_ptr<const core::PlanMap> plan;
  std::shared_ptr<const std::vector<std::uint16_t>> words;
};

// The paper's controller on every UAV, keeping a copy of each deciding tick.
class RecordingSwarm final : public sim::SwarmController {
 public:
  explicit RecordingSwarm(std::vector<Decision>* out) : out_(out) {}
  void Init(const sim::World& world) override {
    states_.resize(static_cast<std::size_t>(world.count));
    workspaces_.assign(world.def.planner.memory_kib > 0 ? static_cast<std::size_t>(world.count) : 0, {});
    plans_.clear();
    plans_.resize(workspaces_.size());
    words_.assign(workspaces_.size(), {});
    map_words_ = static_cast<std::uint32_t>(world.def.planner.memory_kib) * 512u;
    for (std::int32_t i = 0; i < world.count; ++i) {
      core::ControllerInit(world.Params(i), core::ToCore(world.starts[static_cast<std::size_t>(i)]),
                           &states_[static_cast<std::size_t>(i)]);
    }
  }
  void Step(const sim::World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
            core::ControllerOutput* outputs) override {
    for (std::int32_t i = begin; i < end; ++i) {
      const auto k = static_cast<std::size_t>(i - begin);
      core::ControllerParams params = world.Params(i);
      core::ControllerWorkspace* ws = workspaces_.empty() ? nullptr : &workspaces_[static_cast<std::size_t>(i)];
      params.workspace = ws;
      core::ControllerState& state = states_[static_cast<std::size_t>(i)];
      const core::ControllerState before = state;
      const core::ControllerWorkspace ws_before = ws ? *ws : core::ControllerWorkspace{};
      const bool planned = ws && ws->map.plan;
      const core::PlanMap plan_before = planned ? *ws->map.plan : core::PlanMap{};
      std::vector<std::uint16_t> words_before;
      if (planned) words_before = words_[static_cast<std::size_t>(i)];
      core::ControllerStep(params, &state, inputs[k], &outputs[k]);
      if (outputs[k].wants_map) {  // first need, as sim::EpbhaSwarm hands it over
        auto& plan = plans_[static_cast<std::size_t>(i)];
        auto& words = words_[static_cast<std::size_t>(i)];
        plan = std::make_unique<core::PlanMap>();
        words.assign(map_words_, 0);
        plan->words = words.data();
        plan->word_count = map_words_;
        ws->map.plan = plan.get();
      }
      if (!outputs[k].decided) continue;
      Decision d{params, before, inputs[k], {}, nullptr, nullptr, nullptr};
      if (ws) d.workspace = std::make_shared<const core::ControllerWorkspace>(ws_before);
      if (planned) {
        d.plan = std::make_shared<const core::PlanMap>(plan_before);
        d.words = std::make_shared<const std::vector<std::uint16_t>>(std::move(words_before));
      }
      d.inbox.assign(inputs[k].inbox, inputs[k].inbox + inputs[k].inbox_count);
      out_->push_back(std::move(d));
    }
  }
  std::uint64_t FaultCount() const override { return 0; }

 private:
  std::vector<Decision>* out_;
  std::vector<core::ControllerState> states_;
  std::vector<core::ControllerWorkspace> workspaces_;
  std::vector<std::unique_ptr<core::PlanMap>> plans_;
  std::vector<std::vector<std::uint16_t>> words_;
  std::uint32_t map_words_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: triflock_decision_replay SCENARIO...\n");
    return 2;
  }
  try {
    std::vector<std::unique_ptr<sim::World>> worlds;
    std::vector<Decision> decisions;
    for (int a = 1; a < argc; ++a) {
      const sim::WorldDef def = scenario::LoadScenarioFile(argv[a], {});
      worlds.push_back(std::make_unique<sim::World>(sim::BuildWorld(def)));
      const std::size_t before = decisions.size();
      sim::Simulation simulation(*worlds.back(), 1, std::make_unique<RecordingSwarm>(&decisions));
      while (!simulation.Finished()) simulation.Step();
      std::printf("%s: %zu decisions\n", argv[a], decisions.size() - before);
    }
    // the replay: instrumentation starts here, and callgrind collects only
    // inside ControllerStep (--toggle-collect); one dump per decision
    CALLGRIND_START_INSTRUMENTATION;
    CALLGRIND_ZERO_STATS;
    core::ControllerOutput out;
    std::uint64_t checksum = 0;
    for (Decision& d : decisions) {
      core::ControllerState state = d.state;
      core::ControllerWorkspace workspace = d.workspace ? *d.workspace : core::ControllerWorkspace{};
      d.params.workspace = d.workspace ? &workspace : nullptr;
      core::PlanMap plan = d.plan ? *d.plan : core::PlanMap{};
      std::vector<std::uint16_t> words = d.words ? *d.words : std::vector<std::uint16_t>{};
      if (d.plan) {
        plan.words = words.data();
        workspace.map.plan = &plan;
      }
      d.input.inbox = d.inbox.data();
      core::ControllerStep(d.params, &state, d.input, &out);
      CALLGRIND_DUMP_STATS;
      checksum += out.decided ? 1 : 0;
    }
    CALLGRIND_STOP_INSTRUMENTATION;
    std::printf("replayed %zu decisions (%llu decided again)\n", decisions.size(),
                static_cast<unsigned long long>(checksum));
    return checksum == decisions.size() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
