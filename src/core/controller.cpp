// The per-UAV controller: grid making, cost estimation, EPBHA, formation.
// Every rule is described, with its reasons, in docs/algorithm.md.
#include "triflock/core/controller.hpp"

#include <cmath>

namespace triflock::core {

const char* ModeName(Mode mode) {
  switch (mode) {
    case Mode::kCruise: return "cruise";
    case Mode::kAvoidEasy: return "avoid_easy";
    case Mode::kAvoidMedium: return "avoid_medium";
    case Mode::kAvoidHard: return "avoid_hard";
    case Mode::kWait: return "wait";
    case Mode::kBoost: return "boost";
    case Mode::kLayered: return "layered";
    case Mode::kDone: return "done";
    case Mode::kFailed: return "failed";
  }
  return "cruise";
}

namespace {

constexpr double kEps = 1e-9;

// limits of the EPBHA maneuvers, in decisions (lattice steps)
constexpr std::int16_t kMaxClimbSteps = 400;
constexpr std::int16_t kMaxBackOutSteps = 60;
constexpr std::int16_t kMaxFollowSteps = 3000;  // then the follow side flips
constexpr std::int32_t kStallLimit = 600;       // decisions without progress before a forced follow
constexpr std::int32_t kPlaneStall = 400;       // YZ decisions without progress before the XZ fallback
constexpr std::int32_t kSettleStall = 60;       // decisions without progress before a dissolved follower settles
constexpr std::int16_t kNarrowExitSteps = 10;   // decisions out of a passage before leaving the layer

// One search plane: in-plane axes a, b and the normal axis n.
struct Plane {
  int a;
  int b;
  int n;
  double wa;
  double wb;
};

Plane PlaneOf(Phase phase, const ControllerParams& p) {
  if (phase == Phase::kXY) return {0, 1, 2, p.weights[0], p.weights[1]};
  if (phase == Phase::kXZ) return {0, 2, 1, p.weights[0], p.weights[2]};
  return {1, 2, 0, p.weights[1], p.weights[2]};
}

// in-plane directions in counter-clockwise order: +a, +b, -a, -b
Dir Cyclic(const Plane& plane, int index) {
  switch (index & 3) {
    case 0: return DirOf(plane.a, true);
    case 1: return DirOf(plane.b, true);
    case 2: return DirOf(plane.a, false);
    default: return DirOf(plane.b, false);
  }
}

int CyclicIndex(const Plane& plane, Dir d) {
  for (int i = 0; i < 4; ++i) {
    if (Cyclic(plane, i) == d) return i;
  }
  return 0;
}

Dir Rotate(const Plane& plane, Dir d, int turns) { return Cyclic(plane, CyclicIndex(plane, d) + turns + 4); }

bool InPlane(const Plane& plane, Dir d) { return AxisOf(d) != plane.n; }

double PlaneCost(const Plane& plane, Vec3 at, Vec3 goal) {
  return plane.wa * Abs(goal[plane.a] - at[plane.a]) + plane.wb * Abs(goal[plane.b] - at[plane.b]);
}

struct Perception {
  bool active[kDirCount];
  bool blocked[kDirCount];
  double reading[kDirCount];
};

// A reading is active when it is a number within range (a NaN is not: a
// faulty reading degrades to "nothing"; ControllerStep counts it).
bool ActiveReading(const ControllerParams& params, double r) { return r >= 0.0 && r <= params.sensor_range_m; }

Perception Perceive(const ControllerParams& params, const SensorReadings& sensors) {
  Perception out{};
  for (int d = 0; d < kDirCount; ++d) {
    const double r = sensors.range_m[d];
    out.active[d] = ActiveReading(params, r);
    out.reading[d] = out.active[d] ? r : kNoReading;
    out.blocked[d] = out.active[d] && out.reading[d] < params.block_distance_m;
  }
  return out;
}

// The whole team's leader: UAV 0, or the follower promoted when it failed.
bool LeadsTeam(const ControllerState& state) { return state.root; }

// The point this UAV is flying to, if it has one.
bool CurrentGoal(const ControllerParams& params, const ControllerState& state, Vec3* goal, bool* is_slot) {
  *is_slot = false;
  if (LeadsTeam(state)) {
    if (!state.dissolved) {
      if (params.waypoint_count <= 0) return false;
      *goal = params.waypoints[state.waypoint];
      return true;
    }
    if (params.has_individual_goal) {
      *goal = params.individual_goal;
      return true;
    }
    return false;
  }
  if (state.dissolved && params.has_individual_goal) {
    *goal = params.individual_goal;
    return true;
  }
  if (!state.has_leader_position) return false;
  *goal = state.leader_position.ToVec3() + SlotOffsetNow(params, state);
  *is_slot = true;
  return true;
}

Message MakeMessage(const ControllerParams& params, ControllerState* state, MessageKind kind, Vec3 at) {
  Message m;
  m.kind = kind;
  m.sender = static_cast<std::uint32_t>(params.id);
  m.sequence = state->sequence++;
  m.flags = state->root ? kFlagRoot : 0;
  m.waypoint = static_cast<std::uint16_t>(state->waypoint);
  m.position[0] = static_cast<float>(at.x);
  m.position[1] = static_cast<float>(at.y);
  m.position[2] = static_cast<float>(at.z);
  return m;
}

// Obstacle class of the active sensors in the search plane (SPEC 3.4).
Mode Classify(const Plane& plane, const Perception& s) {
  int in_plane = 0;
  bool normal = false;
  for (int d = 0; d < kDirCount; ++d) {
    if (!s.active[d]) continue;
    if (InPlane(plane, static_cast<Dir>(d))) {
      ++in_plane;
    } else {
      normal = true;
    }
  }
  if (in_plane == 0) return Mode::kCruise;  // nothing, or only a floor / ceiling beside the plane
  if (normal) return Mode::kAvoidHard;
  if (in_plane >= 2) return Mode::kAvoidMedium;
  return Mode::kAvoidEasy;
}

struct Decision {
  bool move = false;
  Dir dir = Dir::kFront;
  Mode mode = Mode::kCruise;
};

Decision Move(Dir d, Mode mode) { return {true, d, mode}; }
Decision Hover(Mode mode) { return {false, Dir::kFront, mode}; }

// The best cost-reducing free in-plane move, in the fixed tie order. Also
// reports whether any move reduces the cost and the best one ignoring sensors.
bool GreedyMove(const ControllerParams& params, const Plane& plane, const Perception& s, Vec3 at, Vec3 goal,
                Dir* best, bool* any_candidate, Dir* best_any) {
  const double here = PlaneCost(plane, at, goal);
  double best_free_cost = here - kEps;
  double best_any_cost = here - kEps;
  bool found = false;
  *any_candidate = false;
  for (int d = 0; d < kDirCount; ++d) {
    const Dir dir = static_cast<Dir>(d);
    if (!InPlane(plane, dir)) continue;
    const double cost = PlaneCost(plane, at + params.step_m * UnitOf(dir), goal);
    if (cost < best_any_cost - kEps) {
      best_any_cost = cost;
      *best_any = dir;
      *any_candidate = true;
    }
    if (!s.blocked[d] && cost < best_free_cost - kEps) {
      best_free_cost = cost;
      *best = dir;
      found = true;
    }
  }
  return found;
}

void ResetManeuver(ControllerState* state) {
  state->maneuver = Maneuver::kNone;
  state->seek = 0;
  state->climb_failed = false;
  state->loop_flipped = false;
  state->counter = 0;
  state->commit = 0;
  state->pre_turn = 0;
}

// Boundary following turns round: the other side, the opposite heading,
// once per maneuver (loop detection starts over).
void TurnRound(ControllerState* state) {
  state->side = static_cast<std::int8_t>(-state->side);
  state->heading = Opposite(state->heading);
  state->loop_flipped = true;
  state->loop_power = 1;
  state->loop_steps = 0;
}

std::int16_t StepsFor(double distance_m, double step_m) {
  const double n = std::ceil(distance_m / step_m - 1e-6);
  return static_cast<std::int16_t>(n < 0 ? 0 : (n > 1000 ? 1000 : n));
}

// Starts Bug-style boundary following of the obstacle that blocks `blocked`.
// `keep_hit`: a maneuver that began at the obstacle (climb, back-out) hands
// over to following and keeps the point where the obstacle was met.
Decision StartFollow(const ControllerParams& params, ControllerState* state, const Plane& plane,
                     const Perception& s, Vec3 at, Vec3 goal, Dir blocked, Mode mode, bool keep_hit = false) {
  // side-step toward the goal's side; a follower turns toward its leader's
  // side first: the leader got through, so its side is known to be open
  const int axis = AxisOf(Rotate(plane, blocked, 1));
  double lateral = goal[axis] - at[axis];
  if (!LeadsTeam(*state) && state->has_leader_position) {
    const double to_leader = state->leader_position.ToVec3()[axis] - at[axis];
    if (Abs(to_leader) >= params.step_m * 0.5) lateral = to_leader;
  }
  Dir first = DirOf(axis, true);
  if (lateral < -params.step_m * 0.5) first = DirOf(axis, false);
  Dir heading = first;
  if (s.blocked[static_cast<int>(heading)]) heading = Opposite(first);
  state->maneuver = Maneuver::kFollow;
  state->maneuver_mode = mode == Mode::kCruise ? Mode::kAvoidEasy : mode;
  state->blocked = blocked;
  state->heading = heading;
  state->side = Rotate(plane, heading, 1) == blocked ? 1 : -1;
  if (!keep_hit) state->hit_point = at;
  state->seek = 0;
  state->loop_mark = at;
  state->loop_power = 1;
  state->loop_steps = 0;
  state->counter = 0;
  state->pre_turn = 0;
  // a leader side-steps at least half the spacing so its followers clear too
  const bool leads = (LeadsTeam(*state) || params.relays) && !state->dissolved;
  state->commit = leads ? StepsFor(params.spacing_m * 0.5, params.step_m) : 0;
  if (s.blocked[static_cast<int>(heading)]) {
    // boxed in on both sides: back away along the blocked direction's opposite
    const Dir back = Opposite(blocked);
    if (!s.blocked[static_cast<int>(back)]) {
      state->heading = back;
      state->side = 1;  // keep the obstacle on the counter-clockwise side
      state->commit = 0;
      return Move(back, state->maneuver_mode);
    }
    return Hover(state->maneuver_mode);
  }
  return Move(heading, state->maneuver_mode);
}

// One step of boundary following with the obstacle on side `state->side`
// (docs/algorithm.md, "Boundary following").
Decision FollowStep(const ControllerParams& params, ControllerState* state, const Plane& plane, const Perception& s) {
  const Mode mode = state->maneuver_mode;
  // how far to go on past a corner before turning round it: the clearance
  // plus half a step beyond where the cone lost the corner
  const std::int16_t corner = StepsFor(params.clearance_m + 0.5 * params.step_m, params.step_m);
  const Dir h = state->heading;
  const bool ahead_free = !s.blocked[static_cast<int>(h)];
  // after turning round a corner, how far to go looking for the obstacle's
  // next face: as far out as the corner was passed, plus the sensor range
  const std::int16_t seek_steps = static_cast<std::int16_t>(corner + StepsFor(params.sensor_range_m, params.step_m));
  if (state->commit > 0 && ahead_free) {
    --state->commit;  // the first leg of a side-step
    return Move(h, mode);
  }
  state->commit = 0;
  const Dir wall = Rotate(plane, h, state->side);
  if (!ahead_free) {
    state->seek = 0;
    // going on past a corner and something else is ahead: round the corner now
    if (state->pre_turn > 0 && !s.active[static_cast<int>(wall)] && !s.blocked[static_cast<int>(wall)]) {
      state->heading = wall;
      state->seek = seek_steps;
      state->pre_turn = 0;
      return Move(wall, mode);
    }
    // inner corner: what is ahead becomes the obstacle beside us
    for (int turn = 1; turn <= 3; ++turn) {
      const Dir next = Rotate(plane, h, -state->side * turn);
      if (!s.blocked[static_cast<int>(next)]) {
        state->heading = next;
        state->pre_turn = 0;
        return Move(next, mode);
      }
    }
    return Hover(mode);
  }
  if (s.active[static_cast<int>(wall)]) {
    // the obstacle is beside us: go along it
    state->seek = 0;
    state->pre_turn = corner;
    return Move(h, mode);
  }
  // round a corner: go straight looking for the obstacle's next face
  if (state->seek > 0) {
    --state->seek;
    return Move(h, mode);
  }
  // the obstacle is no longer beside us: go on past its corner, then turn round it
  if (state->pre_turn > 0) {
    --state->pre_turn;
    if (state->pre_turn > 0) return Move(h, mode);
  }
  if (!s.blocked[static_cast<int>(wall)]) {
    state->heading = wall;
    state->seek = seek_steps;
    return Move(wall, mode);
  }
  return Move(h, mode);
}

// The search plane's decision for a UAV standing on a lattice coordinate.
Decision Plan(const ControllerParams& params, ControllerState* state, const Plane& plane, const Perception& s,
              Vec3 at, Vec3 goal, bool is_slot) {
  const Mode cls = Classify(plane, s);
  const double cost = PlaneCost(plane, at, goal);

  // keep-out reflex: something unseen came too close, step away from it first
  for (int d = 0; d < kDirCount; ++d) {
    if (s.active[d] && s.reading[d] < params.keep_out_m) {
      const Dir away = Opposite(static_cast<Dir>(d));
      if (!s.blocked[static_cast<int>(away)]) return Move(away, cls == Mode::kCruise ? Mode::kAvoidEasy : cls);
    }
  }

  // the held coordinate of the phase (altitude in XY, x in YZ), with the
  // passage layer of this UAV while it is inside a narrow passage
  const double held = plane.n == 2 ? state->hold_z + (state->layered ? params.layer_offset_m : 0.0) : state->hold_x;
  const bool off_hold = Abs(at[plane.n] - held) >= params.step_m * 0.5;

  // after the dissolve a follower holds the slot it had; one that has been
  // avoiding within a spacing of that slot for kSettleStall decisions without
  // getting closer (the slot is in or against an obstacle: a large
  // formation's rows reach back over what the leader flew past) holds where
  // it is: going round the obstacle cannot bring it closer. (A UAV in the
  // way moves on long before.)
  if (is_slot && state->dissolved && state->maneuver != Maneuver::kNone && state->stall >= kSettleStall) {
    const Vec3 delta = goal - at;
    if (Dot(delta, delta) <= params.spacing_m * params.spacing_m) {
      ResetManeuver(state);
      state->goal_reached = true;
      return Hover(Mode::kDone);
    }
  }

  // a fixed goal that the YZ search (x held) has not got closer to for
  // kPlaneStall decisions: the way on is out of the plane (e.g. a ceiling over
  // the goal's x with its opening elsewhere in x); search the XZ plane
  // through this y instead (it lasts while it avoids or gets closer)
  if (plane.n == 0 && (LeadsTeam(*state) || state->dissolved) && state->stall > kPlaneStall) {
    ResetManeuver(state);
    state->phase = Phase::kXZ;
    state->hold_x = at.y;
    state->best_cost = 1e300;
    state->stall = 0;
    return Hover(Mode::kAvoidHard);
  }

  switch (state->maneuver) {
    case Maneuver::kClimb: {
      const Dir climb = DirOf(plane.n, plane.n == 2);
      const bool high_enough = plane.n != 2 || at.z >= state->climb_min_z - kEps;
      if (!s.blocked[static_cast<int>(state->blocked)] && high_enough) {
        state->maneuver = Maneuver::kCross;
        state->heading = state->blocked;
        state->commit = StepsFor(params.sensor_range_m, params.step_m);
        return Move(state->heading, state->maneuver_mode);
      }
      if (!s.blocked[static_cast<int>(climb)] && state->counter < kMaxClimbSteps) {
        ++state->counter;
        return Move(climb, state->maneuver_mode);
      }
      state->climb_failed = true;  // no way over: go round instead
      return StartFollow(params, state, plane, s, at, goal, state->blocked, Mode::kAvoidMedium, true);
    }
    case Maneuver::kCross: {
      const Dir back_down = DirOf(plane.n, plane.n != 2);  // toward the held coordinate
      if (s.active[static_cast<int>(back_down)]) {
        state->commit = StepsFor(params.sensor_range_m, params.step_m);  // still above the obstacle
      } else if (state->commit > 0) {
        --state->commit;
      }
      if (state->commit <= 0) {
        ResetManeuver(state);
        break;  // crossed: plan normally, which returns to the held coordinate
      }
      if (!s.blocked[static_cast<int>(state->heading)]) return Move(state->heading, Mode::kAvoidMedium);
      const Dir climb = DirOf(plane.n, plane.n == 2);
      if (!s.blocked[static_cast<int>(climb)] && state->counter < kMaxClimbSteps) {
        state->maneuver = Maneuver::kClimb;
        ++state->counter;
        return Move(climb, Mode::kAvoidMedium);
      }
      return StartFollow(params, state, plane, s, at, goal, state->heading, Mode::kAvoidMedium, true);
    }
    case Maneuver::kBackOut: {
      // out of the pocket once nothing in the plane is seen any more (a lower
      // altitude that only hides the lid does not count)
      if ((cls == Mode::kCruise && state->counter >= 2) || state->counter >= kMaxBackOutSteps) {
        // out: pass over the box (above its lid) when the way up is open,
        // else go round it
        const Dir up = DirOf(plane.n, plane.n == 2);
        if (plane.n == 2 && !s.blocked[static_cast<int>(up)]) {
          state->maneuver = Maneuver::kClimb;
          state->counter = 1;
          return Move(up, Mode::kAvoidHard);
        }
        return StartFollow(params, state, plane, s, at, goal, state->blocked, Mode::kAvoidHard, true);
      }
      // diagonal: alternate backward with sideways (toward the goal's side
      // first) or, when both sides are closed, downward
      const bool even = (state->counter & 1) == 0;
      ++state->counter;
      const Dir back = Opposite(state->blocked);
      const Dir side = state->heading;
      const Dir down = DirOf(plane.n, false);
      const Dir order[4] = {even ? back : side, even ? side : Opposite(side), even ? Opposite(side) : down,
                            even ? down : back};
      for (const Dir d : order) {
        if (!s.blocked[static_cast<int>(d)] && d != state->blocked) return Move(d, Mode::kAvoidHard);
      }
      return StartFollow(params, state, plane, s, at, goal, state->blocked, Mode::kAvoidHard, true);
    }
    case Maneuver::kFollow: {
      Dir best = Dir::kFront;
      Dir best_blocked = Dir::kFront;
      bool any = false;
      const bool free_move = GreedyMove(params, plane, s, at, goal, &best, &any, &best_blocked);
      if ((free_move && cost < PlaneCost(plane, state->hit_point, goal) - kEps) || !any) {
        ResetManeuver(state);  // closer than where the obstacle was met: leave it
        break;
      }
      // a follower close to its slot settles for it: the residual is formation
      // error, and the slot moves on with the leader anyway. Nor does a
      // follower follow anything (two followers following each other drift
      // off together) farther than four spacings from where it began.
      if (is_slot && !state->dissolved) {
        const Vec3 delta = goal - at;
        if (Dot(delta, delta) <= params.spacing_m * params.spacing_m) {
          ResetManeuver(state);
          return Hover(Mode::kWait);
        }
        const Vec3 away = at - state->hit_point;
        if (Dot(away, away) > 16.0 * params.spacing_m * params.spacing_m) {
          ResetManeuver(state);
          state->best_cost = cost;
          state->stall = 0;
          break;
        }
      }
      // after the dissolve a follower's slot is fixed: one that has followed
      // an obstacle more than eight spacings from where it met it without
      // getting closer has likely taken the long way round (toward a dead end
      // or along the arena's faces); it turns and tries the other way, once
      if (is_slot && state->dissolved && !state->loop_flipped) {
        const Vec3 away = at - state->hit_point;
        if (Dot(away, away) > 64.0 * params.spacing_m * params.spacing_m) TurnRound(state);
      }
      // a closed loop without getting closer (Brent's cycle detection, O(1)
      // memory): the obstacle has been circled, or it moves with us (another
      // UAV). With a fixed goal (the team leader, or anyone after the
      // dissolve) the UAV tries the other way round once; after that, or for a
      // follower whose slot moves, plain cost descent takes over from here.
      if (Abs(at.x - state->loop_mark.x) < kEps && Abs(at.y - state->loop_mark.y) < kEps &&
          Abs(at.z - state->loop_mark.z) < kEps) {
        const bool static_goal = LeadsTeam(*state) || state->dissolved;
        if (static_goal && !state->loop_flipped) {
          TurnRound(state);
          state->hit_point = at;
        } else {
          ResetManeuver(state);
          state->best_cost = cost;
          state->stall = 0;
          break;
        }
      } else if (++state->loop_steps >= state->loop_power) {
        state->loop_mark = at;
        state->loop_power = state->loop_power < (1 << 20) ? state->loop_power * 2 : state->loop_power;
        state->loop_steps = 0;
      }
      // out of the plane after a climb that failed: return to the held coordinate first
      if (off_hold) {
        const Dir toward = DirOf(plane.n, held > at[plane.n]);
        if (!s.blocked[static_cast<int>(toward)]) return Move(toward, state->maneuver_mode);
      }
      // a partition (Pi / Gamma): the obstacle closes in on two sides while the
      // way out of the plane is free -> pass over it (medium), once per maneuver
      const Dir climb = DirOf(plane.n, plane.n == 2);
      if (cls == Mode::kAvoidMedium && !state->climb_failed && s.blocked[static_cast<int>(state->heading)] &&
          s.active[static_cast<int>(Rotate(plane, state->heading, state->side))] && !s.blocked[static_cast<int>(climb)] &&
          state->maneuver_mode != Mode::kAvoidHard) {
        state->maneuver = Maneuver::kClimb;
        state->maneuver_mode = Mode::kAvoidMedium;
        state->climb_min_z = at.z;
        state->counter = 1;
        return Move(climb, Mode::kAvoidMedium);
      }
      if (++state->counter > kMaxFollowSteps) {
        // this side has not led closer: try the other one from here
        state->side = static_cast<std::int8_t>(-state->side);
        state->heading = Opposite(state->heading);
        state->hit_point = at;
        state->counter = 0;
      }
      return FollowStep(params, state, plane, s);
    }
    case Maneuver::kNone:
      break;
  }

  // no maneuver: return to the held coordinate, then cost descent
  if (off_hold) {
    const Dir toward = DirOf(plane.n, held > at[plane.n]);
    if (!s.blocked[static_cast<int>(toward)]) {
      return Move(toward, state->layered ? Mode::kLayered : (cls == Mode::kCruise ? Mode::kCruise : cls));
    }
  }
  if (state->stall > kStallLimit) {
    // no progress for too long (e.g. greedy and maneuvers trading places): follow
    state->stall = 0;
    state->best_cost = cost;
    Dir best = Dir::kFront;
    Dir best_blocked = Dir::kFront;
    bool any = false;
    GreedyMove(params, plane, s, at, goal, &best, &any, &best_blocked);
    return StartFollow(params, state, plane, s, at, goal, best_blocked, cls == Mode::kCruise ? Mode::kAvoidEasy : cls);
  }
  Dir best = Dir::kFront;
  Dir best_blocked = Dir::kFront;
  bool any = false;
  if (GreedyMove(params, plane, s, at, goal, &best, &any, &best_blocked)) {
    return Move(best, state->layered ? Mode::kLayered : cls);
  }
  if (!any) return Hover(Mode::kWait);  // the lattice's closest point to the goal
  // blocked toward the goal. A follower near its slot hovers there: the slot
  // moves on with the leader, and its residual is formation error, not a maze.
  if (is_slot && !state->dissolved) {
    const Vec3 delta = goal - at;
    if (Dot(delta, delta) <= params.spacing_m * params.spacing_m) return Hover(Mode::kWait);
  }
  switch (cls) {
    case Mode::kAvoidMedium: {
      const Dir climb = DirOf(plane.n, plane.n == 2);
      if (!s.blocked[static_cast<int>(climb)]) {
        state->maneuver = Maneuver::kClimb;
        state->maneuver_mode = Mode::kAvoidMedium;
        state->blocked = best_blocked;
        state->hit_point = at;
        state->climb_min_z = at.z;
        state->counter = 1;
        return Move(climb, Mode::kAvoidMedium);
      }
      return StartFollow(params, state, plane, s, at, goal, best_blocked, Mode::kAvoidMedium);
    }
    case Mode::kAvoidHard: {
      state->maneuver = Maneuver::kBackOut;
      state->maneuver_mode = Mode::kAvoidHard;
      state->blocked = best_blocked;
      state->hit_point = at;
      state->counter = 0;
      // passing over afterwards must clear the lid seen now
      const int top = static_cast<int>(Dir::kTop);
      state->climb_min_z = s.active[top] ? at.z + s.reading[top] + params.block_distance_m : at.z;
      // the sideways part of the diagonal goes toward the goal's side
      const int axis = AxisOf(Rotate(plane, best_blocked, 1));
      state->heading = DirOf(axis, goal[axis] - at[axis] >= 0.0);
      if (s.blocked[static_cast<int>(state->heading)]) state->heading = Opposite(state->heading);
      return Plan(params, state, plane, s, at, goal, is_slot);
    }
    default:
      return StartFollow(params, state, plane, s, at, goal, best_blocked, Mode::kAvoidEasy);
  }
}

void SetTarget(const ControllerParams& params, ControllerState* state, Vec3 at, Dir d) {
  state->origin = at;
  state->target = at + params.step_m * UnitOf(d);
}

double SpeedFor(const ControllerParams& params, const ControllerState& state) {
  return state.boosting ? params.speed_mps * params.boost : params.speed_mps;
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
    state->mode = Mode::kDone;  // holds where it settled (Plan: a slot against an obstacle)
    return;
  }
  if (!has_goal) {
    state->mode = state->goal_reached || state->dissolved ? Mode::kDone : Mode::kWait;
    if (state->dissolved) state->goal_reached = true;
    return;
  }

