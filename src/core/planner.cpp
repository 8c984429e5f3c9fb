// The planner: grid making, cost estimation and the search phases
// (docs/algorithm.md §3). Plan hands over to EPBHA (epbha.cpp) when no free
// move lowers the cost.
#include "controller_internal.hpp"

namespace triflock::core::detail {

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

Phase ChoosePhase(const ControllerParams& params, ControllerState* state, const Perception& s, Vec3 at, Vec3 goal,
                  bool goal_changed, bool* reached) {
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
  const bool x_settled = Abs(dx) <= half_step + kEps || Blocked(s, DirOf(0, dx > 0.0));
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

  // progress bookkeeping for the no-livelock rule
  const double cost = PlaneCost(PlaneOf(phase, params), at, goal);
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

Decision Plan(const ControllerParams& params, ControllerState* state, const Plane& plane, const Perception& s,
              Vec3 at, Vec3 goal, bool is_slot) {
  const Mode cls = Classify(plane, s);
  const double cost = PlaneCost(plane, at, goal);

  // keep-out reflex: something unseen came too close, step away from it first
  for (int d = 0; d < kDirCount; ++d) {
    if (s.active[d] && s.reading[d] < params.keep_out_m) {
      const Dir away = Opposite(static_cast<Dir>(d));
      if (!Blocked(s, away)) return Move(away, AvoidClass(cls));
    }
  }

  // the held coordinate of the phase (altitude in XY, x in YZ), with the
  // passage layer of this UAV while it is inside a narrow passage
  const double held = plane.n == 2 ? state->hold_z + (state->layered ? params.layer_offset_m : 0.0) : state->hold_x;
  const bool off_hold = Abs(at[plane.n] - held) >= params.step_m * 0.5;

  if (MaySettle(*state, is_slot) && SettleAtSlot(params, state, at, goal)) return Hover(Mode::kDone);

  // a fixed goal that the YZ search (x held) has not got closer to: search the XZ plane
  if (plane.n == 0 && (LeadsTeam(*state) || state->dissolved) && state->stall > kPlaneStall) {
    return StartPlaneFallback(state, at);
  }

  if (state->maneuver != Maneuver::kNone) {
    const ManeuverStep step = StepManeuver(params, state, plane, s, at, goal, is_slot, cls, cost, held, off_hold);
    if (!step.done) return step.decision;
  }

  // no maneuver: return to the held coordinate, then cost descent
  if (off_hold) {
    const Dir toward = DirOf(plane.n, held > at[plane.n]);
    if (!Blocked(s, toward)) return Move(toward, state->layered ? Mode::kLayered : cls);
  }
  Dir best = Dir::kFront;
  Dir best_blocked = Dir::kFront;
  bool any = false;
  if (state->stall > kStallLimit) {
    // no progress for too long (e.g. greedy and maneuvers trading places): follow
    state->stall = 0;
    state->best_cost = cost;
    GreedyMove(params, plane, s, at, goal, &best, &any, &best_blocked);
    return StartFollow(params, state, plane, s, at, goal, best_blocked, AvoidClass(cls));
  }
  if (GreedyMove(params, plane, s, at, goal, &best, &any, &best_blocked)) {
    return Move(best, state->layered ? Mode::kLayered : cls);
  }
  if (!any) return Hover(Mode::kWait);  // the lattice's closest point to the goal
  // blocked toward the goal. A follower near its slot hovers there: the slot
  // moves on with the leader, and its residual is formation error, not a maze.
  if (is_slot && !state->dissolved && WithinSpacing(params, at, goal)) return Hover(Mode::kWait);
  return StartManeuver(params, state, plane, s, at, goal, is_slot, cls, best_blocked);
}

}  // namespace triflock::core::detail
