#include "triflock/sim/swarm_controller.hpp"

namespace triflock::sim {

void EpbhaSwarm::Init(const World& world) {
  states_.resize(static_cast<std::size_t>(world.count));
  for (std::int32_t i = 0; i < world.count; ++i) {
    core::ControllerInit(world.params[static_cast<std::size_t>(i)], world.starts[static_cast<std::size_t>(i)],
                         &states_[static_cast<std::size_t>(i)]);
  }
}

void EpbhaSwarm::Step(const World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
                      core::ControllerOutput* outputs) {
  for (std::int32_t i = begin; i < end; ++i) {
    const auto k = static_cast<std::size_t>(i);
    core::ControllerStep(world.params[k], &states_[k], inputs[k], &outputs[k]);
  }
}

std::uint64_t EpbhaSwarm::FaultCount() const {
  std::uint64_t total = 0;
  for (const auto& s : states_) total += s.nan_readings;
  return total;
}

std::unique_ptr<SwarmController> MakeEpbhaSwarm() { return std::make_unique<EpbhaSwarm>(); }

}  // namespace triflock::sim