  // phases: XY search until within accuracy in XY, then YZ search
  const double dx = goal.x - at.x;
  const double dy = goal.y - at.y;
  const double dz = goal.z - at.z;
  const double acc2 = params.accuracy_m * params.accuracy_m;
  // a search is done within accuracy once it cannot get closer: the XY search
  // goes on to the lattice x nearest the goal's (the YZ search holds x), the
  // YZ search to the nearest lattice (y, z), unless the way there is blocked.
  // So a follower sits exactly on its slot and errors do not add up a tree.
  const double half_step = 0.5 * params.step_m;
  const bool x_settled = Abs(dx) <= half_step + kEps ||
                         s.blocked[static_cast<int>(DirOf(0, dx > 0.0))];
  auto done_in = [&](Phase ph, double dist2) {
    if (dist2 > acc2) return false;
    if (ph == Phase::kXY) return x_settled;
    Dir best = Dir::kFront;
    Dir any_best = Dir::kFront;
    bool any = false;
    return !GreedyMove(params, PlaneOf(ph, params), s, at, goal, &best, &any, &any_best);
  };
  const bool xy_done = done_in(Phase::kXY, dx * dx + dy * dy);
  const bool yz_done = done_in(Phase::kYZ, dy * dy + dz * dz);
  // the YZ search holds x: it lasts while x stays within accuracy of the goal
  // (or a YZ maneuver has left the plane on purpose), so its own sideways
  // moves do not send it back to the XY search
  const bool keep_yz = state->phase == Phase::kYZ && !goal_changed &&
                       (dx * dx <= acc2 || state->maneuver != Maneuver::kNone);
  // the XZ fallback (Plan) lasts while it avoids or can still get closer
  const bool keep_xz = state->phase == Phase::kXZ && !goal_changed &&
                       (state->maneuver != Maneuver::kNone || !done_in(Phase::kXZ, dx * dx + dz * dz));
  const Phase phase = keep_xz ? Phase::kXZ : (xy_done || keep_yz) ? Phase::kYZ : Phase::kXY;
  if (phase != state->phase) {
    state->phase = phase;
    if (phase == Phase::kXY) state->hold_z = at.z;
    if (phase == Phase::kYZ) state->hold_x = at.x;
    ResetManeuver(state);
  }
  const Plane plane = PlaneOf(phase, params);

