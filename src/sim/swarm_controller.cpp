#include "triflock/sim/swarm_controller.hpp"

#include "triflock/sim/baselines.hpp"

namespace triflock::sim {

void EpbhaSwarm::Init(const World& world) {
  states_.resize(static_cast<std::size_t>(world.count));
  core::ControllerParams params;
  for (std::int32_t i = 0; i < world.count; ++i) {
    world.FillParams(i, &params);
    core::ControllerInit(params, core::ToCore(world.Start(i)), &states_[static_cast<std::size_t>(i)]);
  }
  workspaces_.clear();
  maps_.clear();
  map_words_ = static_cast<std::uint32_t>(world.def.planner.memory_kib) * 512u;
  if (world.def.planner.memory_kib > 0) {
    workspaces_.resize(static_cast<std::size_t>(world.count));
    maps_.resize(static_cast<std::size_t>(world.count));
  }
  if (trace_) {
    handed_over_.assign(static_cast<std::size_t>(world.count), 0);
    trace_->Begin(world, states_);
  }
}

void EpbhaSwarm::Step(const World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
                      core::ControllerOutput* outputs) {
  // the shared parameters are copied once per range; each UAV patches its own fields
  core::ControllerParams params = world.base_params;
  for (std::int32_t i = begin; i < end; ++i) {
    const auto k = static_cast<std::size_t>(i - begin);
    world.PatchParams(i, &params);
    params.workspace = workspaces_.empty() ? nullptr : &workspaces_[static_cast<std::size_t>(i)];
    core::ControllerStep(params, &states_[static_cast<std::size_t>(i)], inputs[k], &outputs[k]);
    if (trace_) {
      trace_->Tick(i, handed_over_[static_cast<std::size_t>(i)] != 0, inputs[k], outputs[k],
                   states_[static_cast<std::size_t>(i)], params.workspace);
      handed_over_[static_cast<std::size_t>(i)] = outputs[k].wants_map ? 1 : 0;
    }
    if (outputs[k].wants_map) {
      // first need: this UAV's own words (its range's thread alone touches them)
      auto& block = maps_[static_cast<std::size_t>(i)];
      block = std::make_unique<MapBlock>();
      block->words = std::make_unique<std::uint16_t[]>(map_words_);  // zeroed
      block->plan.words = block->words.get();
      block->plan.word_count = map_words_;
      params.workspace->map.plan = &block->plan;
    }
  }
}

std::uint64_t EpbhaSwarm::FaultCount() const {
  std::uint64_t total = 0;
  for (const auto& s : states_) total += s.nan_readings;
  return total;
}

const core::PlanMap* EpbhaSwarm::PlanMapOf(std::int32_t uav) const {
  if (uav < 0 || static_cast<std::size_t>(uav) >= maps_.size()) return nullptr;
  const auto& block = maps_[static_cast<std::size_t>(uav)];
  return block ? &block->plan : nullptr;
}

std::unique_ptr<SwarmController> MakeEpbhaSwarm(TraceRecorder* trace) { return std::make_unique<EpbhaSwarm>(trace); }

std::unique_ptr<SwarmController> MakeSwarmController(const World& world, TraceRecorder* trace) {
  const SwarmAlgorithm algorithm = world.def.swarm.algorithm;
  if (algorithm == SwarmAlgorithm::kEpbha) return MakeEpbhaSwarm(trace);
  return MakeBaselineSwarm(algorithm);
}

}  // namespace triflock::sim
