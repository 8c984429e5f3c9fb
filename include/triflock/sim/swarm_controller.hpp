// The flocking algorithm as the simulator sees it: the interface that
// Simulation::Step calls once per block of UAVs to turn each UAV's sensor
// readings and received messages into a commanded coordinate. The simulator
// never looks inside. EpbhaSwarm (triflock::core's controller on every UAV) is
// the paper's algorithm behind it (bench/decision_replay.cpp runs the same
// controller through it to record its decisions); the Python module puts a
// Python function behind it (python/src/callback_swarm.hpp, docs/python.md). ARGoS-style: a controller
// sees only its sensors and actuators.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "triflock/core/controller.hpp"
#include "triflock/sim/trace_recorder.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {

class SwarmController {
 public:
  virtual ~SwarmController() = default;
  // Called once before the first step, with every UAV hovering at its start.
  virtual void Init(const World& world) = 0;
  // Ticks UAVs [begin, end): inputs[k] and outputs[k] belong to UAV begin + k.
  // Must touch only those UAVs' own memory: ranges run in parallel.
  virtual void Step(const World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
                    core::ControllerOutput* outputs) = 0;
  // Faulty sensor readings the controllers have seen and ignored, in total.
  virtual std::uint64_t FaultCount() const = 0;
  // UAV `uav`'s planning map (docs/algorithm.md §12), null when it has none:
  // what the report draws of what a UAV remembers.
  virtual const core::PlanMap* PlanMapOf(std::int32_t uav) const {
    (void)uav;
    return nullptr;
  }
  // true: Step gets every UAV in one call a step (begin 0, end count), on one
  // thread: a controller that decides for the whole swarm at once, such as the
  // Python module's callback (docs/python.md). The simulator then flies on one
  // thread, whatever it was asked for.
  virtual bool WholeSwarm() const { return false; }
};

// The paper's algorithm: triflock::core's controller on every UAV.
class EpbhaSwarm final : public SwarmController {
 public:
  // `trace`: records every tick (docs/onboard.md; one thread: ticks in UAV order)
  explicit EpbhaSwarm(TraceRecorder* trace = nullptr) : trace_(trace) {}
  void Init(const World& world) override;
  void Step(const World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
            core::ControllerOutput* outputs) override;
  std::uint64_t FaultCount() const override;
  const core::PlanMap* PlanMapOf(std::int32_t uav) const override;

 private:
  std::vector<core::ControllerState> states_;
  // planning with memory (docs/algorithm.md §12): one workspace a UAV, empty when memoryless
  std::vector<core::ControllerWorkspace> workspaces_;
  // each UAV's planning map, allocated when its controller first asks
  // (ControllerOutput::wants_map): memory_kib KiB for the few that stall
  struct MapBlock {
    core::PlanMap plan;
    std::unique_ptr<std::uint16_t[]> words;
  };
  std::vector<std::unique_ptr<MapBlock>> maps_;
  std::uint32_t map_words_ = 0;
  TraceRecorder* trace_ = nullptr;
  std::vector<std::uint8_t> handed_over_;  // tracing: the map was handed over after the UAV's last tick
};

std::unique_ptr<SwarmController> MakeEpbhaSwarm(TraceRecorder* trace = nullptr);

// The controller of the algorithm the world flies (swarm.algorithm): EpbhaSwarm
// with `trace`, or a baseline of docs/baselines.md (which records no trace).
std::unique_ptr<SwarmController> MakeSwarmController(const World& world, TraceRecorder* trace = nullptr);

}  // namespace triflock::sim
