#include "triflock/sim/trace_recorder.hpp"

#include "triflock/sim/world.hpp"
#include "triflock/trace/trace.hpp"

namespace triflock::sim {

namespace {
constexpr std::size_t kFlushBytes = 1 << 16;

template <class F, class T>
std::vector<std::uint8_t> Encode(T& value, F visit) {
  std::vector<std::uint8_t> bytes(trace::SizeOf([&](trace::Sizer& s) { visit(s, value); }));
  trace::Encoder e{bytes.data()};
  visit(e, value);
  return bytes;
}
}  // namespace

void TraceRecorder::Put(const std::uint8_t* bytes, std::size_t n) {
  buffer_.insert(buffer_.end(), bytes, bytes + n);
  if (buffer_.size() >= kFlushBytes) {
    sink_->Write(buffer_.data(), buffer_.size());
    buffer_.clear();
  }
}

template <class T>
void TraceRecorder::Value(T value) {
  std::uint8_t bytes[8];
  Put(bytes, trace::EncodeField(value, bytes));
}

template <class T, class F>
void TraceRecorder::Record(T& value, F visit) {
  const std::vector<std::uint8_t> bytes = Encode(value, visit);
  Put(bytes.data(), bytes.size());
}

void TraceRecorder::Begin(const World& world, const std::vector<core::ControllerState>& states) {
  Put(reinterpret_cast<const std::uint8_t*>(trace::kMagic), sizeof trace::kMagic);
  Value(trace::kVersion);
  Value(static_cast<std::uint32_t>(world.count));
  Value(static_cast<std::uint32_t>(world.def.planner.memory_kib) * 512u);
  const auto vec3 = [](auto& v, core::Vec3& p) { trace::VisitVec3(v, "vec3", p); };
  last_state_.assign(static_cast<std::size_t>(world.count), {});
  last_workspace_.assign(world.def.planner.memory_kib > 0 ? static_cast<std::size_t>(world.count) : 0, {});
  core::ControllerParams params;
  for (std::int32_t i = 0; i < world.count; ++i) {
    world.FillParams(i, &params);
    Record(params, [](auto& v, core::ControllerParams& p) { trace::VisitParams(v, p); });
    Value(params.waypoints != nullptr);
    for (std::int32_t k = 0; params.waypoints && k < params.waypoint_count; ++k) {
      core::Vec3 w = params.waypoints[k];
      Record(w, vec3);
    }
    Value(params.links != nullptr);
    for (std::int32_t k = 0; params.links && k < params.count; ++k) {
      core::FormationLink l = params.links[k];
      Record(l, [](auto& v, core::FormationLink& x) { trace::VisitLink(v, x); });
    }
    Value(params.team_slots != nullptr);
    for (std::int32_t k = 0; params.team_slots && k < params.count; ++k) {
      core::Vec3 s = params.team_slots[k];
      Record(s, vec3);
    }
    core::ControllerState state = states[static_cast<std::size_t>(i)];
    last_state_[static_cast<std::size_t>(i)] =
        Encode(state, [](auto& v, core::ControllerState& s) { trace::VisitState(v, s); });
    Put(last_state_[static_cast<std::size_t>(i)].data(), last_state_[static_cast<std::size_t>(i)].size());
    if (!last_workspace_.empty()) {
      core::ControllerWorkspace fresh;
      last_workspace_[static_cast<std::size_t>(i)] =
          Encode(fresh, [](auto& v, core::ControllerWorkspace& w) { trace::VisitWorkspace(v, w); });
    }
  }
}

void TraceRecorder::Tick(std::int32_t uav, bool handed_over, const core::ControllerInput& input,
                         const core::ControllerOutput& output, const core::ControllerState& state,
                         const core::ControllerWorkspace* workspace) {
  const auto u = static_cast<std::size_t>(uav);
  Value(trace::kTagTick);
  Value(static_cast<std::uint32_t>(uav));
  Value(static_cast<std::uint8_t>(handed_over ? trace::kFlagMapHandedOver : 0));
  core::ControllerInput in = input;
  Record(in, [](auto& v, core::ControllerInput& x) { trace::VisitInput(v, x); });
  for (std::int32_t k = 0; k < input.inbox_count; ++k) {
    core::Message m = input.inbox[k];
    Record(m, [](auto& v, core::Message& x) { trace::VisitMessage(v, x); });
  }
  for (std::int32_t k = 0; k < input.beacon_count; ++k) {
    core::Beacon b = input.beacons[k];
    Record(b, [](auto& v, core::Beacon& x) { trace::VisitBeacon(v, x); });
  }
  core::ControllerOutput out = output;
  Record(out, [](auto& v, core::ControllerOutput& x) { trace::VisitOutput(v, x); });
  core::ControllerState s = state;
  std::vector<std::uint8_t> bytes = Encode(s, [](auto& v, core::ControllerState& x) { trace::VisitState(v, x); });
  const bool state_changed = bytes != last_state_[u];
  Value(state_changed);
  if (state_changed) {
    Put(bytes.data(), bytes.size());
    last_state_[u] = std::move(bytes);
  }
  if (workspace) {
    core::ControllerWorkspace w = *workspace;  // (its map pointer is read, never written)
    bytes = Encode(w, [](auto& v, core::ControllerWorkspace& x) { trace::VisitWorkspace(v, x); });
    const bool changed = bytes != last_workspace_[u];
    Value(changed);
    if (changed) {
      Put(bytes.data(), bytes.size());
      last_workspace_[u] = std::move(bytes);
    }
  }
  ++ticks_;
}

void TraceRecorder::End() {
  Value(trace::kTagEnd);
  Value(ticks_);
  if (!buffer_.empty()) sink_->Write(buffer_.data(), buffer_.size());
  buffer_.clear();
}

}  // namespace triflock::sim
