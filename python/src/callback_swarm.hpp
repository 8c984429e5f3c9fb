// A swarm controller written in Python (docs/python.md, "Bring your own
// controller"): once a step the simulator hands every UAV's inputs to one
// Python function, fn(obs), as numpy arrays, and takes a commanded coordinate a
// UAV back. The simulator's side of it is sim::SwarmController, the interface
// the paper's controller flies behind too. Slow (a Python call and a few array
// copies a step): for prototyping controllers, not for large swarms.
//
// obs (refreshed in place every step; copy what is kept):
//   time          s
//   position      count x 3, m: each UAV's position estimate (what its controller gets)
//   sensors       count x 6, m: front, back, left, right, top, bottom; +inf: nothing seen
//   inbox         count x 3, m: the position in the message received this step (NaN rows: none)
//   inbox_sender  count: the UAV that sent it (-1: none)
//   goal          count x 3, m: its individual goal, else the team goal plus its formation slot
//   leader        count: the UAV it follows in the formation plan (-1: none)
// fn returns a count x 3 array of commanded coordinates, or a dict with "target"
// (that array) and optionally "speed" (m/s, a number or one a UAV; at most
// uav.speed * uav.boost), "send" (one bool a UAV: send the target as a position
// message to the UAVs that follow it) and "mode" (one mode number a UAV).
//
// An exception in fn, or a result of the wrong shape, does not unwind through the
// simulator: the UAVs hover for that step and the error is raised again once the
// step is over (take_error).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <exception>
#include <vector>

#include "sensor_record.hpp"
#include "triflock/sim/swarm_controller.hpp"

namespace triflock::python {

class CallbackSwarm final : public sim::SwarmController {
 public:
  CallbackSwarm(pybind11::object fn, SensorRecord* record) : fn_(std::move(fn)), record_(record) {}
  ~CallbackSwarm() override;

  void Init(const sim::World& world) override;
  void Step(const sim::World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
            core::ControllerOutput* outputs) override;
  std::uint64_t FaultCount() const override { return nan_readings_; }
  bool WholeSwarm() const override { return true; }

  // s, the simulated time of the next step (obs["time"]; the controllers' own clock is a float)
  void set_time(double t) { time_s_ = t; }
  // the error fn raised (or its result's) at the last step; null when none; cleared
  std::exception_ptr take_error() { return std::exchange(error_, nullptr); }
  // m, count x 3: what obs["goal"] holds (the world's goals, after set_goal too)
  static void GoalsOf(const sim::World& world, double* out);

 private:
  // every UAV of begin .. end - 1 hovers where it is, in `wait`
  void Hover(const sim::World& world, std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs,
             core::ControllerOutput* outputs) const;
  void Take(const sim::World& world, const pybind11::handle& result, const core::ControllerInput* inputs,
            core::ControllerOutput* outputs);

  pybind11::object fn_;
  SensorRecord* record_;
  std::int32_t count_ = 0;
  pybind11::dict obs_;
  pybind11::array_t<double> position_, sensors_, inbox_, goal_;
  pybind11::array_t<std::int32_t> inbox_sender_, leader_;
  std::vector<std::uint32_t> sequence_;  // per UAV: its next message's
  std::uint64_t nan_readings_ = 0;
  double time_s_ = 0.0;
  std::exception_ptr error_;
};

}  // namespace triflock::python
