// The per-UAV controller: ControllerStep composes the planner (planner.cpp),
// EPBHA (epbha.cpp), the follower (follower.cpp) and the messages
// (message.cpp), as a flight controller composes its sub-controllers. Every
// rule is described, with its reasons, in docs/algorithm.md.
#include "triflock/core/controller.hpp"

#include <cmath>

#include "controller_internal.hpp"

namespace triflock::core {

using namespace detail;

namespace {

void SetTarget(const ControllerParams& params, ControllerState* state, const Vec3& at, Dir d) {
  state->origin = at;
  state->target = at + params.step_m * UnitOf(d);
}

Real SpeedFor(const ControllerParams& params, const ControllerState& state) {
  return state.boosting ? params.speed_mps * params.boost : params.speed_mps;
}

// Narrow passage (left and right both see something): fly on this UAV's layer
// (docs/algorithm.md §7).
void UpdateLayer(const ControllerParams& params, ControllerState* state, Phase phase, const Perception& s) {
  state->in_narrow = phase == Phase::kXY && Active(s, Dir::kLeft) && Active(s, Dir::kRight);
  if (params.layer_offset_m != 0.0f && !state->dissolved) {
    if (state->in_narrow) {
      state->layered = true;
      state->narrow_exit = 0;
    } else if (state->layered && ++state->narrow_exit > kNarrowExitSteps) {
      state->layered = false;
    }
  }
}

// The goal is reached: the team leader goes on to its next waypoint or
// dissolves the formation at the last; anyone else holds.
Decision GoalReached(const ControllerParams& params, ControllerState* state, Real now, const Vec3& at) {
  ResetManeuver(state);
  if (LeadsTeam(*state) && !state->dissolved) {
    state->phase = Phase::kXY;  // a new goal starts with the XY search
    state->hold_z = at.z;
    if (state->waypoint + 1 < params.waypoint_count) {
      ++state->waypoint;
      state->best_cost = kHuge;
      state->stall = 0;
      return Hover(Mode::kCruise);
    }
    // the team goal: the formation dissolves (and without a goal of its own
    // the team leader is done, below)
    state->dissolved = true;
    state->next_beacon_s = now;
    if (params.has_individual_goal) return Hover(Mode::kCruise);
  }
  if (state->dissolved) {
    state->goal_reached = true;
    return Hover(Mode::kDone);
  }
  return Hover(Mode::kWait);
}

// Decides what a UAV standing on its lattice coordinate does next.
void Decide(const ControllerParams& params, ControllerState* state, const ControllerInput& input,
            const Perception& s, bool goal_changed, ControllerOutput* out) {
  const Vec3 at = state->target;  // the coordinate reached (the position estimate equals it)
  out->decided = true;

  // the team leader waits while its followers assemble
  if (LeadsTeam(*state) && input.time_s < params.depart_time_s) {
    state->mode = Mode::kWait;
    return;
  }

  Vec3 goal;
  bool is_slot = false;
  const bool has_goal = CurrentGoal(params, *state, &goal, &is_slot);
  if (has_goal && is_slot && state->dissolved && state->goal_reached) {
    state->mode = Mode::kDone;  // holds where it settled (SettleAtSlot: a slot against an obstacle)
    return;
  }
  if (!has_goal) {
    state->mode = state->goal_reached || state->dissolved ? Mode::kDone : Mode::kWait;
    if (state->dissolved) state->goal_reached = true;
    return;
  }

  bool reached = false;
  Plane plane;
  const Phase phase = ChoosePhase(params, state, s, at, goal, goal_changed, is_slot, &reached, &plane);
  UpdateLayer(params, state, phase, s);

  const Mode cls = Classify(plane, s);  // (Plan's, and the message's below)
  Decision decision =
      reached ? GoalReached(params, state, input.time_s, at) : Plan(params, state, plane, s, cls, at, goal, is_slot);
  Boost(params, state, at, goal, is_slot, &decision);
  if (decision.move) {
    SetTarget(params, state, at, decision.dir);
  }
  // inside a narrow passage a follower flies on its layer whatever it avoids
  if (state->layered && state->in_narrow && decision.mode != Mode::kDone) decision.mode = Mode::kLayered;
  state->mode = decision.mode;

  // open-loop messaging: a leader sends its new coordinate unless avoiding (NULL)
  // after the dissolve a relay goes on guiding its followers to its own final
  // slot; they learn of the dissolve once it is there (ControllerStep)
  if (Guides(params, *state) && decision.move && cls == Mode::kCruise &&
      state->maneuver == Maneuver::kNone) {
    MakeMessage(params, state, MessageKind::kPosition, out);
  }
}

// m^2, squared distance from p to the way of a neighbour's beacon (the segment
// from where it was to where it flies)
Real BeaconDistance2(const Vec3& p, const Beacon& b) {
  const Vec3 a = b.position.ToVec3();
  const Vec3 ab = b.target.ToVec3() - a;
  const Vec3 ap = p - a;
  const Real len2 = Dot(ab, ab);
  Real t = len2 > kEps ? Dot(ap, ab) / len2 : 0.0f;
  t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
  const Vec3 d = ap - t * ab;
  return Dot(d, d);
}

// Beacons (docs/algorithm.md §12): a move is blocked when it would end, or pass
// half-way, nearer than params.separation_m to a neighbour's way and nearer
// than this UAV is now (moving away is always allowed).
bool BeaconBlocks(const ControllerParams& params, const ControllerInput& input, const Vec3& from, const Vec3& to) {
  const Real sep2 = params.separation_m * params.separation_m;
  const Vec3 mid = 0.5f * (from + to);
  for (std::int32_t k = 0; k < input.beacon_count; ++k) {
    const Beacon& b = input.beacons[k];
    if (static_cast<std::int32_t>(b.sender) == params.id) continue;
    const Real now = BeaconDistance2(from, b);
    const Real end = BeaconDistance2(to, b);
    const Real half = BeaconDistance2(mid, b);
    if ((end < sep2 && end < now) || (half < sep2 && half < now)) return true;
  }
  return false;
}

// Safety reflexes between lattice points; both fly back to the coordinate
// the move started from, which was free (docs/algorithm.md §2).
// 1. something is closer in the direction of travel than any static
//    obstacle clear at the last decision can be now (it moved in);
// 2. something beside (not behind) is within the clearance: another UAV
//    coming in from a blind spot between the cones.
void InFlightReflex(const ControllerParams& params, ControllerState* state, const ControllerInput& input) {
  const Vec3 delta = state->target - input.position;
  int travel = -1;
  Real along = 0.0f;  // m, left of the move in its direction
  for (int d = 0; d < kDirCount; ++d) {
    const Real toward = delta[AxisOf(static_cast<Dir>(d))] * SignOf(static_cast<Dir>(d));
    if (toward > kEps) {
      travel = d;
      along = toward;
    }
  }
  bool abort = false;
  for (int d = 0; d < kDirCount && travel >= 0 && !abort && !state->returning; ++d) {
    const Real reading = input.sensors.range_m[d];
    if (!ActiveReading(params, reading)) continue;
    const Dir dir = static_cast<Dir>(d);
    if (d == travel) {
      abort = reading < params.block_distance_m - (params.step_m - along) - kEps;
    } else if (dir != Opposite(static_cast<Dir>(travel))) {
      abort = reading < params.keep_out_m - kEps;
    }
  }
  // a neighbour's beacon says it flies into the way of this move
  const bool sensed = abort;
  if (!abort && travel >= 0 && !state->returning && input.beacon_count > 0 && params.separation_m > 0.0f) {
    abort = BeaconBlocks(params, input, input.position, state->target);
  }
  if (abort) {
    state->returning = true;
    state->aborted = static_cast<std::int8_t>(travel);  // blocked at the next decision
    state->aborted_by_beacon = !sensed;
    const Vec3 back = state->origin;
    state->origin = state->target;
    state->target = back;
    // deterministic back-off so two UAVs meeting do not retry in lockstep
    state->hold_ticks = static_cast<std::int16_t>(1 + (params.id * 7) % 13);
  }
}

}  // namespace

void ControllerInit(const ControllerParams& params, Vec3 start, ControllerState* state) {
  // made in place (an assignment builds a temporary and copies it: a call of
  // memcpy, 300 bytes of flash on the target, for this one copy)
  ::new (static_cast<void*>(state)) ControllerState{};
  state->target = start;
  state->origin = start;
  state->hold_z = start.z;
  state->hold_x = start.x;
  state->best_cost = kHuge;
  state->mode = Mode::kWait;
  state->started = false;
  state->root = params.leader < 0;
  state->leader = params.leader;
}

namespace {

// a lattice coordinate in whole steps, wrapped to 16 bits. (A 32-bit
// conversion: a 64-bit one is a software routine on a 32-bit target, and
// libgcc's computes in double. Beyond 2^31 steps, 10^8 m at a 5 cm step, and
// for a NaN, the place is 0.)
std::int16_t Steps(Real v, Real step) {
  const Real u = v / step;
  const Real w = u + (u >= 0.0f ? 0.5f : -0.5f);
  if (!(Abs(w) < 2147483648.0f)) return 0;
  const auto i = static_cast<std::int32_t>(w);
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(static_cast<std::uint32_t>(i) & 0xFFFFu));
}

// (TRIFLOCK_SMALL: one copy for remembering a place and for blocking at one)
TRIFLOCK_SMALL bool SamePlace(const std::int16_t* place, const std::int16_t* at) {
  return place[0] == at[0] && place[1] == at[1] && place[2] == at[2];
}

bool AnyReflexPlace(const ReflexMemory& r) {
  for (int k = 0; k < kReflexPlaces; ++k) {
    if (r.once[k] != 0) return true;
  }
  return false;
}

// docs/algorithm.md §12 "Reflex memory": the move in `dir` turned back at `at`
void RememberReflexPlace(ReflexMemory* r, const std::int16_t* at, int dir, Real now) {
  int k = 0;
  while (k < kReflexPlaces && !(r->once[k] != 0 && SamePlace(r->place[k], at))) ++k;
  if (k == kReflexPlaces) {  // a new place, in the oldest slot
    k = r->oldest;
    r->oldest = static_cast<std::uint8_t>((r->oldest + 1) % kReflexPlaces);
    r->once[k] = r->dirs[k] = 0;
    for (int a = 0; a < 3; ++a) r->place[k][a] = at[a];
  }
  const auto bit = static_cast<std::uint8_t>(1u << dir);
  if (r->once[k] & bit) r->dirs[k] = static_cast<std::uint8_t>(r->dirs[k] | bit);
  r->once[k] = static_cast<std::uint8_t>(r->once[k] | bit);
  r->until_s[k] = static_cast<float>(now + kReflexPlaceS);
}

void BlockReflexPlaces(ReflexMemory& r, const std::int16_t* at, Real now, Perception* p) {
  for (int k = 0; k < kReflexPlaces; ++k) {
    if (r.once[k] == 0) continue;
    if (static_cast<Real>(r.until_s[k]) <= now) {
      r.once[k] = r.dirs[k] = 0;
      continue;
    }
    if (!SamePlace(r.place[k], at)) continue;
    for (int d = 0; d < kDirCount; ++d) {
      if (r.dirs[k] & (1u << d)) p->blocked[d] = true;
    }
  }
}

}  // namespace