  // progress bookkeeping for the no-livelock rule
  const double cost = PlaneCost(plane, at, goal);
  if (goal_changed) {
    state->best_cost = cost;
    state->stall = 0;
  } else if (cost < state->best_cost - kEps) {
    state->best_cost = cost;
    state->stall = 0;
  } else {
    ++state->stall;
  }

  // narrow passage (left and right both see something): fly on this UAV's layer
  state->in_narrow = phase == Phase::kXY && s.active[static_cast<int>(Dir::kLeft)] &&
                     s.active[static_cast<int>(Dir::kRight)];
  if (params.layer_offset_m != 0.0 && !state->dissolved) {
    if (state->in_narrow) {
      state->layered = true;
      state->narrow_exit = 0;
    } else if (state->layered && ++state->narrow_exit > kNarrowExitSteps) {
      state->layered = false;
    }
  }

  Decision decision;
  const bool reached = xy_done && yz_done;
  if (reached) {
    ResetManeuver(state);
    if (LeadsTeam(*state) && !state->dissolved) {
      state->phase = Phase::kXY;  // a new goal starts with the XY search
      state->hold_z = at.z;
      if (state->waypoint + 1 < params.waypoint_count) {
        ++state->waypoint;
        state->best_cost = 1e300;
        state->stall = 0;
        decision = Hover(Mode::kCruise);
      } else {
        // the team goal: the formation dissolves
        state->dissolved = true;
        state->next_beacon_s = input.time_s;
        decision = Hover(params.has_individual_goal ? Mode::kCruise : Mode::kDone);
        if (!params.has_individual_goal) state->goal_reached = true;
      }
    } else if (state->dissolved) {
      state->goal_reached = true;
      decision = Hover(Mode::kDone);
    } else {
      decision = Hover(Mode::kWait);
    }
  } else {
    decision = Plan(params, state, plane, s, at, goal, is_slot);
  }

