// Records every controller tick of a flight into a trace (docs/onboard.md,
// "Trace and replay"; the format: triflock/trace/trace.hpp): each UAV's
// parameters and initial state, then per tick its input, inbox, beacons,
// outputs, state after and workspace after (a record equal to that UAV's
// previous one is written as one byte). EpbhaSwarm calls it; the bytes go to a
// sink (io::TraceFile writes them to a file).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "triflock/core/controller.hpp"

namespace triflock::sim {

struct World;

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void Write(const std::uint8_t* bytes, std::size_t n) = 0;
};

class TraceRecorder {
 public:
  explicit TraceRecorder(TraceSink* sink) : sink_(sink) {}
  // The header and every UAV's parameters and initial state.
  void Begin(const World& world, const std::vector<core::ControllerState>& states);
  // One tick of UAV `uav` (its workspace null when memoryless); `handed_over`:
  // its map was handed over after its previous tick.
  void Tick(std::int32_t uav, bool handed_over, const core::ControllerInput& input,
            const core::ControllerOutput& output, const core::ControllerState& state,
            const core::ControllerWorkspace* workspace);
  // The end record.
  void End();
  std::uint64_t ticks() const { return ticks_; }

 private:
  void Put(const std::uint8_t* bytes, std::size_t n);
  template <class T>
  void Value(T value);
  template <class T, class F>
  void Record(T& value, F visit);

  TraceSink* sink_;
  std::vector<std::uint8_t> buffer_;
  std::vector<std::vector<std::uint8_t>> last_state_, last_workspace_;
  std::uint64_t ticks_ = 0;
};

}  // namespace triflock::sim