void ControllerStep(const ControllerParams& params, ControllerState* state, const ControllerInput& input,
                    ControllerOutput* output) {
  ControllerOutput& out = *output;
  // member by member: a whole-struct `out = ControllerOutput{}` compiles to a
  // string store into a temporary that the copy then reads back, which stalls
  // store forwarding on every tick (a third of the tick's time in a swarm)
  out.send = false;
  out.message = Message{};
  out.decided = false;
  out.repaired = false;

  // messages from this UAV's leader
  bool goal_changed = false;
  if (input.inbox_count > 0) {
    const InboxNews news = ReadInbox(params, state, input);
    goal_changed = news.goal_changed;
    if (news.dissolve) {
      state->dissolved = true;
      state->layered = false;
      state->next_beacon_s = input.time_s;
      ResetManeuver(state);
      goal_changed = true;
    }
  }

  // a leader silent for too long has failed: repair the tree
  // (only a leader once heard can be declared failed: one never heard is out
  // of range or lossy, and a follower that re-attached may move up again)
  if (!state->root && !state->dissolved && state->started && (state->heard || state->repaired_attach) &&
      input.time_s - state->last_heard_s > params.failure_timeout_s) {
    const std::int32_t before = state->leader;
    Repair(params, state, input.time_s);
    out.repaired = state->leader != before || state->root;
  }

  // a faulty reading is not a number; so is the six's sum when one is (or two
  // infinities cancel), which spares the usual tick testing them one by one
  const Real* range = input.sensors.range_m;
  if (std::isnan(range[0] + range[1] + range[2] + range[3] + range[4] + range[5])) {
    for (int d = 0; d < kDirCount; ++d) {
      if (std::isnan(range[d])) ++state->nan_readings;
    }
  }
  const bool at_target = input.position == state->target;

  if (!state->started) {
    state->started = true;
    state->last_heard_s = input.time_s;
    state->next_heartbeat_s = input.time_s + params.heartbeat_s;
    // a leader announces where it is so its followers have a slot from the start
    if (LeadsTeam(*state) || params.relays) {
      MakeMessage(params, state, MessageKind::kPosition, &out);
    }
  }

  if (at_target && state->hold_ticks > 0) {
    --state->hold_ticks;  // backing off after an aborted move
  } else if (at_target) {
    state->returning = false;
    Perception p = Perceive(params, input.sensors);
    ControllerWorkspace* ws = params.workspace;
    // the place in lattice steps, only when a place is to be remembered or is held
    std::int16_t place[3] = {0, 0, 0};
    const bool places =
        ws && ((state->aborted >= 0 && !state->aborted_by_beacon) || AnyReflexPlace(ws->reflex));
    if (places) {
      for (int a = 0; a < 3; ++a) place[a] = Steps(state->target[a], params.step_m);
    }
    if (state->aborted >= 0) {
      // the move just aborted stays blocked for this decision, or the reflex
      // and the planner would trade places forever
      TRIFLOCK_ASSERT(state->aborted < kDirCount);
      p.blocked[state->aborted] = true;
      if (ws) {
        // with planning memory, for kReflexMemory decisions (docs/algorithm.md §12);
        // a move on the trail that the reflex aborted met something the sensors
        // saw late (a thin leg across a diagonal): the slot rules take over
        ws->reflex.dir = state->aborted;
        ws->reflex.decisions = kReflexMemory;
        // (a neighbour's beacon names a UAV, which moves on: not the place)
        if (!state->aborted_by_beacon) RememberReflexPlace(&ws->reflex, place, state->aborted, input.time_s);
        if (ws->trail.cursor >= 0) ws->trail.blocked = kTrailWait;
      }
      state->aborted = -1;
    } else if (ws && ws->reflex.decisions > 0) {
      TRIFLOCK_ASSERT(ws->reflex.dir >= 0 && ws->reflex.dir < kDirCount);
      p.blocked[ws->reflex.dir] = true;
      --ws->reflex.decisions;
    }
    if (places) BlockReflexPlaces(ws->reflex, place, input.time_s, &p);
    if (input.beacon_count > 0 && params.separation_m > 0.0f) {
      for (int d = 0; d < kDirCount; ++d) {
        const Vec3 to = state->target + params.step_m * UnitOf(static_cast<Dir>(d));
        if (BeaconBlocks(params, input, state->target, to)) p.blocked[d] = true;
      }
    }
    // (a first message, above, stands unless the decision sends its own: Decide
    // only ever sets out.send and replaces out.message)
    Decide(params, state, input, p, goal_changed, &out);
  } else {
    InFlightReflex(params, state, input);
  }
  SendBeacons(params, state, input.time_s, &out);

  out.target = state->target;
  out.speed_mps = SpeedFor(params, *state);
  out.leader = state->root ? -1 : state->leader;
  out.mode = state->mode;
  out.in_narrow = state->in_narrow;
  out.dissolved = state->dissolved;
  out.goal_reached = state->goal_reached;
  out.wants_map = params.workspace && params.workspace->map.wants && !params.workspace->map.plan;
  out.goal_unreachable = params.workspace && params.workspace->map.plan && params.workspace->map.plan->unreachable;
}

}  // namespace triflock::core
