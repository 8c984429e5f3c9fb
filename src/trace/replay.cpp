// The trace replayer (docs/onboard.md, "Trace and replay"): freestanding, so
// the same code replays on the host (tests/trace) and on the STM32F405 under
// qemu (ports/stm32f405/replay.cpp).
#include <new>

#include "triflock/trace/trace.hpp"

namespace triflock::trace {

namespace {

// Buffered reads from the caller's source.
class Reader {
 public:
  explicit Reader(const Source& source) : source_(source) {}
  bool Read(std::uint8_t* out, std::size_t n) {
    while (n > 0) {
      if (at_ == end_) {
        end_ = source_.read(source_.context, buffer_, sizeof buffer_);
        at_ = 0;
        if (end_ == 0) return false;
      }
      const std::size_t take = end_ - at_ < n ? end_ - at_ : n;
      std::memcpy(out, buffer_ + at_, take);
      at_ += take;
      out += take;
      n -= take;
    }
    return true;
  }
  template <class T>
  bool Value(T* value) {
    std::uint8_t bytes[8];
    if (!Read(bytes, sizeof(Wire<T>))) return false;
    *value = DecodeField<T>(bytes);
    return true;
  }

 private:
  const Source& source_;
  std::uint8_t buffer_[512];
  std::size_t at_ = 0;
  std::size_t end_ = 0;
};

// Bump allocation from the caller's arena.
class Arena {
 public:
  Arena(std::uint8_t* base, std::size_t bytes) : base_(base), bytes_(bytes) {}
  template <class T>
  T* Take(std::size_t count) {
    const std::size_t align = alignof(T);
    std::size_t at = (used_ + align - 1) / align * align;
    if (count > (bytes_ - (at < bytes_ ? at : bytes_)) / sizeof(T)) return nullptr;
    T* p = reinterpret_cast<T*>(base_ + at);
    for (std::size_t i = 0; i < count; ++i) new (p + i) T{};
    used_ = at + count * sizeof(T);
    return p;
  }
  std::size_t Mark() const { return used_; }
  void Reset(std::size_t mark) { used_ = mark; }  // gives back what was taken after Mark

