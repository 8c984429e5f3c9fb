// EPBHA: what a UAV does when the way to its goal is blocked
// (docs/algorithm.md §4): the obstacle classes' maneuvers (pass over, back
// out), Bug-style boundary following and the escape rules that keep it from
// looping (hit points, Brent's cycle detection, turning round, the XZ fallback).

#include "controller_internal.hpp"

namespace triflock::core::detail {

namespace {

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
  TRIFLOCK_ASSERT(false);  // d is not in the plane
  return 0;
}

Dir Rotate(const Plane& plane, Dir d, int turns) { return Cyclic(plane, CyclicIndex(plane, d) + turns + 4); }

std::int16_t StepsFor(Real distance_m, Real step_m) {
  // the ceiling of x in [0, 1000], without libm on the decision path (docs/onboard.md)
  const Real x = distance_m / step_m - 1e-6f;
  if (!(x > 0.0f)) return 0;
  if (x >= 1000.0f) return 1000;
  auto n = static_cast<std::int16_t>(x);  // x > 0: truncation is the floor
  if (static_cast<Real>(n) < x) ++n;
  return n;
}

// Boundary following goes on along the other side: the opposite heading.
// (TRIFLOCK_SMALL: two callers.)
TRIFLOCK_SMALL void FlipSide(ControllerState* state) {
  state->side = static_cast<std::int8_t>(-state->side);
  state->heading = Opposite(state->heading);
}

// Boundary following turns round: the other side, the opposite heading,
// once per maneuver (loop detection starts over). (TRIFLOCK_SMALL: two callers.)
TRIFLOCK_SMALL void TurnRound(ControllerState* state) {
  FlipSide(state);
  state->loop_flipped = true;
  state->loop_power = 1;
  state->loop_steps = 0;
}

// Leaves the plane over a partition (medium): climb from `at`.
Decision StartClimb(ControllerState* state, const Plane& plane, Vec3 at) {
  state->maneuver = Maneuver::kClimb;
  state->maneuver_mode = Mode::kAvoidMedium;
  state->climb_min_z = at.z;
  state->counter = 1;
  return Move(UpOf(plane), Mode::kAvoidMedium);
}

// One step of boundary following with the obstacle on side `state->side`
// (docs/algorithm.md, "Boundary following").
Decision FollowStep(const ControllerParams& params, ControllerState* state, const Plane& plane, const Perception& s) {
  const Mode mode = state->maneuver_mode;
  // how far to go on past a corner before turning round it: the clearance
  // plus half a step beyond where the cone lost the corner
  const std::int16_t corner = StepsFor(params.clearance_m + 0.5f * params.step_m, params.step_m);
  const Dir h = state->heading;
  const bool ahead_free = !Blocked(s, h);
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
    if (state->pre_turn > 0 && !Active(s, wall) && !Blocked(s, wall)) {
      state->heading = wall;
      state->seek = seek_steps;
      state->pre_turn = 0;
      return Move(wall, mode);
    }
    // inner corner: what is ahead becomes the obstacle beside us
    for (int turn = 1; turn <= 3; ++turn) {
      const Dir next = Rotate(plane, h, -state->side * turn);
      if (!Blocked(s, next)) {
        state->heading = next;
        state->pre_turn = 0;
        return Move(next, mode);
      }
    }
    return Hover(mode);
  }
  if (Active(s, wall)) {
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
  if (!Blocked(s, wall)) {
    state->heading = wall;
    state->seek = seek_steps;
    return Move(wall, mode);
  }
  return Move(h, mode);
}

// climb (medium): leave the plane until the blocked direction is free, then
// cross: above the obstacle while it is seen below, one sensor range beyond;
// either climbs on while the way is blocked, and goes round when it cannot
ManeuverStep ClimbStep(const ControllerParams& params, ControllerState* state, const Plane& plane,
                       const Perception& s, const Vec3& at, const Vec3& goal) {
  const Dir climb = UpOf(plane);
  const bool crossing = state->maneuver == Maneuver::kCross;
  const std::int16_t range_steps = StepsFor(params.sensor_range_m, params.step_m);
  if (crossing) {
    const Dir back_down = Opposite(climb);  // toward the held coordinate
    if (Active(s, back_down)) {
      state->commit = range_steps;  // still above the obstacle
    } else if (state->commit > 0) {
      --state->commit;
    }
    if (state->commit <= 0) {
      ResetManeuver(state);
      return {true, {}};  // crossed: plan normally, which returns to the held coordinate
    }
    if (!Blocked(s, state->heading)) return {false, Move(state->heading, Mode::kAvoidMedium)};
  } else {
    const bool high_enough = plane.n != 2 || at.z >= state->climb_min_z - kEps;
    if (!Blocked(s, state->blocked) && high_enough) {
      state->maneuver = Maneuver::kCross;
      state->heading = state->blocked;
      state->commit = range_steps;
      return {false, Move(state->heading, state->maneuver_mode)};
    }
  }
  if (!Blocked(s, climb) && state->counter < kMaxClimbSteps) {
    state->maneuver = Maneuver::kClimb;
    ++state->counter;
    return {false, Move(climb, crossing ? Mode::kAvoidMedium : state->maneuver_mode)};
  }
  if (!crossing) state->climb_failed = true;  // no way over
  return {false, StartFollow(params, state, plane, s, at, goal, crossing ? state->heading : state->blocked,
                             Mode::kAvoidMedium, true)};
}

// back out (hard): diagonally out of the pocket, then over its lid or round it
Decision BackOutStep(const ControllerParams& params, ControllerState* state, const Plane& plane, const Perception& s,
                     const Vec3& at, const Vec3& goal, Mode cls) {
  // out of the pocket once nothing in the plane is seen any more (a lower
  // altitude that only hides the lid does not count)
  if ((cls == Mode::kCruise && state->counter >= 2) || state->counter >= kMaxBackOutSteps) {
    // out: pass over the box (above its lid) when the way up is open,
    // else go round it (below)
    const Dir up = UpOf(plane);
    if (plane.n == 2 && !Blocked(s, up)) {
      state->maneuver = Maneuver::kClimb;
      state->counter = 1;
      return Move(up, Mode::kAvoidHard);
    }
  } else {
    // diagonal: alternate backward with sideways (toward the goal's side
    // first) or, when both sides are closed, downward (the plane's negative
    // normal: -z in XY); boxed in, go round (below)
    const bool even = (state->counter & 1) == 0;
    ++state->counter;
    const Dir back = Opposite(state->blocked);
    const Dir side = state->heading;
    const Dir down = DirOf(plane.n, false);
    const Dir order[4] = {even ? back : side, even ? side : Opposite(side), even ? Opposite(side) : down,
                          even ? down : back};
    for (const Dir d : order) {
      if (!Blocked(s, d) && d != state->blocked) return Move(d, Mode::kAvoidHard);
    }
  }
  return StartFollow(params, state, plane, s, at, goal, state->blocked, Mode::kAvoidHard, true);
}

// Planning memory (docs/algorithm.md §12): boundary following with a fixed goal
// has met an arena face (the obstacle reaches across the arena); once it has
// met the opposite face too at this altitude, the plane is blocked whole there
// and the UAV tries the lowest, then the highest altitude it can fly at (under
// a hanging slab, over a partition the climb could not pass). True when the
// maneuver ends for the new altitude.
bool BlockedWholeAtThisAltitude(const ControllerParams& params, ControllerState* state, const Plane& plane,
                                const Perception& s, const Vec3& at) {
  const Dir d = state->heading;
  if (!Blocked(s, d) || AxisOf(d) == plane.n) return false;
  const int axis = AxisOf(d);
  const Real face = SignOf(d) > 0.0f ? params.arena_max[axis] : params.arena_min[axis];
  if (Abs(face - at[axis]) > params.block_distance_m + params.step_m) return false;
  LayerSearch& layers = params.workspace->layers;
  const std::int32_t goal = state->dissolved ? -2 : state->waypoint;
  if (layers.waypoint != goal) layers = LayerSearch{goal};
  // the first face met at this altitude is remembered (following goes on as
  // without memory: round the corner, over, or back along the obstacle)
  if (!layers.face_met) {
    layers.face_met = true;
    layers.face = static_cast<std::int8_t>(d);
    return false;
  }
  // the same face again: the other side has not been reached yet
  if (static_cast<int>(d) != static_cast<int>(Opposite(static_cast<Dir>(layers.face)))) return false;
  if (layers.lowest_tried && layers.highest_tried) return false;
  const bool lowest = !layers.lowest_tried;
  (lowest ? layers.lowest_tried : layers.highest_tried) = true;
  layers.face_met = false;
  StartOver(state, kHuge);
  // the lowest (highest) altitude at which the floor (the arena's ceiling) is
  // out of the sensors' range, so that it does not make every obstacle met
  // there one of class hard; what stands on the floor below it the sensors
  // block as usual
  const Real margin = params.sensor_range_m + params.step_m;
  state->hold_z = lowest ? params.arena_min.z + margin : params.arena_max.z - margin;
  return true;
}

// following: the rules that end it, turn it round or hand over to a climb
// (docs/algorithm.md §4 "No livelock", §5 "The other way round"), then a step
ManeuverStep FollowManeuver(const ControllerParams& params, ControllerState* state, const Plane& plane,
                            const Perception& s, const Vec3& at, const Vec3& goal, bool is_slot, Mode cls, Real cost,
                            Real held, bool off_hold, GreedyMoves* moves) {
  const GreedyMoves& greedy = Greedy(params, plane, s, at, goal, moves);
  if ((greedy.found && cost < PlaneCost(plane, state->hit_point, goal) - kEps) || !greedy.any) {
    ResetManeuver(state);  // closer than where the obstacle was met: leave it
    return {true, {}};
  }
  // a follower close to its slot settles for it: the residual is formation
  // error, and the slot moves on with the leader anyway
  if (is_slot && !state->dissolved && WithinSpacing(params, at, goal)) {
    ResetManeuver(state);
    return {false, Hover(Mode::kWait)};
  }
  // how far a follower follows from where it met the obstacle. Before the
  // dissolve, four spacings: it follows nothing farther (two followers
  // following each other drift off together), and plain cost descent takes
  // over. After it the slot is fixed: one that has followed an obstacle more
  // than eight spacings without getting closer has likely taken the long way
  // round (toward a dead end or along the arena's faces); it turns and tries
  // the other way, once
  if (is_slot && (!state->dissolved || !state->loop_flipped)) {
    const Vec3 away = at - state->hit_point;
    const Real reach2 = state->dissolved ? 64.0f : 16.0f;  // (eight or four spacings, squared)
    if (Dot(away, away) > reach2 * params.spacing_m * params.spacing_m) {
      if (state->dissolved) {
        TurnRound(state);
      } else {
        StartOver(state, cost);
        return {true, {}};
      }
    }
  }
  // a closed loop without getting closer (Brent's cycle detection, O(1)
  // memory): the obstacle has been circled, or it moves with us (another
  // UAV). With a fixed goal (the team leader, or anyone after the
  // dissolve) the UAV tries the other way round once; after that, or for a
  // follower whose slot moves, plain cost descent takes over from here.
  int on_mark = 0;  // axes on which the UAV is at the loop mark, to kEps
  while (on_mark < 3 && Abs(at[on_mark] - state->loop_mark[on_mark]) < kEps) ++on_mark;
  if (on_mark == 3) {
    const bool static_goal = LeadsTeam(*state) || state->dissolved;
    if (static_goal && !state->loop_flipped) {
      TurnRound(state);
      state->hit_point = at;
    } else {
      StartOver(state, cost);
      return {true, {}};
    }
  } else if (++state->loop_steps >= state->loop_power) {
    state->loop_mark = at;
    state->loop_power = state->loop_power < (1 << 20) ? state->loop_power * 2 : state->loop_power;
    state->loop_steps = 0;
  }
  if (params.workspace && !is_slot && plane.n == 2 && (LeadsTeam(*state) || state->dissolved) &&
      BlockedWholeAtThisAltitude(params, state, plane, s, at)) {
    return {true, {}};
  }
  // out of the plane after a climb that failed: return to the held coordinate first
  if (off_hold) {
    const Dir toward = DirOf(plane.n, held > at[plane.n]);
    if (!Blocked(s, toward)) return {false, Move(toward, state->maneuver_mode)};
  }
  // a partition (Pi / Gamma): the obstacle closes in on two sides while the
  // way out of the plane is free -> pass over it (medium), once per maneuver
  if (cls == Mode::kAvoidMedium && !state->climb_failed && Blocked(s, state->heading) &&
      Active(s, Rotate(plane, state->heading, state->side)) && !Blocked(s, UpOf(plane)) &&
      state->maneuver_mode != Mode::kAvoidHard) {
    return {false, StartClimb(state, plane, at)};
  }
  if (++state->counter > kMaxFollowSteps) {
    // this side has not led closer: try the other one from here (loop
    // detection goes on: unlike TurnRound this is no closed loop)
    FlipSide(state);
    state->hit_point = at;
    state->counter = 0;
  }
  return {false, FollowStep(params, state, plane, s)};
}

}  // namespace

