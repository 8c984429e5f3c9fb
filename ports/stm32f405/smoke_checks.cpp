#include "smoke_checks.hpp"

#include <cmath>
#include <cstring>

#include "triflock/core/controller.hpp"
#include "triflock/core/formation.hpp"
#include "triflock/core/message.hpp"
#include "triflock/core/rules.hpp"

namespace triflock::port {
namespace {

using core::Mode;
using core::Vec3;

constexpr core::Real kDt = 0.02f;               // s, the simulator's default tick
constexpr std::int32_t kFreeTicks = 250;   // 5 s of free space
constexpr std::int32_t kObstacleTicks = 100;  // the front reading stays 2 s
constexpr std::int32_t kTotalTicks = 900;
constexpr core::Real kFrontReading = 0.3f;      // m, below the block distance (0.39 m)

bool IsAvoid(Mode m) { return m == Mode::kAvoidEasy || m == Mode::kAvoidMedium || m == Mode::kAvoidHard; }

std::int32_t Mm(core::Real metres) { return static_cast<std::int32_t>(metres * 1000.0f + (metres < 0 ? -0.5f : 0.5f)); }

void Mix(std::uint32_t* h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) *h = (*h ^ p[i]) * 16777619u;
}

void MixOutput(std::uint32_t* h, const core::ControllerOutput& o) {
  Mix(h, &o.target.x, sizeof(core::Real));
  Mix(h, &o.target.y, sizeof(core::Real));
  Mix(h, &o.target.z, sizeof(core::Real));
  const unsigned char bytes[2] = {static_cast<unsigned char>(o.mode), static_cast<unsigned char>(o.send)};
  Mix(h, bytes, sizeof bytes);
}

// The simulator's kinematics (src/sim/simulation.cpp): straight at the target at most speed * dt
// a tick, landing exactly on it.
Vec3 Fly(Vec3 at, const core::ControllerOutput& o) {
  const Vec3 e = o.target - at;
  const core::Real dist = std::sqrt(core::Dot(e, e));
  const core::Real reach = o.speed_mps * kDt;
  if (dist <= reach + 1e-6f) return o.target;
  return at + (reach / dist) * e;
}

core::Real Dist(Vec3 a, Vec3 b) {
  const Vec3 d = a - b;
  return core::Abs(d.x) + core::Abs(d.y) + core::Abs(d.z);  // Manhattan: lattice moves
}

}  // namespace

