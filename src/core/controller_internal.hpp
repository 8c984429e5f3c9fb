// Private to the controller core: what its concept files share (docs/algorithm.md
// names the concepts and the file that holds each).
//   planner.cpp     grid making, cost estimation, the search phases (§3)
//   epbha.cpp       obstacle classes, the maneuvers, boundary following, escape rules (§4)
//   follower.cpp    the slot goal, wait / boost, the dissolve, tree repair (§5, §6)
//   message.cpp     the wire format, the inbox (§5)
//   controller.cpp  ControllerStep, composing them
// The rules every tick or decision runs are `inline` here, in their concept's
// section (the planner's GreedyMove and ChoosePhase, the follower's CurrentGoal
// and Boost, the messages' MakeMessage and SendBeacons): the core is a static
// library built without link-time optimisation, and a call from one file into
// another costs more than such a rule (tools/controller-instructions.sh).
#pragma once

#include <cstdint>

#include "triflock/core/assert.hpp"
#include "triflock/core/controller.hpp"

// A function of the decision path with one caller, defined in another file of
// the core: built as one unit (the target's port), it is inlined into its caller.
#if defined(TRIFLOCK_CORE_ONE_UNIT)
#define TRIFLOCK_ONCE [[gnu::always_inline]] inline
#else
#define TRIFLOCK_ONCE
#endif
// A small function of the decision path with several callers: built as one
// unit (Release) it is inlined; otherwise it keeps one out-of-line copy (built
// for size, the inliner copies it into every caller that has room left, which
// costs flash: docs/firmware.md, "Sizes").
#if defined(TRIFLOCK_CORE_ONE_UNIT)
#define TRIFLOCK_SMALL inline
#else
#define TRIFLOCK_SMALL [[gnu::noinline]] inline
#endif
// The planning map's search loop, the most a decision can cost: built for size
// (-Os) it is still compiled for speed, about a tenth off the worst decision
// for no more flash (docs/onboard.md, "What a decision costs on the target").
#if defined(__OPTIMIZE_SIZE__) && defined(__GNUC__) && !defined(__clang__)
#define TRIFLOCK_HOT [[gnu::optimize("O2")]]
#else
#define TRIFLOCK_HOT
#endif

// The decision path passes its vectors (the UAV's coordinate, its goal) by
// const reference where that measures smaller: by value a vector is three
// float registers loaded for every call not inlined, and built for size many
// calls are not (about a kilobyte of flash: docs/firmware.md, "Sizes"). What
// is passed so is a copy no rule writes during the decision (Decide's `at`
// and `goal`) or a field the callee only reads.