Decision StartFollow(const ControllerParams& params, ControllerState* state, const Plane& plane,
                     const Perception& s, const Vec3& at, const Vec3& goal, Dir blocked, Mode mode, bool keep_hit) {
  // side-step toward the goal's side; a follower turns toward its leader's
  // side first: the leader got through, so its side is known to be open
  const int axis = AxisOf(Rotate(plane, blocked, 1));
  Real lateral = goal[axis] - at[axis];
  if (!LeadsTeam(*state) && state->has_leader_position) {
    const Real to_leader = state->leader_position.ToVec3()[axis] - at[axis];
    if (Abs(to_leader) >= params.step_m * 0.5f) lateral = to_leader;
  }
  Dir first = DirOf(axis, true);
  if (lateral < -params.step_m * 0.5f) first = DirOf(axis, false);
  Dir heading = first;
  if (Blocked(s, heading)) heading = Opposite(first);
  state->maneuver = Maneuver::kFollow;
  state->maneuver_mode = AvoidClass(mode);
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
  state->commit = leads ? StepsFor(params.spacing_m * 0.5f, params.step_m) : 0;
  if (Blocked(s, heading)) {
    // boxed in on both sides: back away along the blocked direction's opposite
    const Dir back = Opposite(blocked);
    if (!Blocked(s, back)) {
      state->heading = back;
      state->side = 1;  // keep the obstacle on the counter-clockwise side
      state->commit = 0;
      return Move(back, state->maneuver_mode);
    }
    return Hover(state->maneuver_mode);
  }
  return Move(heading, state->maneuver_mode);
}

