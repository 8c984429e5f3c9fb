#include "beacons.hpp"

#include <algorithm>

#include "triflock/sim/baselines.hpp"
#include "triflock/sim/random.hpp"

namespace triflock::sim {

Beacons::Beacons(const World& world, int threads) : world_(world), threads_(static_cast<std::size_t>(threads)) {
  if (!enabled()) return;
  const auto n = static_cast<std::size_t>(world.count);
  heard_.resize(n);
  next_.resize(n * static_cast<std::size_t>(world.beacon_delay_steps));
  sent_now_.assign(n, 0);
}

std::int32_t Beacons::Heard(const SwarmState& state, const UavGrid& grid, std::int64_t step, std::size_t i,
                            core::Beacon* out, int thread) {
  if (!enabled() || state.failed[i]) return 0;
  // the nearest `capacity`, by distance then id (the same for any thread split)
  constexpr std::int32_t kMost = std::max(core::kMaxBeacons, kBaselineBeacons);
  const std::int32_t capacity = world_.beacon_capacity;
  TRIFLOCK_ASSERT(capacity <= kMost);
  double d2[kMost];
  std::int32_t count = 0;
  std::int64_t fresh = 0;  // beacons sent beacon_delay_steps ago: received now
  const std::int64_t sent_at = step - world_.beacon_delay_steps;
  const double loss = world_.beacon_loss;
  const std::int64_t max_age = world_.beacon_max_age_steps;
  const double xi = state.x[i], yi = state.y[i], zi = state.z[i];
  grid.ForNeighbours(state, i, world_.beacon_range_m, [&](std::size_t j) {
    const Entry& e = heard_[j];
    if (e.step < 0 || (max_age > 0 && step - e.step > max_age)) return;
    // a lost beacon: this receiver does not hear that neighbour this time
    if (loss > 0.0 && UniformFromIds(world_.def.seed ^ 0xbeac0000beac0000ULL, j, static_cast<std::uint64_t>(e.step), i) < loss) {
      return;
    }
    if (e.step == sent_at) ++fresh;
    const double dx = state.x[j] - xi, dy = state.y[j] - yi, dz = state.z[j] - zi;
    const double d = dx * dx + dy * dy + dz * dz;
    std::int32_t at = count;
    while (at > 0 && (d < d2[at - 1] || (d == d2[at - 1] && e.beacon.sender < out[at - 1].sender))) --at;
    if (at >= capacity) return;
    const std::int32_t last = count < capacity ? count : capacity - 1;
    for (std::int32_t k = last; k > at; --k) {
      d2[k] = d2[k - 1];
      out[k] = out[k - 1];
    }
    d2[at] = d;
    out[at] = e.beacon;
    if (count < capacity) ++count;
  });
  threads_[static_cast<std::size_t>(thread)].delivered += fresh;
  return count;
}

void Beacons::Send(std::int64_t step, std::size_t i, core::Vec3d position, core::Vec3d target, int thread) {
  if (!enabled()) return;
  const std::int64_t period = world_.beacon_period_steps;
  if ((step + static_cast<std::int64_t>(i)) % period != 0) return;
  const auto delay = static_cast<std::int64_t>(world_.beacon_delay_steps);
  Entry& e = next_[static_cast<std::size_t>(step % delay) * static_cast<std::size_t>(world_.count) + i];
  e.beacon.sender = static_cast<std::uint32_t>(i);
  e.beacon.position = {static_cast<float>(position.x), static_cast<float>(position.y), static_cast<float>(position.z)};
  e.beacon.target = {static_cast<float>(target.x), static_cast<float>(target.y), static_cast<float>(target.z)};
  e.step = step;
  sent_now_[i] = 1;
  ++threads_[static_cast<std::size_t>(thread)].sent;
}

void Beacons::Publish(ThreadPool& pool, std::int64_t step) {
  if (!enabled()) return;
  const std::int64_t delay = world_.beacon_delay_steps;
  if (delay > 1) {
    // the beacons sent delay - 1 steps ago, from their slot of the delay line
    const std::int64_t sent = step - delay + 1;
    if (sent < 0) return;
    const auto n = static_cast<std::size_t>(world_.count);
    const Entry* slot = next_.data() + static_cast<std::size_t>(sent % delay) * n;
    pool.ForThreads(world_.count, 4 * ThreadPool::kMinPerThread, [&](std::int64_t begin, std::int64_t end, int) {
      for (auto i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i) {
        if (slot[i].step == sent) heard_[i] = slot[i];
      }
    });
    return;
  }
  pool.ForThreads(world_.count, 4 * ThreadPool::kMinPerThread, [&](std::int64_t begin, std::int64_t end, int) {
    for (auto i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i) {
      if (!sent_now_[i]) continue;
      sent_now_[i] = 0;
      heard_[i] = next_[i];
    }
  });
}

std::int64_t Beacons::sent() const {
  std::int64_t total = 0;
  for (const Counters& c : threads_) total += c.sent;
  return total;
}

std::int64_t Beacons::delivered() const {
  std::int64_t total = 0;
  for (const Counters& c : threads_) total += c.delivered;
  return total;
}

}  // namespace triflock::sim
