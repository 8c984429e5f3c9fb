#include "beacons.hpp"

namespace triflock::sim {

Beacons::Beacons(const World& world, int threads) : world_(world), threads_(static_cast<std::size_t>(threads)) {
  if (!enabled()) return;
  const auto n = static_cast<std::size_t>(world.count);
  heard_.resize(n);
  next_.resize(n);
  sent_now_.assign(n, 0);
}

std::int32_t Beacons::Heard(const SwarmState& state, const UavGrid& grid, std::int64_t step, std::size_t i,
                            core::Beacon* out, int thread) {
  if (!enabled() || state.failed[i]) return 0;
  // the nearest kMaxBeacons, by distance then id (the same for any thread split)
  double d2[core::kMaxBeacons];
  std::int32_t count = 0;
  std::int64_t fresh = 0;  // beacons sent at the last step: received now
  const double xi = state.x[i], yi = state.y[i], zi = state.z[i];
  grid.ForNeighbours(state, i, kBeaconRangeM, [&](std::size_t j) {
    const Entry& e = heard_[j];
    if (e.step < 0) return;
    if (e.step == step - 1) ++fresh;
    const double dx = state.x[j] - xi, dy = state.y[j] - yi, dz = state.z[j] - zi;
    const double d = dx * dx + dy * dy + dz * dz;
    std::int32_t at = count;
    while (at > 0 && (d < d2[at - 1] || (d == d2[at - 1] && e.beacon.sender < out[at - 1].sender))) --at;
    if (at >= core::kMaxBeacons) return;
    const std::int32_t last = count < core::kMaxBeacons ? count : core::kMaxBeacons - 1;
    for (std::int32_t k = last; k > at; --k) {
      d2[k] = d2[k - 1];
      out[k] = out[k - 1];
    }
    d2[at] = d;
    out[at] = e.beacon;
    if (count < core::kMaxBeacons) ++count;
  });
  threads_[static_cast<std::size_t>(thread)].delivered += fresh;
  return count;
}

void Beacons::Send(std::int64_t step, std::size_t i, core::Vec3d position, core::Vec3d target, int thread) {
  if (!enabled()) return;
  const std::int64_t period = world_.beacon_period_steps;
  if ((step + static_cast<std::int64_t>(i)) % period != 0) return;
  Entry& e = next_[i];
  e.beacon.sender = static_cast<std::uint32_t>(i);
  e.beacon.position = {static_cast<float>(position.x), static_cast<float>(position.y), static_cast<float>(position.z)};
  e.beacon.target = {static_cast<float>(target.x), static_cast<float>(target.y), static_cast<float>(target.z)};
  e.step = step;
  sent_now_[i] = 1;
  ++threads_[static_cast<std::size_t>(thread)].sent;
}

void Beacons::Publish(ThreadPool& pool) {
  if (!enabled()) return;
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
