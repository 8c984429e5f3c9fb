// Controller traces (docs/onboard.md, "Trace and replay"): what `triflock run
// --trace FILE` records of every controller tick, and the replayer that runs
// the same ticks again on the host or on the target and stops at the first
// field that differs. Freestanding like the core (no heap, no exceptions, no
// I/O): the replayer reads through a caller's callback and carves its memory
// from a caller's arena.
//
// Format version 6 (version 1 held the reals as binary64, now binary32, the
// core's core::Real; version 2 had the planning map's breadth-first queue,
// now its A* buckets; version 3 had no goal cell in the map's header, version
// 4 not the cell and directions seen free, version 5 not the next cell's
// centre), every number little-endian,
// every record field by field (trace/fields.hpp):
//   header  "TFTRACE1", u32 version, u32 UAV count, u32 map words a UAV (0: memoryless)
//   per UAV params, u8 + waypoints, u8 + links, u8 + team slots, initial state
//   per tick u8 1, u32 uav, u8 flags (bit 0: its map was handed over before this tick),
//            input, inbox messages, beacons, output,
//            u8 + state after (0: as this UAV's last record), [u8 + workspace after, likewise]
//   end      u8 2, u64 ticks
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "triflock/trace/fields.hpp"

namespace triflock::trace {

inline constexpr char kMagic[8] = {'T', 'F', 'T', 'R', 'A', 'C', 'E', '1'};
inline constexpr std::uint32_t kVersion = 6;
inline constexpr std::uint8_t kTagTick = 1;
inline constexpr std::uint8_t kTagEnd = 2;
inline constexpr std::uint8_t kFlagMapHandedOver = 1;

template <class T, bool = std::is_enum_v<T>>
struct WireOf {
  using type = T;
};
template <class T>
struct WireOf<T, true> {
  using type = std::underlying_type_t<T>;
};
template <class T>
using Wire = typename WireOf<T>::type;  // an enum travels as its underlying integer

// Encodes one field little-endian into out (sizeof its wire type bytes).
template <class T>
std::size_t EncodeField(const T& value, std::uint8_t* out) {
  using W = Wire<T>;
  W w = static_cast<W>(value);
  std::uint64_t bits = 0;
  if constexpr (std::is_same_v<W, bool>) {
    bits = w ? 1u : 0u;
  } else {
    std::memcpy(&bits, &w, sizeof(W));  // (the host and the target are little-endian: LE below regardless)
  }
  for (std::size_t i = 0; i < sizeof(W); ++i) out[i] = static_cast<std::uint8_t>(bits >> (8 * i));
  return sizeof(W);
}
template <class T>
T DecodeField(const std::uint8_t* in) {
  using W = Wire<T>;
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < sizeof(W); ++i) bits |= std::uint64_t{in[i]} << (8 * i);
  if constexpr (std::is_same_v<W, bool>) {
    return static_cast<T>(bits != 0);
  } else {
    W w;
    std::memcpy(&w, &bits, sizeof(W));
    return static_cast<T>(w);
  }
}

// Visitors over a record held in memory.
struct Sizer {  // counts a record's bytes
  std::size_t bytes = 0;
  template <class T>
  void operator()(const char*, T&) {
    bytes += sizeof(Wire<T>);
  }
};
struct Encoder {  // writes a record into out (capacity checked by a Sizer first)
  std::uint8_t* out;
  std::size_t at = 0;
  template <class T>
  void operator()(const char*, T& value) {
    at += EncodeField(value, out + at);
  }
};
struct Decoder {  // reads a record into the struct
  const std::uint8_t* in;
  std::size_t at = 0;
  template <class T>
  void operator()(const char*, T& value) {
    value = DecodeField<T>(in + at);
    at += sizeof(Wire<T>);
  }
};
struct Comparer {  // compares the struct with a record, bit for bit: the first field that differs
  const std::uint8_t* in;
  std::size_t at = 0;
  const char* mismatch = nullptr;
  template <class T>
  void operator()(const char* name, T& value) {
    std::uint8_t mine[8];
    const std::size_t n = EncodeField(value, mine);
    if (!mismatch && std::memcmp(mine, in + at, n) != 0) mismatch = name;
    at += n;
  }
};

template <class F>
std::size_t SizeOf(F visit) {
  Sizer s;
  visit(s);
  return s.bytes;
}

// Where a replay reads its trace: read(context, buffer, n) fills up to n
// bytes and returns how many (0: the end, or an error).
struct Source {
  std::size_t (*read)(void* context, std::uint8_t* buffer, std::size_t n) = nullptr;
  void* context = nullptr;
};

// Called round each replayed ControllerStep (the target measures it; either may be null).
struct ReplayHooks {
  void (*before)(void* context) = nullptr;
  void (*after)(void* context, std::uint32_t uav, bool decided) = nullptr;
  void* context = nullptr;
};

enum class ReplayStatus : std::uint8_t {
  kIdentical = 0,  // every tick gave the recorded outputs and state
  kMismatch = 1,   // `field` of UAV `uav` differed after tick `tick`
  kBadTrace = 2,   // not a trace of this version, or cut short (`field` says what)
  kNoMemory = 3,   // the arena is too small for this trace's UAVs and maps
};

struct ReplayResult {
  ReplayStatus status = ReplayStatus::kBadTrace;
  std::uint32_t uav = 0;        // the UAV of the mismatch
  std::uint64_t tick = 0;       // the tick of the mismatch (0 = the trace's first), or ticks replayed
  std::uint64_t decision = 0;   // ... and that UAV's decisions (ticks that decided) before it
  std::uint64_t decisions = 0;  // decisions replayed in all
  std::uint32_t uavs = 0;
  std::uint32_t maps = 0;       // planning maps handed over
  const char* field = nullptr;  // the field that differed (or what was wrong with the trace)
};

// Replays a trace: every UAV's controller from its recorded parameters and
// initial state, each tick with its recorded input, its outputs and state
// after compared with the trace's. `arena`: the memory the UAVs' parameters,
// states, workspaces and maps are carved from.
ReplayResult Replay(const Source& source, std::uint8_t* arena, std::size_t arena_bytes, const ReplayHooks& hooks);

}  // namespace triflock::trace
