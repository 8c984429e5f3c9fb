// The controller's records, field by field (docs/onboard.md, "Trace and
// replay"): one list per struct, walked by a visitor that writes each field
// little-endian, reads it back or compares it. The structs themselves hold
// pointers and differ in size and padding between the host and the target;
// these lists are what a trace holds of them, the same on both. Freestanding
// like the core: no heap, no exceptions, no I/O.
//
// A visitor V has `template <class T> void operator()(const char* name, T& value)`
// for the arithmetic types and the core's enums; a bit-field goes through a
// local (TRIFLOCK_TRACE_BIT).
#pragma once

#include <cstdint>

#include "triflock/core/controller.hpp"

namespace triflock::trace {

template <class V>
void VisitVec3(V& v, const char* name, core::Vec3& p) {
  v(name, p.x);
  v(name, p.y);
  v(name, p.z);
}

template <class V>
void VisitPosition3f(V& v, const char* name, core::Position3f& p) {
  v(name, p.x);
  v(name, p.y);
  v(name, p.z);
}

template <class V>
void VisitMessage(V& v, core::Message& m) {
  v("message.kind", m.kind);
  v("message.flags", m.flags);
  v("message.waypoint", m.waypoint);
  v("message.sender", m.sender);
  v("message.sequence", m.sequence);
  for (float& c : m.position) v("message.position", c);
}

template <class V>
void VisitBeacon(V& v, core::Beacon& b) {
  v("beacon.sender", b.sender);
  VisitPosition3f(v, "beacon.position", b.position);
  VisitPosition3f(v, "beacon.target", b.target);
}

// ControllerParams but its pointers: the arrays they point to follow it in a
// trace (waypoint_count waypoints, count links, count team slots).
template <class V>
void VisitParams(V& v, core::ControllerParams& p) {
  v("params.id", p.id);
  v("params.step_m", p.step_m);
  for (core::Real& w : p.weights) v("params.weights", w);
  v("params.accuracy_m", p.accuracy_m);
  v("params.sensor_range_m", p.sensor_range_m);
  v("params.clearance_m", p.clearance_m);
  v("params.block_distance_m", p.block_distance_m);
  v("params.keep_out_m", p.keep_out_m);
  v("params.speed_mps", p.speed_mps);
  v("params.boost", p.boost);
  v("params.leader", p.leader);
  VisitVec3(v, "params.slot_offset", p.slot_offset);
  v("params.spacing_m", p.spacing_m);
  v("params.slot_tolerance_m", p.slot_tolerance_m);
  v("params.layer_offset_m", p.layer_offset_m);
  v("params.relays", p.relays);
  v("params.waypoint_count", p.waypoint_count);
  v("params.has_individual_goal", p.has_individual_goal);
  VisitVec3(v, "params.individual_goal", p.individual_goal);
  v("params.depart_time_s", p.depart_time_s);
  v("params.dissolve_repeat_s", p.dissolve_repeat_s);
  v("params.count", p.count);
  v("params.team_first", p.team_first);
  v("params.heartbeat_s", p.heartbeat_s);
  v("params.failure_timeout_s", p.failure_timeout_s);
  v("params.separation_m", p.separation_m);
  VisitVec3(v, "params.arena_min", p.arena_min);
  VisitVec3(v, "params.arena_max", p.arena_max);
}

template <class V>
void VisitLink(V& v, core::FormationLink& l) {
  v("link.leader", l.leader);
  v("link.side", l.side);
}

#define TRIFLOCK_TRACE_BIT(v, s, field) \
  do {                                  \
    bool bit_ = (s).field;              \
    (v)("state." #field, bit_);         \
    (s).field = bit_;                   \
  } while (false)

template <class V>
void VisitState(V& v, core::ControllerState& s) {
  VisitVec3(v, "state.target", s.target);
  VisitVec3(v, "state.origin", s.origin);
  VisitVec3(v, "state.hit_point", s.hit_point);
  VisitVec3(v, "state.loop_mark", s.loop_mark);
  v("state.last_heard_s", s.last_heard_s);
  v("state.next_heartbeat_s", s.next_heartbeat_s);
  v("state.hold_z", s.hold_z);
  v("state.hold_x", s.hold_x);
  v("state.climb_min_z", s.climb_min_z);
  v("state.best_cost", s.best_cost);
  v("state.next_beacon_s", s.next_beacon_s);
  VisitPosition3f(v, "state.leader_position", s.leader_position);
  v("state.waypoint", s.waypoint);
  v("state.leader", s.leader);
  v("state.repairs", s.repairs);
  v("state.leader_sequence", s.leader_sequence);
  v("state.loop_power", s.loop_power);
  v("state.loop_steps", s.loop_steps);
  v("state.stall", s.stall);
  v("state.sequence", s.sequence);
  v("state.nan_readings", s.nan_readings);
  v("state.commit", s.commit);
  v("state.counter", s.counter);
  v("state.narrow_exit", s.narrow_exit);
  v("state.hold_ticks", s.hold_ticks);
  v("state.pre_turn", s.pre_turn);
  v("state.seek", s.seek);
  v("state.mode", s.mode);
  v("state.phase", s.phase);
  v("state.maneuver", s.maneuver);
  v("state.maneuver_mode", s.maneuver_mode);
  v("state.heading", s.heading);
  v("state.blocked", s.blocked);
  v("state.side", s.side);
  v("state.aborted", s.aborted);
  TRIFLOCK_TRACE_BIT(v, s, started);
  TRIFLOCK_TRACE_BIT(v, s, dissolved);
  TRIFLOCK_TRACE_BIT(v, s, boosting);
  TRIFLOCK_TRACE_BIT(v, s, goal_reached);
  TRIFLOCK_TRACE_BIT(v, s, in_narrow);
  TRIFLOCK_TRACE_BIT(v, s, root);
  TRIFLOCK_TRACE_BIT(v, s, leader_is_root);
  TRIFLOCK_TRACE_BIT(v, s, heard);
  TRIFLOCK_TRACE_BIT(v, s, repaired_attach);
  TRIFLOCK_TRACE_BIT(v, s, has_leader_position);
  TRIFLOCK_TRACE_BIT(v, s, layered);
  TRIFLOCK_TRACE_BIT(v, s, returning);
  TRIFLOCK_TRACE_BIT(v, s, aborted_by_beacon);
  TRIFLOCK_TRACE_BIT(v, s, loop_flipped);
  TRIFLOCK_TRACE_BIT(v, s, climb_failed);
}

#undef TRIFLOCK_TRACE_BIT

// FNV-1a over a planning map's words: a trace holds their digest, not the
// words (8 KiB a UAV a tick).
inline std::uint64_t WordsDigest(const std::uint16_t* words, std::uint32_t count) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::uint32_t i = 0; i < count; ++i) {
    h = (h ^ (words[i] & 0xFFu)) * 1099511628211ull;
    h = (h ^ (words[i] >> 8)) * 1099511628211ull;
  }
  return h;
}