  // followers catch up at boosted speed when away from their slot
  state->boosting = false;
  if (is_slot && decision.move && !state->dissolved) {
    const Vec3 delta = goal - at;
    if (Dot(delta, delta) > params.slot_tolerance_m * params.slot_tolerance_m) {
      state->boosting = true;
      if (decision.mode == Mode::kCruise) decision.mode = Mode::kBoost;
    }
  }
  if (decision.move) {
    SetTarget(params, state, at, decision.dir);
  }
  // inside a narrow passage a follower flies on its layer whatever it avoids
  if (state->layered && state->in_narrow && decision.mode != Mode::kDone) decision.mode = Mode::kLayered;
  state->mode = decision.mode;

  // open-loop messaging: a leader sends its new coordinate unless avoiding (NULL)
  // after the dissolve a relay goes on guiding its followers to its own final
  // slot; they learn of the dissolve once it is there (ControllerStep)
  const bool guides = LeadsTeam(*state) ? !state->dissolved
                                           : params.relays && (!state->dissolved || !params.has_individual_goal);
  if (guides && decision.move && Classify(plane, s) == Mode::kCruise && state->maneuver == Maneuver::kNone) {
    out->send = true;
    out->message = MakeMessage(params, state, MessageKind::kPosition, state->target);
  }
}

}  // namespace

