// The paper's controller (sim::EpbhaSwarm) as the Python module flies it: the
// same controllers, ticked the same way, with their sensor readings kept for
// Simulation.sensors (sensor_record.hpp). The flight is the command line's.
#pragma once

#include <memory>

#include "sensor_record.hpp"
#include "triflock/sim/swarm_controller.hpp"

namespace triflock::python {

class RecordingSwarm final : public sim::SwarmController {
 public:
  RecordingSwarm(std::unique_ptr<sim::SwarmController> inner, SensorRecord* record)
      : inner_(std::move(inner)), record_(record) {}
  void Init(const sim::World& world) override {
    record_->Resize(world.count);
    inner_->Init(world);
  }
  void Step(const sim::World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
            core::ControllerOutput* outputs) override {
    record_->Write(begin, end, inputs);
    inner_->Step(world, begin, end, inputs, outputs);
  }
  std::uint64_t FaultCount() const override { return inner_->FaultCount(); }
  const core::PlanMap* PlanMapOf(std::int32_t uav) const override { return inner_->PlanMapOf(uav); }
  bool WholeSwarm() const override { return inner_->WholeSwarm(); }

 private:
  std::unique_ptr<sim::SwarmController> inner_;
  SensorRecord* record_;
};

}  // namespace triflock::python
