// The follower (docs/algorithm.md §5, §6): its slot goal, settling at a held
// slot after the dissolve, and the repair of the tree when its leader fails.
// The per-decision rules (CurrentGoal, WithinSpacing, Boost) are inline in
// controller_internal.hpp.
#include "controller_internal.hpp"

namespace triflock::core {

Vec3 SlotOffsetTo(const ControllerParams& params, std::int32_t leader) {
  return detail::SlotOffsetRule(params, leader);
}

namespace detail {

bool SettleAtSlot(const ControllerParams& params, ControllerState* state, Vec3 at, Vec3 slot) {
  // after the dissolve a follower holds the slot it had; one that has been
  // avoiding within a spacing of that slot for kSettleStall decisions without
  // getting closer (the slot is in or against an obstacle: a large
  // formation's rows reach back over what the leader flew past) holds where
  // it is: going round the obstacle cannot bring it closer. (A UAV in the
  // way moves on long before.)
  if (!WithinSpacing(params, at, slot)) return false;
  ResetManeuver(state);
  state->goal_reached = true;
  return true;
}

// The leader is silent past the timeout: it has failed. Re-attach to its own
// leader (hole repair); a failed team leader is replaced by its lowest-id
// follower, which every other follower of it then follows.
void Repair(const ControllerParams& params, ControllerState* state, Real now) {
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
  TRIFLOCK_ASSERT(next < 0 || (next - first >= 0 && next - first < params.count));
  ++state->repairs;
  ResetManeuver(state);
  if (params.workspace) TrailClear(&params.workspace->trail);  // a new leader lays a new trail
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
    state->best_cost = kHuge;
    state->stall = 0;
    return;
  }
  // with planning memory the slot stays where it was until the new leader's
  // next position: the new leader is placed where the plan puts it from the
  // old one (the old position plus the new leader's slot less the old one's;
  // the plan's slots are level), so a leader silent because it is out of
  // radio range is not waited for where the link was lost (docs/algorithm.md
  // §6); memoryless, the follower hovers until then (its heartbeats carry none)
  if (params.workspace) {
    const Vec3 shift = params.team_slots[next - first] - params.team_slots[failed - first];
    TRIFLOCK_ASSERT(shift.z == 0.0f);
    state->leader_position.x += static_cast<float>(shift.x);
    state->leader_position.y += static_cast<float>(shift.y);
  } else {
    state->has_leader_position = false;
  }
  state->leader = next;  // SlotOffsetNow: its slot from the team plan
  state->leader_sequence = 0;
}

}  // namespace detail

}  // namespace triflock::core
