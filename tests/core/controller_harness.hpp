// A small harness around core::ControllerStep for black-box tests: a UAV that
// is always exactly at its commanded coordinate (so every tick is a decision),
// with hand-made sensor readings and inbox.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "triflock/core/controller.hpp"

namespace triflock::core::testing {

// Readings with the given directions active at `distance_m` (others nothing).
inline SensorReadings Readings(std::initializer_list<Dir> active, Real distance_m = 0.3) {
  SensorReadings s;
  for (Dir d : active) s.range_m[static_cast<int>(d)] = distance_m;
  return s;
}

// The single axis direction of a lattice move from `from` to `to`, or nullopt
// for a hover. A move along more than one axis fails the test.
inline std::optional<Dir> MoveDir(Vec3 from, Vec3 to) {
  const Vec3 d = to - from;
  int axes = 0;
  std::optional<Dir> dir;
  for (int a = 0; a < 3; ++a) {
    if (d[a] != 0.0) {
      ++axes;
      dir = DirOf(a, d[a] > 0.0);
    }
  }
  EXPECT_LE(axes, 1) << "a lattice move changes one axis at a time";
  return dir;
}

inline const char* DirName(std::optional<Dir> d) { return d ? core::DirName(*d) : "hover"; }

// One UAV's controller, ticked with position = its current target.
class Uav {
 public:
  // The team leader flying to `goals` (the last is the team goal).
  static Uav Leader(Vec3 start, std::vector<Vec3> goals, ControllerParams params = {}) {
    params.leader = -1;
    return Uav(start, std::move(goals), params);
  }
  // A follower of UAV `leader` (no goals of its own: it flies to its slot).
  static Uav Follower(std::int32_t id, std::int32_t leader, Vec3 start, Vec3 slot_offset,
                      ControllerParams params = {}) {
    params.id = id;
    params.leader = leader;
    params.slot_offset = slot_offset;
    return Uav(start, {}, params);
  }

  Uav(const Uav& other) : params_(other.params_), state_(other.state_), goals_(other.goals_) { Bind(); }
  Uav& operator=(const Uav&) = delete;

  // One tick at the current target (a decision), at time `t`.
  ControllerOutput Tick(const SensorReadings& sensors = {}, std::vector<Message> inbox = {}, Real t = 0.0) {
    ControllerInput in;
    in.time_s = t;
    in.position = state_.target;
    in.sensors = sensors;
    in.inbox = inbox.empty() ? nullptr : inbox.data();
    in.inbox_count = static_cast<std::int32_t>(inbox.size());
    last_position_ = in.position;
    ControllerOutput out;
    ControllerStep(params_, &state_, in, &out);
    return out;
  }

  // Direction of the move the last Tick commanded (nullopt: hover).
  std::optional<Dir> LastMove(const ControllerOutput& out) const { return MoveDir(last_position_, out.target); }
  Vec3 last_position() const { return last_position_; }

  ControllerParams& params() { return params_; }
  const ControllerState& state() const { return state_; }
  ControllerState& mutable_state() { return state_; }

 private:
  Uav(Vec3 start, std::vector<Vec3> goals, const ControllerParams& params) : params_(params), goals_(std::move(goals)) {
    Bind();
    ControllerInit(params_, start, &state_);
  }
  void Bind() {
    params_.waypoints = goals_.empty() ? nullptr : goals_.data();
    params_.waypoint_count = static_cast<std::int32_t>(goals_.size());
  }

  ControllerParams params_;
  ControllerState state_;
  std::vector<Vec3> goals_;
  Vec3 last_position_;
};

inline Message PositionMessage(std::uint32_t sender, std::uint32_t sequence, Vec3 at) {
  Message m;
  m.kind = MessageKind::kPosition;
  m.sender = sender;
  m.sequence = sequence;
  m.position[0] = static_cast<float>(at.x);
  m.position[1] = static_cast<float>(at.y);
  m.position[2] = static_cast<float>(at.z);
  return m;
}

}  // namespace triflock::core::testing
