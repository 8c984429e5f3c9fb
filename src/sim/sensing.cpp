#include "sensing.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "triflock/sim/random.hpp"
#include "obstacle_index.hpp"
#include "triflock/sim/geometry.hpp"
#include "uav_grid.hpp"

namespace triflock::sim {

using core::kDirCount;

Sensing::Sensing(const World& world, int threads)
    : world_(world), bits_(static_cast<std::size_t>(world.count), 0), threads_(static_cast<std::size_t>(threads)) {
  if (world.sensor_period_steps > 1) held_.resize(static_cast<std::size_t>(world.count));
}

std::int64_t Sensing::readings_dropped() const {
  std::int64_t total = 0;
  for (const PerThread& t : threads_) total += t.dropped;
  return total;
}

void Sensing::Block(const SwarmState& state, const UavGrid& grid, SensingHints& hints, std::int64_t step,
                    std::size_t begin, std::size_t end, core::ControllerInput* inputs, int thread) {
  // sensors sample at their own rate; between samples the last reading holds
  if (step % world_.sensor_period_steps == 0) {
    Sense(state, grid, hints, step, begin, end, inputs, &threads_[static_cast<std::size_t>(thread)].dropped);
  } else {
    for (std::size_t i = begin; i < end; ++i) inputs[i - begin].sensors = held_[i];
  }
  std::memset(hints.near_uav.data() + begin, 0, end - begin);  // found again by this step's pair sweep
}

void Sensing::Sense(const SwarmState& state, const UavGrid& grid, const SensingHints& hints, std::int64_t step,
                    std::size_t begin, std::size_t end, core::ControllerInput* inputs, std::int64_t* dropped) {
  const FaultsDef& faults = world_.def.faults;
  const double range = world_.def.sensors.range;
  const double radius = world_.def.uav.radius;
  const bool see_uavs = world_.def.sensors.detect_uavs;
  const Box* boxes = world_.obstacles->boxes().data();
  const double* x = state.x.data();
  const double* y = state.y.data();
  const double* z = state.z.data();
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 p{x[i], y[i], z[i]};
    double best[kDirCount];
    const std::uint8_t near = hints.near_static[i];
    if (near & kNearFace) {
      SenseArena(world_.def.arena, p, world_.sin_half, best);
    } else {
      for (double& b : best) b = std::numeric_limits<double>::infinity();
    }
    if (near & kNearBox) {
      for (std::int32_t id : world_.obstacles->Near(p)) {
        SenseBox(boxes[static_cast<std::size_t>(id)], p, world_.tan_half, range, best);
      }
    }
    const std::uint8_t close = hints.near_uav[i];
    if ((see_uavs || state.failed_count > 0) && close > 0) {
      auto sense = [&](std::size_t j) {
        if (!see_uavs && state.failed[j] != kFailed) return;  // a fallen UAV is an obstacle like any other
        SenseSphere({x[j], y[j], z[j]}, radius, p, world_.cos_half, world_.sin_half, best);
      };
      if (close <= kCloseSlots) {
        // the UAVs the last pair sweep found within range, at these positions
        for (std::uint8_t k = 0; k < close; ++k) sense(static_cast<std::size_t>(hints.close_ids[i * kCloseSlots + k]));
      } else {
        grid.ForNeighbours(state, i, range + radius, sense);
      }
    }
    // sensor faults: a seen reading may drop out or carry Gaussian noise
    // (counter-based draws from seed, step, UAV and sensor: thread-order free)
    if (faults.sensor_dropout > 0.0 || faults.sensor_noise > 0.0) {
      for (int d = 0; d < kDirCount; ++d) {
        if (!(best[d] <= range)) continue;
        const std::uint64_t key = static_cast<std::uint64_t>(i) * kDirCount + static_cast<std::uint64_t>(d);
        if (faults.sensor_dropout > 0.0 &&
            UniformFromIds(world_.def.seed, 0x5e05u, static_cast<std::uint64_t>(step), key) < faults.sensor_dropout) {
          best[d] = 1e300;
          ++*dropped;
          continue;
        }
        if (faults.sensor_noise > 0.0) {
          const double u1 = UniformFromIds(world_.def.seed, 0x401eu, static_cast<std::uint64_t>(step), key);
          const double u2 = UniformFromIds(world_.def.seed, 0x401fu, static_cast<std::uint64_t>(step), key);
          const double gauss = std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * core::kPiD * u2);
          best[d] = std::max(0.0, best[d] + faults.sensor_noise * gauss);
        }
      }
    }
    std::uint8_t bits = 0;
    core::SensorReadings& out = inputs[i - begin].sensors;
    for (int d = 0; d < kDirCount; ++d) {
      const bool active = best[d] <= range;
      out.range_m[d] = active ? static_cast<core::Real>(best[d]) : core::kNoReading;
      if (active) bits = static_cast<std::uint8_t>(bits | (1u << d));
    }
    bits_[i] = bits;
    if (!held_.empty()) held_[i] = out;
  }
}

}  // namespace triflock::sim
