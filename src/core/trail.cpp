// The leader's trail (docs/algorithm.md §12): a follower records the
// positions its leader sends as a loop-free path and, when the way to its slot
// is blocked, retraces that path instead of exploring on its own.
#include "controller_internal.hpp"

namespace triflock::core::detail {

namespace {

std::int32_t RoundToUnits(Real metres) {
  const Real u = metres / kTrailUnitM;
  return static_cast<std::int32_t>(u + (u >= 0.0f ? 0.5f : -0.5f));
}

int Slot(const Trail& t, int k) {  // ring slot of the k-th position held (0 = oldest)
  static_assert((kTrailPoints & (kTrailPoints - 1)) == 0, "the ring's size is a power of two");
  return static_cast<int>((static_cast<unsigned>(t.head) + kTrailPoints - t.count + static_cast<unsigned>(k)) &
                          (kTrailPoints - 1u));
}

bool Far(std::int32_t delta, std::int32_t reach) { return delta > reach || delta < -reach; }

Real Manhattan(Vec3 a, Vec3 b) { return Abs(a.x - b.x) + Abs(a.y - b.y) + Abs(a.z - b.z); }

Real Distance2(Vec3 a, Vec3 b) {
  const Vec3 d = a - b;
  return Dot(d, d);
}

// At the position, as near as this UAV's lattice comes: within half a step on
// every axis, or within a step where the sensors block the last move (the
// leader's lattice is offset from this UAV's, and the leader may have stood
// nearer an obstacle than this UAV's clearance lets it).
bool OnPoint(const ControllerParams& params, const Perception& s, const Vec3& at, const Vec3& p) {
  for (int axis = 0; axis < 3; ++axis) {
    const Real left = p[axis] - at[axis];
    if (Abs(left) <= 0.5f * params.step_m + kEps) continue;
    if (Abs(left) < params.step_m + kEps && Blocked(s, DirOf(axis, left > 0.0f))) continue;
    return false;
  }
  return true;
}

// The position to retrace from: the nearest one whose main direction from
// here the sensors do not see blocked (the nearest of all when every one is).
std::int16_t Engage(const Trail& t, const Perception& s, const Vec3& at) {
  Real best = kHuge;
  std::int16_t pick = 0;
  for (int k = 0; k + 1 < t.count; ++k) {
    const Vec3 p = TrailPoint(t, k);
    const Vec3 d = p - at;
    int axis = 0;
    for (int a = 1; a < 3; ++a) {
      if (Abs(d[a]) > Abs(d[axis])) axis = a;
    }
    const Real score = Dot(d, d) + (Blocked(s, DirOf(axis, d[axis] > 0.0f)) ? 1e6f : 0.0f);
    if (score < best) {
      best = score;
      pick = static_cast<std::int16_t>(k);
    }
  }
  return pick;
}

// The retrace ends here. (TRIFLOCK_SMALL: its three ways out.)
TRIFLOCK_SMALL void Leave(ControllerState* state, Trail* t, const Vec3& at) {
  t->cursor = -1;
  t->blocked = 0;
  t->retraced = true;
  t->final_retraced = state->dissolved;
  // the memoryless rules go on from where the trail left this UAV
  state->hold_z = at.z;
  state->hold_x = at.x;
  StartOver(state, kHuge);
}

}  // namespace

Vec3 TrailPoint(const Trail& t, int k) {
  TRIFLOCK_ASSERT(k >= 0 && k < t.count);
  const std::int16_t* q = t.point[Slot(t, k)];
  return {t.anchor[0] + q[0] * kTrailUnitM, t.anchor[1] + q[1] * kTrailUnitM, t.anchor[2] + q[2] * kTrailUnitM};
}

void TrailClear(Trail* t) {
  t->count = 0;
  t->head = 0;
  t->cursor = -1;
  t->blocked = 0;
  t->anchored = false;
  t->retraced = false;
  t->final_retraced = false;
}

void TrailRecord(Trail* t, Vec3 p) {
  // a position within kTrailSpacingM of the newest is not recorded: most that a
  // follower hears are not, so this comes first, before p is put in units
  if (t->count > 0 && Distance2(TrailPoint(*t, t->count - 1), p) < kTrailSpacingM * kTrailSpacingM) return;
  if (!t->anchored) {
    t->anchor[0] = static_cast<float>(p.x);
    t->anchor[1] = static_cast<float>(p.y);
    t->anchor[2] = static_cast<float>(p.z);
    t->anchored = true;
  }
  std::int32_t q[3];
  for (int axis = 0; axis < 3; ++axis) {
    q[axis] = RoundToUnits(p[axis] - static_cast<Real>(t->anchor[axis]));
    if (q[axis] > 32767 || q[axis] < -32767) {  // beyond the anchor's reach: start over from here
      TrailClear(t);
      TrailRecord(t, p);
      return;
    }
  }
  // a loop: the leader came back close to where it was; the path between is cut.
  // (A position more than kLoopReach units from q on an axis is farther than
  // kTrailLoopM: q is p to half a unit, and the positions' rounding is far below
  // a unit at arena scale. The integer test spares the metric one of most.)
  constexpr std::int32_t kLoopReach = static_cast<std::int32_t>(kTrailLoopM / kTrailUnitM) + 2;
  for (int k = 0; k + 1 < t->count; ++k) {
    const std::int16_t* at = t->point[Slot(*t, k)];
    if (Far(at[0] - q[0], kLoopReach) || Far(at[1] - q[1], kLoopReach) || Far(at[2] - q[2], kLoopReach)) continue;
    if (Distance2(TrailPoint(*t, k), p) < kTrailLoopM * kTrailLoopM) {
      const int drop = t->count - (k + 1);
      t->head = static_cast<std::uint16_t>((t->head + kTrailPoints - drop) % kTrailPoints);
      t->count = static_cast<std::uint16_t>(k + 1);
      if (t->cursor > k) t->cursor = static_cast<std::int16_t>(k);
      break;
    }
  }
  if (t->count == kTrailPoints) {  // full: the oldest is forgotten
    --t->count;
    if (t->cursor >= 0) t->cursor = static_cast<std::int16_t>(t->cursor > 0 ? t->cursor - 1 : 0);
  }
  std::int16_t* slot = t->point[t->head];
  for (int axis = 0; axis < 3; ++axis) slot[axis] = static_cast<std::int16_t>(q[axis]);
  t->head = static_cast<std::uint16_t>((t->head + 1) % kTrailPoints);
  ++t->count;
  t->retraced = false;
}

TRIFLOCK_ONCE
bool TrailStep(const ControllerParams& params, ControllerState* state, const Plane& plane, const Perception& s,
               const Vec3& at, const Vec3& slot, Mode cls, GreedyMoves* moves, Decision* out) {
  Trail* t = &params.workspace->trail;
  if (t->count < 2 || (t->cursor < 0 && t->retraced)) return false;
  const Vec3 newest = TrailPoint(*t, t->count - 1);
  const bool near_leader = WithinSpacing(params, at, newest);
  // (before the greedy move, which costs more: a follower flying in its slot
  // decides here every time)
  if (t->cursor < 0 && (near_leader || WithinSpacing(params, at, slot))) return false;
  const GreedyMoves& greedy = Greedy(params, plane, s, at, slot, moves);
  // a slot over a plate seen overhead, by more than the block distance, is
  // not reached under it: the trail leads up through the leader's opening (the
  // margin: another UAV just overhead reads as a plate; docs/algorithm.md §12,
  // "Retracing")
  const bool over_plate =
      PlateOver(params, s, at) && slot.z > at.z + s.reading[static_cast<int>(Dir::kTop)] + params.block_distance_m;
  const bool free_to_slot = (greedy.found || !greedy.any) && !over_plate;
  const Real to_slot = Manhattan(at, slot);
  if (t->cursor < 0) {
    // the way to the slot has just been blocked (the slot rules would start a
    // maneuver; one under way is left to finish) away from the leader's last places
    if (free_to_slot && state->maneuver == Maneuver::kNone) return false;
    const std::int16_t from = Engage(*t, s, at);
    // the trail has moved on beyond this UAV (the ring forgot where it passed
    // near): this UAV has lost it and avoids on its own
    if (Distance2(TrailPoint(*t, from), at) > kTrailReachSpacings * kTrailReachSpacings * params.spacing_m * params.spacing_m) {
      return false;
    }
    ResetManeuver(state);
    t->cursor = from;
    t->blocked = 0;
    t->engaged_m = static_cast<float>(to_slot);
  }
  // back beside the leader's last place, or past what blocked it, with the way
  // to the slot free: the slot rules again
  const Real gained = t->engaged_m - to_slot;
  if (free_to_slot && (near_leader || gained > params.spacing_m)) {
    Leave(state, t, at);
    return false;
  }
  Vec3 next;  // the position flown to
  while (OnPoint(params, s, at, next = TrailPoint(*t, t->cursor))) {
    if (t->cursor + 1 >= t->count) {
      Leave(state, t, at);
      return false;
    }
    ++t->cursor;
    t->blocked = 0;
  }
  // a position not reached within kTrailWait decisions (blocked, or moves
  // aborted by the in-flight reflex): another UAV on the trail moves on sooner;
  // what does not (a crowd, or an obstacle between this UAV and the position)
  // is the slot rules' to avoid
  if (++t->blocked > kTrailWait) {
    Leave(state, t, at);
    return false;
  }
  Dir dir = Dir::kFront;
  *out = MoveToward(params, s, at, next, &dir) ? Move(dir, cls) : Hover(AvoidClass(cls));
  return true;
}

}  // namespace triflock::core::detail
