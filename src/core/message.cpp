// Messages (docs/algorithm.md §5): the wire format, and how a controller takes
// its leader's messages from the inbox. What it sends when (a new coordinate,
// the dissolve beacon, the heartbeat) are the per-tick rules MakeMessage,
// Guides and SendBeacons in controller_internal.hpp.
#include "triflock/core/message.hpp"

#include <bit>
#include <cstring>

#include "controller_internal.hpp"

namespace triflock::core {

namespace {
// An unsigned integer in little-endian bytes. (On a little-endian machine,
// the target's and the host's, those are the value's own: a copy, one
// unaligned access on the target rather than its bytes shifted one by one.)
template <class U>
void PutLE(std::uint8_t* out, U v) {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(out, &v, sizeof v);
  } else {
    for (unsigned i = 0; i < sizeof v; ++i) out[i] = static_cast<std::uint8_t>(v >> (8 * i));
  }
}
template <class U>
U GetLE(const std::uint8_t* in) {
  U v = 0;
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(&v, in, sizeof v);
  } else {
    for (unsigned i = 0; i < sizeof v; ++i) v = static_cast<U>(v | static_cast<U>(in[i]) << (8 * i));
  }
  return v;
}
}  // namespace

std::size_t EncodeMessage(const Message& message, std::uint8_t* out) {
  out[0] = static_cast<std::uint8_t>(message.kind);
  out[1] = message.flags;
  PutLE(out + 2, message.sender);
  PutLE(out + 6, message.sequence);
  PutLE(out + 10, message.waypoint);
  for (int i = 0; i < 3; ++i) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &message.position[i], sizeof bits);
    PutLE(out + 12 + 4 * i, bits);
  }
  return kMessageBytes;
}

bool DecodeMessage(const std::uint8_t* in, std::size_t size, Message* message) {
  if (size != kMessageBytes) return false;
  if (in[0] != static_cast<std::uint8_t>(MessageKind::kPosition) &&
      in[0] != static_cast<std::uint8_t>(MessageKind::kDissolve) &&
      in[0] != static_cast<std::uint8_t>(MessageKind::kAlive)) {
    return false;
  }
  Message m;
  m.kind = static_cast<MessageKind>(in[0]);
  m.flags = in[1];
  m.sender = GetLE<std::uint32_t>(in + 2);
  m.sequence = GetLE<std::uint32_t>(in + 6);
  m.waypoint = GetLE<std::uint16_t>(in + 10);
  for (int i = 0; i < 3; ++i) {
    const auto bits = GetLE<std::uint32_t>(in + 12 + 4 * i);
    std::memcpy(&m.position[i], &bits, sizeof bits);
  }
  *message = m;
  return true;
}

namespace detail {

TRIFLOCK_ONCE
InboxNews ReadInbox(const ControllerParams& params, ControllerState* state, const ControllerInput& input) {
  InboxNews news;
  for (std::int32_t i = 0; i < input.inbox_count; ++i) {
    const Message& m = input.inbox[i];
    if (state->root || static_cast<std::int32_t>(m.sender) != state->leader) continue;
    state->last_heard_s = input.time_s;
    state->heard = true;
    state->leader_is_root = (m.flags & kFlagRoot) != 0;
    if (m.waypoint < params.waypoint_count) state->waypoint = m.waypoint;  // relayed mission progress
    // every position the leader sends is a place it flew through, or commanded free: its trail
    if (params.workspace) {
      TrailRecord(&params.workspace->trail, {m.position[0], m.position[1], m.position[2]});
    }
    bool take = false;  // the leader's position
    if (m.kind == MessageKind::kDissolve) {
      // the dissolve carries where the leader holds: the slot is kept relative to it
      if (!state->dissolved) take = news.dissolve = true;
    } else if ((m.kind == MessageKind::kPosition || (params.workspace && m.kind == MessageKind::kAlive)) &&
               !state->dissolved) {
      // with planning memory a heartbeat's position (where the leader flies
      // while it avoids) moves the slot too: the trail keeps the way there
      // (docs/algorithm.md §12)
      if (!state->has_leader_position || m.sequence > state->leader_sequence) {
        state->leader_sequence = m.sequence;
        take = news.goal_changed = true;
      }
    }
    if (take) {
      state->leader_position = {m.position[0], m.position[1], m.position[2]};
      state->has_leader_position = true;
    }
  }
  return news;
}

}  // namespace detail

}  // namespace triflock::core