SmokeResult RunSmoke() {
  SmokeResult r;
  r.digest = 2166136261u;
  auto fail = [&r](const char* what, std::int32_t tick) {
    if (r.failed == nullptr) {
      r.failed = what;
      r.failed_tick = tick;
    }
  };

  // the parameters every UAV shares, from the scenario's values, as src/sim/world.cpp derives them
  const core::ScenarioValues values;  // the scenario defaults: d 0.1 m, S_d 0.5 m, 0.5 m/s, I_d 1 m, 30 deg
  const core::ControllerParams base = core::DeriveControllerParams(values);
  const double half_angle = values.half_angle_deg * core::kPiD / 180.0;

  // a team of two: the lattice plan, its slots, the team goal 6 m ahead
  constexpr std::int32_t kCount = 2;
  core::FormationLink links[kCount];
  core::LatticeFormation(kCount, links);
  core::Vec3d slots_d[kCount];  // (set-up in double, rounded once)
  Vec3 slots[kCount];
  std::int32_t scratch[kCount];
  if (!core::IsFormationTree(kCount, links, scratch)) fail("the lattice plan of two is a tree", -1);
  core::SlotPositions(kCount, links, values.spacing_m, half_angle, slots_d, scratch);
  for (std::int32_t i = 0; i < kCount; ++i) slots[i] = core::ToCore(slots_d[i]);
  const Vec3 start{0.0f, 0.0f, 1.2f};
  const Vec3 goal{6.0f, 0.0f, 1.2f};
  const Vec3 waypoints[1] = {goal};
  Vec3 starts[kCount] = {start, start + slots[1]};  // the follower starts on its slot
  const core::Vec3d starts_d[kCount] = {core::ToWorld(starts[0]), core::ToWorld(starts[1])};
  const double layer_m = core::LayerHeight(values);

  core::ControllerParams params[kCount];
  for (std::int32_t i = 0; i < kCount; ++i) {
    core::ControllerParams& p = params[i];
    p = base;
    p.id = i;
    p.leader = links[i].leader;
    p.slot_offset = p.leader < 0 ? Vec3{} : core::ToCore(core::SlotOffset(links[i].side, values.spacing_m, half_angle));
    p.layer_offset_m = static_cast<core::Real>(static_cast<double>(core::PlanLayer(values, slots[i].y)) * layer_m);
    p.relays = i == 0;  // UAV 0 leads UAV 1
    p.waypoints = waypoints;
    p.waypoint_count = 1;
    p.links = links;
    p.team_slots = slots;
    p.count = kCount;
    p.team_first = 0;
    p.depart_time_s =
        i == 0 ? static_cast<core::Real>(core::TeamDepartTime(values, core::ToWorld(start), slots_d, starts_d, kCount)) : 0.0f;
  }
  // followers on their slots: the leader waits only the fixed 2 s of assembly (docs/algorithm.md §5)
  const core::Real depart_s = params[0].depart_time_s;
  if (depart_s != 2.0) fail("a follower on its slot: the leader departs after the 2 s of assembly", -1);
  if (params[1].slot_offset.x >= 0.0) fail("the follower's slot is behind its leader", -1);

  core::ControllerState state[kCount];
  Vec3 position[kCount];
  for (std::int32_t i = 0; i < kCount; ++i) {
    core::ControllerInit(params[i], starts[i], &state[i]);
    position[i] = starts[i];
  }

  core::Message radio[1];  // the leader's message of the last tick, delivered this tick
  std::int32_t radio_count = 0;
  core::Message last_position_message;
  bool has_position_message = false;
  core::Real last_goal_distance = Dist(start, goal);
  r.leader_x_start_mm = Mm(start.x);
  r.follower_x_start_mm = Mm(starts[1].x);
  std::int32_t obstacle_end = -1;

  for (std::int32_t tick = 0; tick < kTotalTicks; ++tick) {
    const core::Real now = static_cast<core::Real>(tick) * kDt;
    // the obstacle: a front reading from the first lattice point the leader stands on after the
    // free stretch, for kObstacleTicks (a wall 0.3 m ahead of where it stopped)
    if (r.obstacle_tick < 0 && tick >= kFreeTicks && position[0] == state[0].target) {
      r.obstacle_tick = tick;
      obstacle_end = tick + kObstacleTicks;
      r.leader_x_obstacle_mm = Mm(position[0].x);
    }
    const bool obstacle = r.obstacle_tick >= 0 && tick < obstacle_end;

    core::ControllerInput in[kCount];
    core::ControllerOutput out[kCount];
    for (std::int32_t i = 0; i < kCount; ++i) {
      in[i].time_s = now;
      in[i].position = position[i];
    }
    if (obstacle) in[0].sensors.range_m[static_cast<int>(core::Dir::kFront)] = kFrontReading;
    in[1].inbox = radio_count > 0 ? radio : nullptr;
    in[1].inbox_count = radio_count;
    r.follower_heard += radio_count;
    for (std::int32_t i = 0; i < kCount; ++i) core::ControllerStep(params[i], &state[i], in[i], &out[i]);
    for (std::int32_t i = 0; i < kCount; ++i) MixOutput(&r.digest, out[i]);

    const core::ControllerOutput& lead = out[0];
    const bool position_sent = lead.send && lead.message.kind == core::MessageKind::kPosition;
    if (position_sent) {
      last_position_message = lead.message;
      has_position_message = true;
    }
    if (out[1].send) fail("a follower with no followers sends nothing", tick);
    if (lead.leader != -1) fail("UAV 0 leads the team", tick);
    if (out[1].leader != 0) fail("UAV 1 follows UAV 0", tick);

    if (tick == 0 && !position_sent) fail("the leader announces its position at the first tick", tick);
    if (r.obstacle_tick < 0) {
      // free space: wait for the departure, then cruise straight for the goal, announcing every
      // new coordinate
      if (now < depart_s) {
        if (lead.mode != Mode::kWait || !(lead.target == start)) fail("the leader hovers at its start until it departs", tick);
      } else if (lead.mode != Mode::kCruise) {
        fail("the leader cruises in free space", tick);
      }
      const core::Real d = Dist(lead.target, goal);
      if (d > last_goal_distance + 1e-6f) fail("in free space the leader's target never moves away from the goal", tick);
      last_goal_distance = d;
      if (position_sent) ++r.positions_free;
      if (IsAvoid(out[1].mode)) fail("the follower avoids nothing in free space", tick);
    } else if (obstacle) {
      if (IsAvoid(lead.mode) && r.avoid_tick < 0) r.avoid_tick = tick;
      if (tick == r.obstacle_tick + 5 && r.avoid_tick < 0) fail("the leader's mode is an avoid mode once the front reading appears", tick);
      // the wall is 0.3 m ahead of where the reading appeared: never command a move towards it
      if (Mm(lead.target.x) > r.leader_x_obstacle_mm) fail("the leader never moves towards the front obstacle", tick);
    } else {
      if (lead.mode == Mode::kCruise && r.cruise_again_tick < 0) r.cruise_again_tick = tick;
      if (position_sent) ++r.positions_after;
    }
    if (IsAvoid(lead.mode) && position_sent) {
      ++r.positions_avoiding;
      fail("the leader sends no position message while avoiding", tick);
    }

    // fly, and deliver the leader's message next tick
    for (std::int32_t i = 0; i < kCount; ++i) position[i] = Fly(position[i], out[i]);
    radio_count = 0;
    if (lead.send) {
      radio[0] = lead.message;
      radio_count = 1;
    }
    ++r.ticks;
  }
  r.leader_x_end_mm = Mm(state[0].target.x);
  r.follower_x_end_mm = Mm(state[1].target.x);

  // the whole flight
  if (r.leader_x_obstacle_mm - r.leader_x_start_mm < 1000) fail("in free space the leader gains at least 1 m towards the goal", -1);
  if (r.positions_free < 10) fail("in free space the leader sends a position message for each new coordinate", -1);
  if (r.follower_x_end_mm - r.follower_x_start_mm < 1000) fail("the follower follows its leader forward", -1);
  if (r.follower_heard < r.positions_free) fail("the follower hears the leader's messages", -1);
  if (r.obstacle_tick < 0) fail("the front reading appeared", -1);
  if (r.avoid_tick < 0) fail("the leader avoids the front reading", -1);
  if (r.cruise_again_tick < 0) fail("the leader cruises again once the reading is gone", -1);
  if (r.positions_after == 0) fail("the leader sends position messages again once the reading is gone", -1);
  if (r.leader_x_end_mm < r.leader_x_obstacle_mm + 500) fail("the leader gets on past the obstacle towards the goal", -1);
  if (state[0].nan_readings != 0 || state[1].nan_readings != 0) fail("no reading counted as a fault", -1);

  // the wire form of a position message: fixed size, little-endian, round trip
  if (!has_position_message) {
    fail("a position message to encode", -1);
  } else {
    std::uint8_t bytes[core::kMaxMessageBytes] = {};
    if (core::EncodeMessage(last_position_message, bytes) != core::kMessageBytes) fail("a message encodes to kMessageBytes", -1);
    if (bytes[0] != static_cast<std::uint8_t>(core::MessageKind::kPosition) || bytes[2] != 0 || bytes[6] == 0) {
      fail("the wire form: kind first, then the sender and the sequence little-endian", -1);
    }
    core::Message back;
    if (!core::DecodeMessage(bytes, core::kMessageBytes, &back) || back.sequence != last_position_message.sequence ||
        std::memcmp(back.position, last_position_message.position, sizeof back.position) != 0) {
      fail("a message decodes to what was encoded", -1);
    }
  }
  return r;
}

}  // namespace triflock::port