void ControllerInit(const ControllerParams& params, Vec3 start, ControllerState* state) {
  *state = ControllerState{};
  state->target = start;
  state->origin = start;
  state->hold_z = start.z;
  state->hold_x = start.x;
  state->best_cost = 1e300;
  state->mode = Mode::kWait;
  state->started = false;
  state->root = params.leader < 0;
  state->leader = params.leader;
}

Vec3 SlotOffsetTo(const ControllerParams& params, std::int32_t leader) {
  if (leader == params.leader || leader < 0 || !params.team_slots) return params.slot_offset;
  return params.team_slots[params.id - params.team_first] - params.team_slots[leader - params.team_first];
}

namespace {

// The leader is silent past the timeout: it has failed. Re-attach to its own
// leader (hole repair); a failed team leader is replaced by its lowest-id
// follower, which every other follower of it then follows.
void Repair(const ControllerParams& params, ControllerState* state, double now) {
  const std::int32_t failed = state->leader;
  std::int32_t next = -1;
  const bool root_failed = state->leader_is_root && state->heard;
  // plan entries are the team's, from its first UAV on
  const std::int32_t first = params.team_first;
  if (!root_failed && params.links && failed - first >= 0 && failed - first < params.count) {
    next = params.links[failed - first].leader;
    if (next >= 0) next += first;
  }
  if (next < 0 && !root_failed) {
    // the top of the plan, never heard as the team's leader: out of radio
    // range rather than failed. Stay with it; no one is promoted on a guess.
    state->repaired_attach = false;
    state->heard = false;
    state->last_heard_s = now;
    return;
  }
  if (next < 0 && params.links) {
    // the team leader failed: its lowest-id follower in the plan leads now
    for (std::int32_t k = 0; k < params.count; ++k) {
      if (params.links[k].leader == failed - first && k != failed - first) {
        next = first + k;
        break;
      }
    }
    if (next == params.id) next = -1;  // that is this UAV: promoted
  }
  ++state->repairs;
  ResetManeuver(state);
  state->last_heard_s = now;
  state->leader_is_root = false;
  state->heard = false;
  state->repaired_attach = true;
  if (next < 0 || !params.team_slots) {
    state->root = true;  // carry the mission on from the waypoint the team was heading for
    state->leader = -1;
    state->waypoint = state->waypoint < params.waypoint_count ? state->waypoint : 0;
    state->phase = Phase::kXY;
    state->hold_z = state->target.z;
    state->best_cost = 1e300;
    state->stall = 0;
    return;
  }
  state->leader = next;  // SlotOffsetNow: its slot from the team plan
  // hover until the new leader's next position: its heartbeats carry none
  state->has_leader_position = false;
  state->leader_sequence = 0;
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
  bool dissolve_now = false;
  for (std::int32_t i = 0; i < input.inbox_count; ++i) {
    const Message& m = input.inbox[i];
    if (state->root || static_cast<std::int32_t>(m.sender) != state->leader) continue;
    state->last_heard_s = input.time_s;
    state->heard = true;
    state->leader_is_root = (m.flags & kFlagRoot) != 0;
    if (m.waypoint < params.waypoint_count) state->waypoint = m.waypoint;  // relayed mission progress
    if (m.kind == MessageKind::kDissolve) {
      if (!state->dissolved) {
        dissolve_now = true;
        // the dissolve carries where the leader holds: the slot is kept relative to it
        state->leader_position = {m.position[0], m.position[1], m.position[2]};
        state->has_leader_position = true;
      }
    } else if (m.kind == MessageKind::kPosition && !state->dissolved) {
      if (!state->has_leader_position || m.sequence > state->leader_sequence) {
        state->leader_position = {m.position[0], m.position[1], m.position[2]};
        state->leader_sequence = m.sequence;
        state->has_leader_position = true;
        goal_changed = true;
      }
    }
  }
  if (dissolve_now) {
    state->dissolved = true;
    state->layered = false;
    state->next_beacon_s = input.time_s;
    ResetManeuver(state);
    goal_changed = true;
  }

  // a leader silent for too long has failed: repair the tree
  out.repaired = false;
  // (only a leader once heard can be declared failed: one never heard is out
  // of range or lossy, and a follower that re-attached may move up again)
  if (!state->root && !state->dissolved && state->started && (state->heard || state->repaired_attach) &&
      input.time_s - state->last_heard_s > params.failure_timeout_s) {
    const std::int32_t before = state->leader;
    Repair(params, state, input.time_s);
    out.repaired = state->leader != before || state->root;
  }

  for (int d = 0; d < kDirCount; ++d) {
    if (std::isnan(input.sensors.range_m[d])) ++state->nan_readings;  // a faulty reading
  }
  const bool at_target = input.position == state->target;

  if (!state->started) {
    state->started = true;
    state->last_heard_s = input.time_s;
    state->next_heartbeat_s = input.time_s + params.heartbeat_s;
    // a leader announces where it is so its followers have a slot from the start
    if (LeadsTeam(*state) || params.relays) {
      out.send = true;
      out.message = MakeMessage(params, state, MessageKind::kPosition, state->target);
    }
  }

  if (at_target && state->hold_ticks > 0) {
    --state->hold_ticks;  // backing off after an aborted move
  } else if (at_target) {
    state->returning = false;
    ControllerOutput decided = out;
    Perception p = Perceive(params, input.sensors);
    if (state->aborted >= 0) {
      // the move just aborted stays blocked for this decision, or the reflex
      // and the planner would trade places forever
      p.blocked[state->aborted] = true;
      state->aborted = -1;
    }
    Decide(params, state, input, p, goal_changed, &decided);
    if (decided.send || !out.send) out = decided;
  } else {
    // safety reflexes between lattice points; both fly back to the coordinate
    // the move started from, which was free.
    // 1. something is closer in the direction of travel than any static
    //    obstacle clear at the last decision can be now (it moved in);
    // 2. something beside (not behind) is within the clearance: another UAV
    //    coming in from a blind spot between the cones.
    const Vec3 delta = state->target - input.position;
    int travel = -1;
    for (int d = 0; d < kDirCount; ++d) {
      if (delta[AxisOf(static_cast<Dir>(d))] * SignOf(static_cast<Dir>(d)) > kEps) travel = d;
    }
    bool abort = false;
    for (int d = 0; d < kDirCount && travel >= 0 && !abort && !state->returning; ++d) {
      const double reading = input.sensors.range_m[d];
      if (!ActiveReading(params, reading)) continue;
      const Dir dir = static_cast<Dir>(d);
      if (d == travel) {
        const double along = delta[AxisOf(dir)] * SignOf(dir);
        abort = reading < params.block_distance_m - (params.step_m - along) - 1e-6;
      } else if (dir != Opposite(static_cast<Dir>(travel))) {
        abort = reading < params.keep_out_m;
      }
    }
    if (abort) {
      state->returning = true;
      state->aborted = static_cast<std::int8_t>(travel);  // blocked at the next decision
      const Vec3 back = state->origin;
      state->origin = state->target;
      state->target = back;
      // deterministic back-off so two UAVs meeting do not retry in lockstep
      state->hold_ticks = static_cast<std::int16_t>(1 + (params.id * 7) % 13);
    }
  }
  // dissolve beacon: the team leader, and every relay once it holds its final
  // slot (or leaves for its own goal), repeats the dissolve message so
  // followers behind a lost packet still learn it
  const bool forwards = LeadsTeam(*state) || (params.relays && (state->goal_reached || params.has_individual_goal));
  if (state->dissolved && forwards && input.time_s >= state->next_beacon_s && !out.send) {
    out.send = true;
    out.message = MakeMessage(params, state, MessageKind::kDissolve, state->target);
    state->next_beacon_s = input.time_s + params.dissolve_repeat_s;
  }

  // heartbeat: a leader that has sent nothing for a while says it is alive
  // (no position: its followers keep their slot, as the paper's NULL asks)
  const bool leads = LeadsTeam(*state) || params.relays;
  if (out.send) {
    state->next_heartbeat_s = input.time_s + params.heartbeat_s;
  } else if (leads && !(state->dissolved && forwards) && input.time_s >= state->next_heartbeat_s) {
    out.send = true;
    out.message = MakeMessage(params, state, MessageKind::kAlive, state->target);
    state->next_heartbeat_s = input.time_s + params.heartbeat_s;
  }

  out.target = state->target;
  out.speed_mps = SpeedFor(params, *state);
  out.leader = state->root ? -1 : state->leader;
  out.mode = state->mode;
  out.in_narrow = state->in_narrow;
  out.dissolved = state->dissolved;
  out.goal_reached = state->goal_reached;
}

}  // namespace triflock::core