namespace triflock::core::detail {

inline constexpr Real kHuge = 3e38f;  // no cost yet (float's largest is 3.4e38)
inline constexpr Real kEps = 1e-4f;  // m (or a cost): float rounding at arena scale is ~1e-6

// limits of the EPBHA maneuvers, in decisions (lattice steps)
inline constexpr std::int16_t kMaxClimbSteps = 400;
inline constexpr std::int16_t kMaxBackOutSteps = 60;
inline constexpr std::int16_t kMaxFollowSteps = 3000;  // then the follow side flips
inline constexpr std::int32_t kStallLimit = 600;       // decisions without progress before a forced follow
inline constexpr std::int32_t kPlaneStall = 400;       // YZ decisions without progress before the XZ fallback
inline constexpr std::int32_t kSettleStall = 60;       // decisions without progress before a dissolved follower settles
inline constexpr std::int16_t kNarrowExitSteps = 10;   // decisions out of a passage before leaving the layer

// ---------------------------------------------------------------- planner
// One search plane: in-plane axes a, b and the normal axis n.
struct Plane {
  int a;
  int b;
  int n;
  Real wa;
  Real wb;
};

TRIFLOCK_SMALL Plane PlaneOf(Phase phase, const ControllerParams& p) {
  if (phase == Phase::kXY) return {0, 1, 2, p.weights[0], p.weights[1]};
  if (phase == Phase::kXZ) return {0, 2, 1, p.weights[0], p.weights[2]};
  TRIFLOCK_ASSERT(phase == Phase::kYZ);
  return {1, 2, 0, p.weights[1], p.weights[2]};
}

inline bool InPlane(const Plane& plane, Dir d) { return AxisOf(d) != plane.n; }

// The way out of the plane that passes over an obstacle: +z from the XY
// plane, -x from the YZ plane, -y from the XZ plane (toward the held
// coordinate: Opposite(UpOf(plane))).
inline Dir UpOf(const Plane& plane) { return DirOf(plane.n, plane.n == 2); }

TRIFLOCK_SMALL Real PlaneCost(const Plane& plane, const Vec3& at, const Vec3& goal) {
  return plane.wa * Abs(goal[plane.a] - at[plane.a]) + plane.wb * Abs(goal[plane.b] - at[plane.b]);
}

struct Perception {
  bool active[kDirCount];
  bool blocked[kDirCount];
  Real reading[kDirCount];
  unsigned active_mask;  // bit d: active[d], set with it in Perceive (for rules that ask of all six at once)
};

// A reading is active when it is a number within range (a NaN is not: a
// faulty reading degrades to "nothing"; ControllerStep counts it).
inline bool ActiveReading(const ControllerParams& params, Real r) {
  return r >= 0.0f && r <= params.sensor_range_m;
}

inline Perception Perceive(const ControllerParams& params, const SensorReadings& sensors) {
  Perception out;  // (every field set below: no zeroing first, a call of memset on the target)
  out.active_mask = 0;
  for (int d = 0; d < kDirCount; ++d) {
    const Real r = sensors.range_m[d];
    out.active[d] = ActiveReading(params, r);
    out.active_mask |= static_cast<unsigned>(out.active[d]) << d;
    out.reading[d] = out.active[d] ? r : kNoReading;
    // (a reading at the block distance, to kEps, is not blocked: the clearance's own geometry puts
    // a UAV centred in a gap exactly there, and float rounding must not decide it)
    out.blocked[d] = out.active[d] && out.reading[d] < params.block_distance_m - kEps;
  }
  return out;
}

inline bool Blocked(const Perception& s, Dir d) {
  TRIFLOCK_ASSERT(static_cast<int>(d) < kDirCount);
  return s.blocked[static_cast<int>(d)];
}
inline bool Active(const Perception& s, Dir d) {
  TRIFLOCK_ASSERT(static_cast<int>(d) < kDirCount);
  return s.active[static_cast<int>(d)];
}

struct Decision {
  bool move = false;
  Dir dir = Dir::kFront;
  Mode mode = Mode::kCruise;
};

inline Decision Move(Dir d, Mode mode) { return {true, d, mode}; }
inline Decision Hover(Mode mode) { return {false, Dir::kFront, mode}; }

// Ends the maneuver in progress (none runs afterwards).
inline void ResetManeuver(ControllerState* state) {
  state->maneuver = Maneuver::kNone;
  state->seek = 0;
  state->climb_failed = false;
  state->loop_flipped = false;
  state->counter = 0;
  state->commit = 0;
  state->pre_turn = 0;
}

// Ends the maneuver in progress and starts the progress count of the
// no-livelock rule afresh from `best_cost` (docs/algorithm.md §4).
TRIFLOCK_SMALL void StartOver(ControllerState* state, Real best_cost) {
  ResetManeuver(state);
  state->best_cost = best_cost;
  state->stall = 0;
}

// The best cost-reducing free in-plane move, in the fixed tie order. Also
// reports whether any move reduces the cost and the best one ignoring sensors.
inline bool GreedyMove(const ControllerParams& params, const Plane& plane, const Perception& s, const Vec3& at,
                       const Vec3& goal, Dir* best, bool* any_candidate, Dir* best_any) {
  // PlaneCost at each in-plane neighbour `at + step * UnitOf(d)`, term by term: a move
  // adds +-step on one in-plane axis and +0 on the others, so only that axis's term
  // changes (the same floats, bit for bit, as PlaneCost of the moved point; every
  // decision runs this up to three times)
  const Real ga = goal[plane.a], pa = at[plane.a];
  const Real gb = goal[plane.b], pb = at[plane.b];
  const Real ta = plane.wa * Abs(ga - pa);
  const Real tb = plane.wb * Abs(gb - pb);
  const Real here = ta + tb;
  const Real step = params.step_m;
  // the fixed tie order is the order of Dir: plane.a < plane.b, each axis + then -
  TRIFLOCK_ASSERT(plane.a < plane.b);
  const Real costs[4] = {plane.wa * Abs(ga - (pa + step)) + tb, plane.wa * Abs(ga - (pa + -step)) + tb,
                         ta + plane.wb * Abs(gb - (pb + step)), ta + plane.wb * Abs(gb - (pb + -step))};
  const int first[2] = {2 * plane.a, 2 * plane.b};
  // a move is better than the best so far when it costs kEps less: the bars are
  // the best costs less kEps (the best starts at here - kEps)
  const Real start_bar = (here - kEps) - kEps;
  Real free_bar = start_bar;
  Real any_bar = start_bar;
  bool found = false;
  bool any = false;
  Dir best_free_dir = Dir::kFront;
  Dir best_any_dir = Dir::kFront;
  for (int k = 0; k < 4; ++k) {
    const int d = first[k >> 1] + (k & 1);
    const Real cost = costs[k];
    if (cost < any_bar) {
      any_bar = cost - kEps;
      best_any_dir = static_cast<Dir>(d);
      any = true;
    }
    if (!s.blocked[d] && cost < free_bar) {
      free_bar = cost - kEps;
      best_free_dir = static_cast<Dir>(d);
      found = true;
    }
  }
  *any_candidate = any;
  if (any) *best_any = best_any_dir;
  if (found) *best = best_free_dir;
  return found;
}

// GreedyMove's results in the decision's search plane, computed the first time
// a rule asks (Plan, the trail, boundary following) and kept: within one
// decision the perception, the position and the goal stay the same.
struct GreedyMoves {
  bool known = false;
  bool found = false;  // GreedyMove's result: a free move lowers the cost
  bool any = false;
  Dir best = Dir::kFront;
  Dir best_any = Dir::kFront;
};
// (TRIFLOCK_SMALL: Plan, the trail and boundary following ask.)
TRIFLOCK_SMALL const GreedyMoves& Greedy(const ControllerParams& params, const Plane& plane, const Perception& s,
                                         const Vec3& at, const Vec3& goal, GreedyMoves* moves) {
  if (!moves->known) {
    moves->found = GreedyMove(params, plane, s, at, goal, &moves->best, &moves->any, &moves->best_any);
    moves->known = true;
  }
  return *moves;
}

// The search phase for a UAV at `at` flying to `goal` (docs/algorithm.md §3),
// with its progress bookkeeping; sets *plane to the phase's search plane and
// *reached when the goal is reached in both planes. (Inline: every decision
// runs it. Always: it has one caller, and built for size the inliner may leave
// an out-of-line copy, 450 bytes more.)
[[gnu::always_inline]] inline Phase ChoosePhase(const ControllerParams& params, ControllerState* state,
                                                const Perception& s, Vec3 at, Vec3 goal, bool goal_changed,
                                                bool is_slot, bool* reached, Plane* plane) {
  // phases: XY search until within accuracy in XY, then YZ search
  const Real dx = goal.x - at.x;
  const Real dy = goal.y - at.y;
  const Real dz = goal.z - at.z;
  const Real acc2 = params.accuracy_m * params.accuracy_m;
  // a search is done within accuracy once it cannot get closer: the XY search
  // goes on to the lattice x nearest the goal's (the YZ search holds x), the
  // YZ search to the nearest lattice (y, z), unless the way there is blocked.
  // So a follower sits exactly on its slot and errors do not add up a tree.
  const Real half_step = 0.5f * params.step_m;
  const bool x_settled = Abs(dx) <= half_step + kEps || Blocked(s, DirOf(0, dx > 0.0f));
  auto done_in = [&](Phase ph, Real dist2) {
    if (dist2 > acc2) return false;
    if (ph == Phase::kXY) return x_settled;
    GreedyMoves moves;
    return !Greedy(params, PlaneOf(ph, params), s, at, goal, &moves).found;
  };
  const bool xy_done = done_in(Phase::kXY, dx * dx + dy * dy);
  // (the YZ search's test, a greedy move, only where its answer counts: the goal
  // is reached in both planes, or a fixed goal's YZ search may go back to settle
  // x, below; a follower flying its XY search never asks)
  const bool yz_counts = xy_done || (state->phase == Phase::kYZ && !goal_changed && params.workspace && !is_slot &&
                                     state->maneuver == Maneuver::kNone);
  const bool yz_done = yz_counts && done_in(Phase::kYZ, dy * dy + dz * dz);
  // the YZ search holds x: it lasts while x stays within accuracy of the goal
  // (or a YZ maneuver has left the plane on purpose), so its own sideways
  // moves do not send it back to the XY search
  // With memory, a fixed goal's YZ search that is done while x is not yet
  // settled (the way along x was blocked when it began: another UAV) goes back
  // to settle x, instead of hovering for good a step from the goal
  // (docs/algorithm.md §3). (A slot moves with its leader: not there.)
  const bool unsettled =
      params.workspace && !is_slot && yz_done && !xy_done && state->maneuver == Maneuver::kNone;
  const bool keep_yz = state->phase == Phase::kYZ && !goal_changed && !unsettled &&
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

  // progress bookkeeping for the no-livelock rule
  *plane = PlaneOf(phase, params);
  const Real cost = PlaneCost(*plane, at, goal);
  if (goal_changed) {
    state->best_cost = cost;
    state->stall = 0;
  } else if (cost < state->best_cost - kEps) {
    state->best_cost = cost;
    state->stall = 0;
  } else {
    ++state->stall;
  }
  *reached = xy_done && yz_done;
  return phase;
}

// The search plane's decision for a UAV standing on a lattice coordinate
// (`cls`: Classify's for the plane, below).
TRIFLOCK_ONCE
Decision Plan(const ControllerParams& params, ControllerState* state, const Plane& plane, const Perception& s,
              Mode cls, Vec3 at, Vec3 goal, bool is_slot);

// ---------------------------------------------------------------- EPBHA
// Obstacle class of the active sensors in the search plane (docs/algorithm.md §4).
inline Mode Classify(const Plane& plane, const Perception& s) {
  const unsigned normal_dirs = 3u << (2 * plane.n);  // the two directions along the plane's normal
  const unsigned in_plane = s.active_mask & ~normal_dirs;
  if (in_plane == 0) return Mode::kCruise;  // nothing, or only a floor / ceiling beside the plane
  if (s.active_mask & normal_dirs) return Mode::kAvoidHard;
  if (in_plane & (in_plane - 1)) return Mode::kAvoidMedium;  // two or more
  return Mode::kAvoidEasy;
}

// The class a maneuver flies under: an obstacle seen only beside the plane is easy.
inline Mode AvoidClass(Mode cls) { return cls == Mode::kCruise ? Mode::kAvoidEasy : cls; }


// What the maneuver in progress does at this decision (state->maneuver is
// not kNone). `done` (maneuver left) means: plan as if there were none.
struct ManeuverStep {
  bool done = false;
  Decision decision;
};
// `cls`: Classify's; `cost`: PlaneCost at `at`; `held`: the held coordinate of
// the phase, `off_hold`: the UAV is off it; `moves`: the decision's greedy moves (Plan).
ManeuverStep StepManeuver(const ControllerParams& params, ControllerState* state, const Plane& plane,
                          const Perception& s, const Vec3& at, const Vec3& goal, bool is_slot, Mode cls, Real cost,
                          Real held, bool off_hold, GreedyMoves* moves);

// No free move lowers the cost toward the goal: start the maneuver of the
// obstacle class `cls` against `blocked` (the best move ignoring sensors).
Decision StartManeuver(const ControllerParams& params, ControllerState* state, const Plane& plane,
                       const Perception& s, const Vec3& at, const Vec3& goal, bool is_slot, Mode cls, Dir blocked);

// Starts Bug-style boundary following of the obstacle that blocks `blocked`,
// a maneuver of the obstacle class `mode` (AvoidClass's: cruise follows as easy).
Decision StartFollow(const ControllerParams& params, ControllerState* state, const Plane& plane,
                     const Perception& s, const Vec3& at, const Vec3& goal, Dir blocked, Mode mode,
                     bool keep_hit = false);

// Escape rule: a fixed goal whose YZ search has made no progress for
// kPlaneStall decisions is searched in the XZ plane (docs/algorithm.md §4).
Decision StartPlaneFallback(ControllerState* state, Vec3 at);

// ---------------------------------------------------------------- follower
// The whole team's leader: UAV 0, or the follower promoted when it failed.
inline bool LeadsTeam(const ControllerState& state) { return state.root; }

// The slot rule (public as core::SlotOffsetTo; docs/algorithm.md §6).
inline Vec3 SlotOffsetRule(const ControllerParams& params, std::int32_t leader) {
  if (leader == params.leader || leader < 0 || !params.team_slots) return params.slot_offset;
  TRIFLOCK_ASSERT(params.id - params.team_first >= 0 && params.id - params.team_first < params.count);
  TRIFLOCK_ASSERT(leader - params.team_first >= 0 && leader - params.team_first < params.count);
  return params.team_slots[params.id - params.team_first] - params.team_slots[leader - params.team_first];
}

// The point this UAV is flying to, if it has one: a team leader's waypoint, an
// individual goal after the dissolve, else the slot behind its leader.
inline bool CurrentGoal(const ControllerParams& params, const ControllerState& state, Vec3* goal, bool* is_slot) {
  *is_slot = false;
  if (LeadsTeam(state)) {
    if (!state.dissolved) {
      if (params.waypoint_count <= 0) return false;
      TRIFLOCK_ASSERT(state.waypoint >= 0 && state.waypoint < params.waypoint_count);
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
  *goal = state.leader_position.ToVec3() + SlotOffsetRule(params, state.leader);
  *is_slot = true;
  return true;
}

// Within one spacing (I_d) of its slot: close enough for a follower to settle
// for it (the residual is formation error).
inline bool WithinSpacing(const ControllerParams& params, Vec3 at, Vec3 slot) {
  const Vec3 delta = slot - at;
  return Dot(delta, delta) <= params.spacing_m * params.spacing_m;
}

// After the dissolve a follower that has been avoiding within a spacing of its
// held slot for kSettleStall decisions without getting closer holds where it
// is (docs/algorithm.md §5, "Held slots against obstacles"). True when it settles.
bool SettleAtSlot(const ControllerParams& params, ControllerState* state, Vec3 at, Vec3 slot);
inline bool MaySettle(const ControllerState& state, bool is_slot) {
  return is_slot && state.dissolved && state.maneuver != Maneuver::kNone && state.stall >= kSettleStall;
}

// Followers catch up at boosted speed when away from their slot; with planning
// memory after the dissolve too, to the slot they hold (docs/algorithm.md §5).
inline void Boost(const ControllerParams& params, ControllerState* state, Vec3 at, Vec3 goal, bool is_slot,
                  Decision* decision) {
  state->boosting = false;
  if (is_slot && decision->move && (!state->dissolved || params.workspace)) {
    const Vec3 delta = goal - at;
    if (Dot(delta, delta) > params.slot_tolerance_m * params.slot_tolerance_m) {
      state->boosting = true;
      if (decision->mode == Mode::kCruise) decision->mode = Mode::kBoost;
    }
  }
}

// The leader has been silent past the timeout: repair the tree (docs/algorithm.md §6).
void Repair(const ControllerParams& params, ControllerState* state, Real now);

// ---------------------------------------------------------------- trail
// The leader's trail (trail.cpp, docs/algorithm.md §12), in the UAV's ControllerWorkspace.
inline constexpr Real kTrailSpacingM = 0.5f;  // a position closer than this to the newest is not recorded
// a position closer than this to an older one cuts the loop between them; below
// the 0.4 m two positions on either side of the thinnest wall are apart (0.1 m
// plus the 0.15 m keep-out each side), so the cut never crosses a wall
inline constexpr Real kTrailLoopM = 0.3f;
inline constexpr std::int16_t kTrailWait = 40;  // decisions to reach the next position before the slot rules take over
inline constexpr Real kTrailReachSpacings = 2.0f;  // a trail whose nearest position is farther (in I_d) is lost
// decisions a move the in-flight reflex turned back stays blocked (planning memory)
inline constexpr std::int16_t kReflexMemory = 25;
// seconds a move turned back stays blocked at the place it was turned back
inline constexpr Real kReflexPlaceS = 60.0f;

Vec3 TrailPoint(const Trail& t, int k);
void TrailClear(Trail* t);
// Records a position the leader flew through (or commanded, free at its decision).
void TrailRecord(Trail* t, Vec3 p);
// A follower blocked on the way to its slot retraces the trail: true when the
// trail decides this decision (*out), false when the slot rules decide
// (`moves`: the decision's greedy moves toward the slot, Plan's).
TRIFLOCK_ONCE
bool TrailStep(const ControllerParams& params, ControllerState* state, const Plane& plane, const Perception& s,
               const Vec3& at, const Vec3& slot, Mode cls, GreedyMoves* moves, Decision* out);

// ---------------------------------------------------------------- planning map
// The planning map (plan_map.cpp, docs/algorithm.md §12), in the UAV's ControllerWorkspace.
inline constexpr std::int32_t kMapStall = 50;        // decisions without progress before the map takes over
inline constexpr std::int16_t kMapNoBest = 200;      // ... or decisions without flying nearer than ever
inline constexpr std::uint8_t kProbeLook = 5;       // steps up a probe first looks for a plate
inline constexpr std::uint8_t kOpeningRun = 6;      // decisions under a plate before a quiet upward sensor is an opening
inline constexpr float kMapProgressM = 0.05f;        // m, nearer than ever by at least this
inline constexpr Real kMapNearSpacings = 3.0f;       // spacings from its slot within which a dissolved follower's map waits
inline constexpr Real kMapCellM = 0.5f;              // m, a cell's side (rounded to whole lattice steps)
inline constexpr Real kMapWindowM = 4.0f;            // m, margin of a window round the UAV and its goal
inline constexpr int kMapBudget = 32;                // cells expanded a decision
inline constexpr std::int16_t kMapRest = 300;         // decisions to the reactive rules after the map gave up
inline constexpr std::int16_t kMapRestNever = 32000;  // ... when no grid fits the workspace
inline constexpr std::uint32_t kMapMaxDecisions = 6000;  // decisions one engagement may last
inline constexpr std::int16_t kMapHold = 25;          // decisions to wait for a cell flown through to clear

// Something seen overhead that is not the arena's top face: a plate
// (docs/algorithm.md §12, "Under a plate"). (TRIFLOCK_SMALL: the trail and the map ask.)
TRIFLOCK_SMALL bool PlateOver(const ControllerParams& params, const Perception& s, const Vec3& at) {
  const int top = static_cast<int>(Dir::kTop);
  return s.active[top] && at.z + s.reading[top] < params.arena_max.z - params.step_m;
}

// The axis move toward `to` that is free and goes furthest (an axis counts
// while more than half a step of it is left); false when none (the trail and
// the map fly to points this way; TRIFLOCK_SMALL: one copy for both).
TRIFLOCK_SMALL bool MoveToward(const ControllerParams& params, const Perception& s, const Vec3& at, const Vec3& to,
                               Dir* dir) {
  Real longest = 0.5f * params.step_m + kEps;
  bool found = false;
  for (int axis = 0; axis < 3; ++axis) {
    const Real left = to[axis] - at[axis];
    const Dir d = DirOf(axis, left > 0.0f);
    if (Abs(left) > longest && !Blocked(s, d)) {
      longest = Abs(left);
      *dir = d;
      found = true;
    }
  }
  return found;
}

// A UAV that plans for itself (not on a slot): true when the map decides this
// decision (*out), false when the reactive rules do.
// `may_prove`: a failed search may prove the goal unreachable (not a
// follower's slot, which may lie in or against an obstacle: SettleAtSlot).
bool MapStep(const ControllerParams& params, ControllerState* state, const Perception& s, const Vec3& at,
             const Vec3& goal, Mode cls, bool may_prove, Decision* out);

// ---------------------------------------------------------------- messages
// Sends a message of `kind` this tick (out->send, out->message), from the
// coordinate this UAV flies to, state->target. (TRIFLOCK_SMALL: four callers,
// each with the whole message to write.)
TRIFLOCK_SMALL void MakeMessage(const ControllerParams& params, ControllerState* state, MessageKind kind,
                                ControllerOutput* out) {
  out->send = true;
  Message& m = out->message;
  m.kind = kind;
  m.sender = static_cast<std::uint32_t>(params.id);
  m.sequence = state->sequence++;
  m.flags = state->root ? kFlagRoot : 0;
  m.waypoint = static_cast<std::uint16_t>(state->waypoint);
  m.position[0] = static_cast<float>(state->target.x);
  m.position[1] = static_cast<float>(state->target.y);
  m.position[2] = static_cast<float>(state->target.z);
}

// What the inbox changed.
struct InboxNews {
  bool goal_changed = false;  // a new leader position
  bool dissolve = false;      // the formation dissolves now
};
// Takes the messages from this UAV's leader (input.inbox_count > 0; message.cpp).
TRIFLOCK_ONCE InboxNews ReadInbox(const ControllerParams& params, ControllerState* state, const ControllerInput& input);

// A UAV that guides followers sends its new coordinate (the team leader before
// the dissolve; a relay also after it, to its own final slot).
inline bool Guides(const ControllerParams& params, const ControllerState& state) {
  return LeadsTeam(state) ? !state.dissolved : params.relays && (!state.dissolved || !params.has_individual_goal);
}

// The dissolve beacon and the heartbeat, once per tick after the decision.
inline void SendBeacons(const ControllerParams& params, ControllerState* state, Real now, ControllerOutput* out) {
  // dissolve beacon: the team leader, and every relay once it holds its final
  // slot (or leaves for its own goal), repeats the dissolve message so
  // followers behind a lost packet still learn it
  const bool forwards = LeadsTeam(*state) || (params.relays && (state->goal_reached || params.has_individual_goal));
  if (state->dissolved && forwards && now >= state->next_beacon_s && !out->send) {
    MakeMessage(params, state, MessageKind::kDissolve, out);
    state->next_beacon_s = now + params.dissolve_repeat_s;
  }
  // heartbeat: a leader that has sent nothing for a while says it is alive
  // (no position: its followers keep their slot, as the paper's NULL asks)
  const bool leads = LeadsTeam(*state) || params.relays;
  if (out->send) {
    state->next_heartbeat_s = now + params.heartbeat_s;
  } else if (leads && !(state->dissolved && forwards) && now >= state->next_heartbeat_s) {
    MakeMessage(params, state, MessageKind::kAlive, out);
    state->next_heartbeat_s = now + params.heartbeat_s;
  }
}

}  // namespace triflock::core::detail
