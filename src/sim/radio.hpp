// The radio stage of Simulation::Step: one-way broadcasts from each leader to
// the UAVs that follow it, within comms.range, lost with probability
// comms.loss and delivered comms.latency later (docs/scenario-format.md).
// Each UAV's mailbox holds the next latency_steps steps (slot = delivery step
// mod latency_steps): a UAV listens to one leader, which sends at most once a
// step, so it receives at most one message a step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "parallel.hpp"
#include "swarm_state.hpp"
#include "triflock/core/controller.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::sim {

class Radio {
 public:
  Radio(const World& world, int threads);

  // the mailbox slot of the messages due at one step (Due)
  struct Slot {
    core::Message* mail;
    std::uint8_t* full;
  };
  Slot Due(std::int64_t step) {
    const auto n = static_cast<std::size_t>(world_.count);
    const auto slot = static_cast<std::size_t>(step % world_.latency_steps);
    return {mailbox_.data() + slot * n, mail_full_.data() + slot * n};
  }
  // one thread's message counts of this step, and its time so far
  struct alignas(64) Counters {
    std::int64_t sent = 0;
    std::int64_t delivered = 0;
    double seconds = 0.0;
  };
  Counters& counters(int thread) { return threads_[static_cast<std::size_t>(thread)]; }

  // The think pass, per UAV: Deliver hands UAV i the message due now (at most
  // one) before its controller ticks; Post takes the controller's outgoing
  // message, sent by Broadcast. (Inline: they run inside the per-UAV loop.)
  void Deliver(Slot due, std::size_t i, core::ControllerInput& input, Counters& counters) {
    if (due.full[i]) {
      due.full[i] = 0;
      input.inbox = due.mail + i;
      input.inbox_count = 1;
      ++counters.delivered;
    } else {
      input.inbox = nullptr;
      input.inbox_count = 0;
    }
  }
  void Post(std::size_t i, const core::ControllerOutput& o, Counters& counters) {
    sending_[i] = o.send ? 1 : 0;
    if (o.send) {
      outbox_[i] = o.message;
      ++counters.sent;
    }
  }

  // Each follower hears this step's message of its leader (state.leader) when
  // in range and not lost; it is due latency_steps after `step`.
  void Broadcast(ThreadPool& pool, const SwarmState& state, std::int64_t step);

  std::int64_t sent() const { return sent_; }             // so far
  std::int64_t delivered() const { return delivered_; }   // so far, as of the last Broadcast
  std::int64_t sent_last_step() const { return step_sent_; }
  double seconds() const;

 private:
  const World& world_;
  // this step's outgoing message of each UAV (byte flags say which hold a
  // message: the think and radio passes stream them, not the 24-byte messages)
  std::vector<std::uint8_t> sending_;
  std::vector<core::Message> outbox_;
  std::vector<core::Message> mailbox_;   // latency_steps x count
  std::vector<std::uint8_t> mail_full_;  // latency_steps x count
  std::vector<Counters> threads_;
  std::int64_t sent_ = 0;
  std::int64_t delivered_ = 0;
  std::int64_t step_sent_ = 0;
};

}  // namespace triflock::sim