// The workspace: trail, layer search, reflex memory, the map's link and, once
// handed over, the map's header and its words' digest.
template <class V>
void VisitWorkspace(V& v, core::ControllerWorkspace& w) {
  core::Trail& t = w.trail;
  for (float& c : t.anchor) v("trail.anchor", c);
  for (auto& point : t.point) {
    for (std::int16_t& c : point) v("trail.point", c);
  }
  v("trail.head", t.head);
  v("trail.count", t.count);
  v("trail.cursor", t.cursor);
  v("trail.blocked", t.blocked);
  v("trail.engaged_m", t.engaged_m);
  v("trail.anchored", t.anchored);
  v("trail.retraced", t.retraced);
  v("trail.final_retraced", t.final_retraced);
  core::LayerSearch& l = w.layers;
  v("layers.waypoint", l.waypoint);
  v("layers.face_met", l.face_met);
  v("layers.face", l.face);
  v("layers.lowest_tried", l.lowest_tried);
  v("layers.highest_tried", l.highest_tried);
  core::ReflexMemory& r = w.reflex;
  v("reflex.dir", r.dir);
  v("reflex.decisions", r.decisions);
  v("reflex.oldest", r.oldest);
  for (std::uint8_t& c : r.once) v("reflex.once", c);
  for (std::uint8_t& c : r.dirs) v("reflex.dirs", c);
  for (auto& place : r.place) {
    for (std::int16_t& c : place) v("reflex.place", c);
  }
  for (float& c : r.until_s) v("reflex.until_s", c);
  core::PlanMapLink& k = w.map;
  for (float& c : k.goal) v("map.goal", c);
  v("map.best_m", k.best_m);
  v("map.rest", k.rest);
  v("map.since_best", k.since_best);
  v("map.wants", k.wants);
  bool has_plan = k.plan != nullptr;
  v("map.plan", has_plan);
  if (!has_plan || !k.plan) return;  // (a reader's plan must be there when the trace says so)
  core::PlanMap& m = *k.plan;
  v("map.word_count", m.word_count);
  for (float& c : m.origin) v("map.origin", c);
  v("map.cell_m", m.cell_m);
  for (std::uint16_t& c : m.n) v("map.n", c);
  v("map.visited_at", m.visited_at);
  v("map.presumed_at", m.presumed_at);
  v("map.ring_at", m.ring_at);
  v("map.ring_cap", m.ring_cap);
  v("map.ring_head", m.ring_head);
  v("map.ring_count", m.ring_count);
  v("map.queue_at", m.queue_at);
  v("map.queue_cap", m.queue_cap);
  v("map.queue_head", m.queue_head);
  v("map.queue_size", m.queue_size);
  v("map.queue_near", m.queue_near);
  v("map.search_f", m.search_f);
  v("map.search_to", m.search_to);
  v("map.search_wide", m.search_wide);
  v("map.next", m.next);
  for (float& c : m.next_centre) v("map.next_centre", c);
  v("map.goal_cell", m.goal_cell);
  v("map.free_cell", m.free_cell);
  v("map.free_dirs", m.free_dirs);
  v("map.decisions", m.decisions);
  v("map.search", m.search);
  v("map.tier", m.tier);
  v("map.failures", m.failures);
  v("map.held", m.held);
  v("map.engaged", m.engaged);
  v("map.whole_arena", m.whole_arena);
  v("map.proves", m.proves);
  v("map.unreachable", m.unreachable);
  std::uint64_t digest = m.words ? WordsDigest(m.words, m.word_count) : 0;
  v("map.words", digest);
}

// ControllerInput but its pointers: inbox_count messages and beacon_count
// beacons follow it in a trace.
template <class V>
void VisitInput(V& v, core::ControllerInput& in) {
  v("input.time_s", in.time_s);
  VisitVec3(v, "input.position", in.position);
  for (core::Real& r : in.sensors.range_m) v("input.range_m", r);
  v("input.inbox_count", in.inbox_count);
  v("input.beacon_count", in.beacon_count);
}

template <class V>
void VisitOutput(V& v, core::ControllerOutput& o) {
  VisitVec3(v, "output.target", o.target);
  v("output.speed_mps", o.speed_mps);
  v("output.mode", o.mode);
  v("output.send", o.send);
  VisitMessage(v, o.message);
  v("output.in_narrow", o.in_narrow);
  v("output.decided", o.decided);
  v("output.dissolved", o.dissolved);
  v("output.goal_reached", o.goal_reached);
  v("output.leader", o.leader);
  v("output.repaired", o.repaired);
  v("output.wants_map", o.wants_map);
  v("output.goal_unreachable", o.goal_unreachable);
}

}  // namespace triflock::trace
