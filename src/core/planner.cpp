// The planner: grid making, cost estimation and the search phases
// (docs/algorithm.md §3). Plan hands over to EPBHA (epbha.cpp) when no free
// move lowers the cost; the greedy move and the phase choice, which every
// decision runs, are inline in controller_internal.hpp.
#include "controller_internal.hpp"

namespace triflock::core::detail {

TRIFLOCK_ONCE
Decision Plan(const ControllerParams& params, ControllerState* state, const Plane& plane, const Perception& s,
              Mode cls, Vec3 at, Vec3 goal, bool is_slot) {
  GreedyMoves moves;
  const Real cost = PlaneCost(plane, at, goal);

  // keep-out reflex: something unseen came too close, step away from it first
  for (int d = 0; d < kDirCount; ++d) {
    if (s.active[d] && s.reading[d] < params.keep_out_m - kEps) {
      const Dir away = Opposite(static_cast<Dir>(d));
      if (!Blocked(s, away)) return Move(away, AvoidClass(cls));
    }
  }

  // the held coordinate of the phase (altitude in XY, x in YZ), with the
  // passage layer of this UAV while it is inside a narrow passage
  const Real held = plane.n == 2 ? state->hold_z + (state->layered ? params.layer_offset_m : 0.0f) : state->hold_x;
  const bool off_hold = Abs(at[plane.n] - held) >= params.step_m * 0.5f;

  if (MaySettle(*state, is_slot) && SettleAtSlot(params, state, at, goal)) return Hover(Mode::kDone);

  // planning with memory: a follower blocked on the way to its slot retraces its
  // leader's trail (before the dissolve: a held slot keeps the settling rules, §5)
  // (not while the map flies a dissolved follower: below)
  const bool mapping = params.workspace && params.workspace->map.plan && params.workspace->map.plan->engaged;
  if (is_slot && params.workspace && (!state->dissolved || !params.workspace->trail.final_retraced) &&
      !(state->dissolved && mapping)) {
    Decision d;
    if (TrailStep(params, state, plane, s, at, goal, cls, &moves, &d)) return d;
  }

  // planning with memory: a UAV planning for itself whose reactive rules have
  // stalled descends the distance field of its map; after the dissolve a
  // follower's slot is fixed and it plans for itself too (the trail, above,
  // first: it says where the leader went)
  if ((!is_slot || state->dissolved) && params.workspace) {
    Decision d;
    if (MapStep(params, state, s, at, goal, cls, !is_slot, &d)) return d;
  }

  // a fixed goal that the YZ search (x held) has not got closer to: search the XZ plane
  if (plane.n == 0 && (LeadsTeam(*state) || state->dissolved) && state->stall > kPlaneStall) {
    return StartPlaneFallback(state, at);
  }

  if (state->maneuver != Maneuver::kNone) {
    const ManeuverStep step =
        StepManeuver(params, state, plane, s, at, goal, is_slot, cls, cost, held, off_hold, &moves);
    if (!step.done) return step.decision;
  }

  // no maneuver: return to the held coordinate, then cost descent
  if (off_hold) {
    const Dir toward = DirOf(plane.n, held > at[plane.n]);
    if (!Blocked(s, toward)) return Move(toward, state->layered ? Mode::kLayered : cls);
  }
  const GreedyMoves& greedy = Greedy(params, plane, s, at, goal, &moves);
  if (state->stall > kStallLimit) {
    // no progress for too long (e.g. greedy and maneuvers trading places): follow
    state->stall = 0;
    state->best_cost = cost;
    // (no move lowers the cost at all: the lattice point nearest the goal,
    // below; there is no blocked direction of the plane to follow from)
    if (greedy.any) return StartFollow(params, state, plane, s, at, goal, greedy.best_any, cls);
  }
  if (greedy.found) return Move(greedy.best, state->layered ? Mode::kLayered : cls);
  if (!greedy.any) return Hover(Mode::kWait);  // the lattice's closest point to the goal
  // blocked toward the goal. A follower near its slot hovers there: the slot
  // moves on with the leader, and its residual is formation error, not a maze.
  if (is_slot && !state->dissolved && WithinSpacing(params, at, goal)) return Hover(Mode::kWait);
  return StartManeuver(params, state, plane, s, at, goal, is_slot, cls, greedy.best_any);
}

}  // namespace triflock::core::detail
