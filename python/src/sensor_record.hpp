// The six proximity readings of every UAV at its last tick, count x 6 doubles
// (front, back, left, right, top, bottom a row; m, +inf where a sensor sees
// nothing): the simulator hands them to the controllers block by block and keeps
// none, so the Python module's controllers write them here as they tick, and
// Simulation.sensors views this block (docs/python.md).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "triflock/core/controller.hpp"

namespace triflock::python {

class SensorRecord {
 public:
  void Resize(std::int32_t count) { readings_.assign(static_cast<std::size_t>(count) * core::kDirCount, kNothing); }
  // UAVs [begin, end) from their controller inputs (ranges of different threads never overlap)
  void Write(std::int32_t begin, std::int32_t end, const core::ControllerInput* inputs) {
    for (std::int32_t i = begin; i < end; ++i) {
      const core::SensorReadings& s = inputs[i - begin].sensors;
      double* row = readings_.data() + static_cast<std::size_t>(i) * core::kDirCount;
      for (int d = 0; d < core::kDirCount; ++d) {
        row[d] = s.range_m[d] == core::kNoReading ? kNothing : static_cast<double>(s.range_m[d]);
      }
    }
  }
  const double* data() const { return readings_.data(); }
  double* data() { return readings_.data(); }

  static constexpr double kNothing = std::numeric_limits<double>::infinity();

 private:
  std::vector<double> readings_;
};

}  // namespace triflock::python