ManeuverStep StepManeuver(const ControllerParams& params, ControllerState* state, const Plane& plane,
                          const Perception& s, const Vec3& at, const Vec3& goal, bool is_slot, Mode cls, Real cost,
                          Real held, bool off_hold, GreedyMoves* moves) {
  switch (state->maneuver) {
    case Maneuver::kClimb:
    case Maneuver::kCross: return ClimbStep(params, state, plane, s, at, goal);
    case Maneuver::kBackOut: return {false, BackOutStep(params, state, plane, s, at, goal, cls)};
    case Maneuver::kFollow:
      return FollowManeuver(params, state, plane, s, at, goal, is_slot, cls, cost, held, off_hold, moves);
    case Maneuver::kNone: break;
  }
  TRIFLOCK_ASSERT(state->maneuver == Maneuver::kNone);
  return {true, {}};
}

Decision StartManeuver(const ControllerParams& params, ControllerState* state, const Plane& plane,
                       const Perception& s, const Vec3& at, const Vec3& goal, bool is_slot, Mode cls, Dir blocked) {
  if (cls == Mode::kAvoidHard) {
    state->maneuver = Maneuver::kBackOut;
    state->maneuver_mode = Mode::kAvoidHard;
    state->blocked = blocked;
    state->hit_point = at;
    state->counter = 0;
    // passing over afterwards must clear the lid seen now
    const int top = static_cast<int>(Dir::kTop);
    state->climb_min_z = s.active[top] ? at.z + s.reading[top] + params.block_distance_m : at.z;
    // the sideways part of the diagonal goes toward the goal's side
    const int axis = AxisOf(Rotate(plane, blocked, 1));
    state->heading = DirOf(axis, goal[axis] - at[axis] >= 0.0f);
    if (Blocked(s, state->heading)) state->heading = Opposite(state->heading);
    // the back-out's first step, as Plan would take it now that it runs
    // (only the settling of a dissolved follower comes first)
    if (MaySettle(*state, is_slot) && SettleAtSlot(params, state, at, goal)) return Hover(Mode::kDone);
    return BackOutStep(params, state, plane, s, at, goal, cls);
  }
  // (Classify gives only the four classes)
  TRIFLOCK_ASSERT(cls == Mode::kCruise || cls == Mode::kAvoidEasy || cls == Mode::kAvoidMedium);
  // medium: pass over (climb) when the way out of the plane is open, else go round
  if (cls == Mode::kAvoidMedium && !Blocked(s, UpOf(plane))) {
    state->blocked = blocked;
    state->hit_point = at;
    return StartClimb(state, plane, at);
  }
  // go round: boundary following, as easy (cruise) or medium (StartFollow's AvoidClass)
  return StartFollow(params, state, plane, s, at, goal, blocked, cls);
}

Decision StartPlaneFallback(ControllerState* state, Vec3 at) {
  // a fixed goal that the YZ search (x held) has not got closer to for
  // kPlaneStall decisions: the way on is out of the plane (e.g. a ceiling over
  // the goal's x with its opening elsewhere in x); search the XZ plane
  // through this y instead (it lasts while it avoids or gets closer)
  StartOver(state, kHuge);
  state->phase = Phase::kXZ;
  state->hold_x = at.y;
  return Hover(Mode::kAvoidHard);
}

}  // namespace triflock::core::detail
