#include "radio.hpp"

#include <chrono>

#include "triflock/sim/random.hpp"

namespace triflock::sim {

Radio::Radio(const World& world, int threads) : world_(world), threads_(static_cast<std::size_t>(threads)) {
  const auto n = static_cast<std::size_t>(world.count);
  const auto latency = static_cast<std::size_t>(world.latency_steps);
  sending_.assign(n, 0);
  outbox_.resize(n);
  mailbox_.resize(latency * n);
  mail_full_.assign(latency * n, 0);
}

double Radio::seconds() const {
  double total = 0.0;
  for (const Counters& t : threads_) total += t.seconds;
  return total;
}

void Radio::Broadcast(ThreadPool& pool, const SwarmState& state, std::int64_t step) {
  // a counter-based draw decides a loss: the same for any thread split
  const Slot due = Due(step);
  const CommsDef& comms = world_.def.comms;
  const double range2 = comms.range * comms.range;
  const std::int32_t* leaders = state.leader.data();
  const double* x = state.x.data();
  const double* y = state.y.data();
  const double* z = state.z.data();
  pool.ForThreads(world_.count, 4 * ThreadPool::kMinPerThread, [&](std::int64_t begin, std::int64_t end, int thread) {
    const auto t0 = std::chrono::steady_clock::now();
    for (auto f = static_cast<std::size_t>(begin); f < static_cast<std::size_t>(end); ++f) {
      // a UAV listens to the leader its controller follows now (a repaired
      // tree differs from the plan); a failed one hears nothing
      const std::int32_t leader = leaders[f];
      if (leader < 0 || state.failed[f]) continue;
      const auto l = static_cast<std::size_t>(leader);
      if (!sending_[l]) continue;
      const double ex = x[f] - x[l];
      const double ey = y[f] - y[l];
      const double ez = z[f] - z[l];
      if (ex * ex + ey * ey + ez * ez > range2) continue;
      if (comms.loss > 0.0 &&
          UniformFromIds(world_.def.seed, l, outbox_[l].sequence, static_cast<std::uint64_t>(f)) < comms.loss) {
        continue;
      }
      due.mail[f] = outbox_[l];
      due.full[f] = 1;
    }
    threads_[static_cast<std::size_t>(thread)].seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  });
  std::int64_t sent = 0;
  for (Counters& t : threads_) {
    sent += t.sent;
    t.sent = 0;
    delivered_ += t.delivered;
    t.delivered = 0;
  }
  step_sent_ = sent;
  sent_ += sent;
}

}  // namespace triflock::sim