 private:
  std::uint8_t* base_;
  std::size_t bytes_;
  std::size_t used_ = 0;
};

// One record read whole into `scratch`, decoded into `value`.
template <class T, class F>
bool ReadRecord(Reader& in, std::uint8_t* scratch, std::size_t capacity, T& value, F visit) {
  const std::size_t n = SizeOf([&](Sizer& s) { visit(s, value); });
  if (n > capacity || !in.Read(scratch, n)) return false;
  Decoder d{scratch};
  visit(d, value);
  return true;
}

struct Uav {
  core::ControllerParams params;
  core::ControllerState state;
  core::ControllerWorkspace* workspace = nullptr;
  core::PlanMap* plan = nullptr;
  std::uint64_t decisions = 0;
};

constexpr std::size_t kScratch = 2048;  // the largest record (a workspace with its map: ~600 bytes)
constexpr std::int32_t kMaxInbox = 64;

ReplayResult NoMemory() {
  ReplayResult r;
  r.status = ReplayStatus::kNoMemory;
  return r;
}

ReplayResult Bad(const char* what) {
  ReplayResult r;
  r.status = ReplayStatus::kBadTrace;
  r.field = what;
  return r;
}


// Encoded, field by field, the same: two records of one struct.
template <class T, class F>
bool SameRecord(T& a, T& b, F visit) {
  std::uint8_t ea[64], eb[64];
  if (SizeOf([&](Sizer& sz) { visit(sz, a); }) > sizeof ea) return false;
  Encoder x{ea};
  visit(x, a);
  Encoder y{eb};
  visit(y, b);
  return x.at == y.at && std::memcmp(ea, eb, x.at) == 0;
}

// One array a UAV's parameters point to: a presence byte, then `count`
// records; *out is the array, or null when the trace has none. An array equal
// to the previous UAV's (`previous`, `previous_count`: every UAV of a team
// holds the team's links and slots) is that one, so a 63-UAV team needs one copy.
enum class ArrayRead : std::uint8_t { kOk, kBad, kNoMemory };
template <class T, class F>
ArrayRead ReadArray(Reader& in, Arena& arena, std::uint8_t* scratch, std::int32_t count, F visit, const T** out,
                    const T* previous, std::int32_t previous_count) {
  *out = nullptr;
  std::uint8_t present = 0;
  if (!in.Value(&present) || (present && count < 0)) return ArrayRead::kBad;
  if (!present) return ArrayRead::kOk;
  const std::size_t mark = arena.Mark();
  T* items = arena.Take<T>(static_cast<std::size_t>(count));
  if (!items) return ArrayRead::kNoMemory;
  for (std::int32_t k = 0; k < count; ++k) {
    if (!ReadRecord(in, scratch, kScratch, items[k], visit)) return ArrayRead::kBad;
  }
  bool same = previous != nullptr && previous_count == count;
  for (std::int32_t k = 0; same && k < count; ++k) same = SameRecord(items[k], const_cast<T&>(previous[k]), visit);
  if (same) {
    arena.Reset(mark);
    *out = previous;
  } else {
    *out = items;
  }
  return ArrayRead::kOk;
}

}  // namespace

ReplayResult Replay(const Source& source, std::uint8_t* arena_base, std::size_t arena_bytes, const ReplayHooks& hooks) {
  Reader in(source);
  Arena arena(arena_base, arena_bytes);
  ReplayResult result;
  std::uint8_t magic[8];
  std::uint32_t version = 0, count = 0, map_words = 0;
  if (!in.Read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0) return Bad("magic");
  if (!in.Value(&version) || version != kVersion) return Bad("version");
  if (!in.Value(&count) || !in.Value(&map_words) || count == 0) return Bad("header");
  result.uavs = count;
  std::uint8_t* scratch = arena.Take<std::uint8_t>(kScratch);
  Uav* uavs = arena.Take<Uav>(count);
  core::Message* inbox = arena.Take<core::Message>(kMaxInbox);
  core::Beacon* beacons = arena.Take<core::Beacon>(core::kMaxBeacons);
  if (!scratch || !uavs || !inbox || !beacons) return NoMemory();
  core::ControllerWorkspace probe_ws;
  core::PlanMap probe_map;
  probe_ws.map.plan = &probe_map;
  const std::size_t state_bytes = SizeOf([](Sizer& s) {
    core::ControllerState st;
    VisitState(s, st);
  });
  const std::size_t workspace_bytes = SizeOf([&](Sizer& s) { VisitWorkspace(s, probe_ws); });
  const auto visit_params = [](auto& v, core::ControllerParams& p) { VisitParams(v, p); };
  const auto visit_state = [](auto& v, core::ControllerState& s) { VisitState(v, s); };
  const auto visit_vec3 = [](auto& v, core::Vec3& p) { VisitVec3(v, "vec3", p); };
  const auto visit_link = [](auto& v, core::FormationLink& l) { VisitLink(v, l); };

  for (std::uint32_t i = 0; i < count; ++i) {
    Uav& u = uavs[i];
    if (!ReadRecord(in, scratch, kScratch, u.params, visit_params)) return Bad("params");
    // the arrays the parameters point to: waypoints, links, team slots
    const core::Vec3* waypoints = nullptr;
    const core::FormationLink* links = nullptr;
    const core::Vec3* slots = nullptr;
    const core::ControllerParams* before = i > 0 ? &uavs[i - 1].params : nullptr;
    const ArrayRead reads[3] = {
        ReadArray(in, arena, scratch, u.params.waypoint_count, visit_vec3, &waypoints,
                  before ? before->waypoints : nullptr, before ? before->waypoint_count : 0),
        ReadArray(in, arena, scratch, u.params.count, visit_link, &links, before ? before->links : nullptr,
                  before ? before->count : 0),
        ReadArray(in, arena, scratch, u.params.count, visit_vec3, &slots, before ? before->team_slots : nullptr,
                  before ? before->count : 0),
    };
    constexpr const char* kArrays[3] = {"waypoints", "links", "team_slots"};
    for (int k = 0; k < 3; ++k) {
      if (reads[k] == ArrayRead::kNoMemory) return NoMemory();
      if (reads[k] == ArrayRead::kBad) return Bad(kArrays[k]);
    }
    u.params.waypoints = waypoints;
    u.params.links = links;
    u.params.team_slots = slots;
    if (!ReadRecord(in, scratch, kScratch, u.state, visit_state)) return Bad("initial state");
    if (map_words > 0) {
      u.workspace = arena.Take<core::ControllerWorkspace>(1);
      if (!u.workspace) return NoMemory();
    }
    u.params.workspace = u.workspace;
  }

  const std::size_t output_bytes = SizeOf([](Sizer& s) {
    core::ControllerOutput o;
    VisitOutput(s, o);
  });
  // a state or workspace after "as this UAV's last record" is the one it had
  // before its tick (every earlier tick was identical): encoded here first
  std::uint8_t* last_state = arena.Take<std::uint8_t>(state_bytes);
  std::uint8_t* last_workspace = arena.Take<std::uint8_t>(workspace_bytes);
  std::uint8_t* record = arena.Take<std::uint8_t>(workspace_bytes > state_bytes ? workspace_bytes : state_bytes);
  if (!last_state || !last_workspace || !record) return NoMemory();
  const auto visit_input = [](auto& v, core::ControllerInput& x) { VisitInput(v, x); };
  const auto visit_message = [](auto& v, core::Message& m) { VisitMessage(v, m); };
  const auto visit_beacon = [](auto& v, core::Beacon& b) { VisitBeacon(v, b); };

  std::uint64_t tick = 0;
  for (;; ++tick) {
    std::uint8_t tag = 0;
    if (!in.Value(&tag)) return Bad("end of trace");
    if (tag == kTagEnd) {
      std::uint64_t ticks = 0;
      if (!in.Value(&ticks) || ticks != tick) return Bad("tick count");
      result.status = ReplayStatus::kIdentical;
      result.tick = tick;
      return result;
    }
    if (tag != kTagTick) return Bad("tag");
    std::uint32_t id = 0;
    std::uint8_t flags = 0;
    if (!in.Value(&id) || id >= count || !in.Value(&flags)) return Bad("tick");
    Uav& u = uavs[id];
    {
      Encoder es{last_state};
      VisitState(es, u.state);
      if (u.workspace) {
        Encoder ew{last_workspace};
        VisitWorkspace(ew, *u.workspace);
      }
    }
    if (flags & kFlagMapHandedOver) {  // as the simulator does on the controller's first need
      if (!u.workspace || u.plan) return Bad("map hand-over");
      u.plan = arena.Take<core::PlanMap>(1);
      // zeroed, and 4-byte aligned (PlanMap::words): taken as 32-bit words
      auto* pairs = arena.Take<std::uint32_t>((std::size_t{map_words} + 1u) / 2u);
      auto* words = reinterpret_cast<std::uint16_t*>(pairs);
      if (!u.plan || !words) return NoMemory();
      u.plan->words = words;
      u.plan->word_count = map_words;
      u.workspace->map.plan = u.plan;
      ++result.maps;
    }
    core::ControllerInput input;
    if (!ReadRecord(in, scratch, kScratch, input, visit_input)) return Bad("input");
    if (input.inbox_count < 0 || input.inbox_count > kMaxInbox) return Bad("inbox");
    if (input.beacon_count < 0 || input.beacon_count > core::kMaxBeacons) return Bad("beacons");
    for (std::int32_t k = 0; k < input.inbox_count; ++k) {
      if (!ReadRecord(in, scratch, kScratch, inbox[k], visit_message)) return Bad("inbox");
    }
    for (std::int32_t k = 0; k < input.beacon_count; ++k) {
      if (!ReadRecord(in, scratch, kScratch, beacons[k], visit_beacon)) return Bad("beacons");
    }
    input.inbox = input.inbox_count > 0 ? inbox : nullptr;
    input.beacons = input.beacon_count > 0 ? beacons : nullptr;

    core::ControllerOutput output;
    if (hooks.before) hooks.before(hooks.context);
    core::ControllerStep(u.params, &u.state, input, &output);
    if (hooks.after) hooks.after(hooks.context, id, output.decided);

    const auto mismatch = [&](const char* field) {
      result.status = ReplayStatus::kMismatch;
      result.uav = id;
      result.tick = tick;
      result.decision = u.decisions;
      result.field = field;
      return result;
    };
    if (!in.Read(scratch, output_bytes)) return Bad("output");
    Comparer co{scratch};
    VisitOutput(co, output);
    if (co.mismatch) return mismatch(co.mismatch);
    std::uint8_t present = 0;
    if (!in.Value(&present)) return Bad("state");
    if (present && !in.Read(record, state_bytes)) return Bad("state");
    Comparer cs{present ? record : last_state};
    VisitState(cs, u.state);
    if (cs.mismatch) return mismatch(cs.mismatch);
    if (u.workspace) {
      if (!in.Value(&present)) return Bad("workspace");
      // (the map's header is there once the map is: the record's size follows it)
      const std::size_t n = u.plan ? workspace_bytes : SizeOf([&](Sizer& s) { VisitWorkspace(s, *u.workspace); });
      if (present && !in.Read(record, n)) return Bad("workspace");
      Comparer cw{present ? record : last_workspace};
      VisitWorkspace(cw, *u.workspace);
      if (cw.mismatch) return mismatch(cw.mismatch);
    }
    if (output.decided) {
      ++u.decisions;
      ++result.decisions;
    }
  }
}

}  // namespace triflock::trace
