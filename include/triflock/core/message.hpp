// One-way leader-to-follower radio messages and their wire format.
//
// A message is at most kMaxMessageBytes (it must fit one Crazyflie radio
// packet of 30 bytes payload). Encoding is little-endian and fixed-size.
#pragma once

#include <cstddef>
#include <cstdint>

#include "triflock/core/types.hpp"

namespace triflock::core {

enum class MessageKind : std::uint8_t {
  kPosition = 1,  // the sender's new lattice coordinate (its followers' reference)
  kDissolve = 2,  // the team goal is reached: the formation dissolves (position = where it holds)
  kAlive = 3,     // heartbeat while the sender sends nothing else (no position information)
};

// Message flags.
inline constexpr std::uint8_t kFlagRoot = 1;  // the sender leads the whole team

struct Message {
  // (in memory the fields are ordered for no padding: 24 bytes, the wire
  // form's size; EncodeMessage gives the wire order)
  MessageKind kind = MessageKind::kPosition;
  std::uint8_t flags = 0;      // kFlag* bits
  std::uint16_t waypoint = 0;  // index of the team's current waypoint, relayed down the tree
  std::uint32_t sender = 0;    // UAV id of the sender
  std::uint32_t sequence = 0;  // per-sender counter, to ignore stale or repeated messages
  float position[3] = {0, 0, 0};  // m, world frame
};
static_assert(sizeof(Message) == 24, "a message holds no padding");

inline constexpr std::size_t kMaxMessageBytes = 30;
inline constexpr std::size_t kMessageBytes = 1 + 1 + 4 + 4 + 2 + 3 * 4;  // kind, flags, sender, sequence, waypoint, xyz
static_assert(kMessageBytes <= kMaxMessageBytes, "a message must fit a Crazyflie radio packet");

// Writes the wire form of `message` into out[0..kMessageBytes). Returns kMessageBytes.
std::size_t EncodeMessage(const Message& message, std::uint8_t* out);
// Reads a message from in[0..size). Returns false (and leaves *message alone)
// when the bytes are not a valid message.
bool DecodeMessage(const std::uint8_t* in, std::size_t size, Message* message);

}  // namespace triflock::core
