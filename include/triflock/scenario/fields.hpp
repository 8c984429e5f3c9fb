// The field lists of scenario format 1: one list per config struct, in file
// order, with each key's constraints. The same list drives parsing, defaults
// (the structs' in-class initialisers), per-value validation and the resolved
// output, so a key cannot be read but not written, or written but not checked.
//
// A visitor is called as v("key", field, tags...). Tags a visitor does not
// care about are ignored. Checks that span several keys (arena min < max,
// spacing > sensors.range, the formation tree, starts and goals in free space,
// failing UAVs in the swarm)
// live in the loader: src/scenario/load.cpp, formation.cpp and placement.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <type_traits>
#include <vector>

#include "triflock/core/message.hpp"
#include "triflock/scenario/shapes.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::scenario::fields {

// --- constraint and presence tags
struct Required {};                            // the key must be present
struct Positive {};                            // > 0 (every element of an array)
struct NonNegative {};                         // >= 0
struct AtLeast { double min; };                // >= min
struct Open { double lo; double hi; };         // lo < v < hi
struct Closed { double lo; double hi; };       // lo <= v <= hi
struct IntIn { std::int64_t lo; std::int64_t hi; };  // integer in [lo, hi]
struct NonEmpty {};                            // a list with at least one entry
struct MaxEntries { std::size_t max; std::string_view why; };  // a list of at most `max` entries
struct OmitIfEmpty {};                         // resolved output leaves an empty list out
struct SingleWaypoint {};                      // input only: one point read into a list of one
struct OmitIfDefault {};                       // resolved output leaves a section out when it is all defaults

// The `format` key; its only value is kFormatVersion.
struct FormatVersion {};

inline constexpr std::int64_t kMaxUavs = 10'000'000;
inline constexpr std::int64_t kMaxForestPillars = 1'000'000;
inline constexpr double kMaxSteps = 1e9;       // max_time / dt
inline constexpr std::int64_t kMaxMemoryKib = 1024;  // planner.memory_kib
inline constexpr std::int64_t kMaxOutputEvery = 1'000'000'000;  // output.every (max_time / dt is at most 1e9)
// a message relays the team's waypoint index in a 16-bit field (core::Message::waypoint)
inline constexpr std::size_t kMaxWaypoints =
    std::size_t{std::numeric_limits<decltype(core::Message::waypoint)>::max()} + 1;

template <class V> void Fields(V& v, sim::SimSettings& s) {
  v("dt", s.dt, Positive{});
  v("max_time", s.max_time, Positive{});
}

template <class V> void Fields(V& v, sim::ArenaDef& a) {
  v("min", a.min, Required{});
  v("max", a.max, Required{});
}

template <class V> void Fields(V& v, sim::UavDef& u) {
  v("radius", u.radius, Positive{});
  v("speed", u.speed, Positive{});
  v("boost", u.boost, AtLeast{1});
  v("accel", u.accel, Positive{});
}

template <class V> void Fields(V& v, sim::SensorDef& s) {
  v("range", s.range, Positive{});
  v("fov_deg", s.fov_deg, Open{0, 180});
  v("rate_hz", s.rate_hz, NonNegative{});
  v("detect_uavs", s.detect_uavs);
}

template <class V> void Fields(V& v, sim::PlannerDef& p) {
  v("step", p.step, Positive{});
  v("weights", p.weights, Positive{});
  v("accuracy", p.accuracy, Positive{});
  v("memory_kib", p.memory_kib, IntIn{0, kMaxMemoryKib});
}

template <class V> void Fields(V& v, sim::CommsDef& c) {
  v("range", c.range, NonNegative{});
  v("latency", c.latency, NonNegative{});
  v("loss", c.loss, Closed{0, 1});
  v("beacon_hz", c.beacon_hz, NonNegative{});
}

template <class V> void Fields(V& v, core::FormationLink& l) {
  v("leader", l.leader, Required{}, IntIn{0, kMaxUavs - 1});
  v("side", l.side, Required{});
}

template <class V> void Fields(V& v, sim::SwarmDef& s) {
  v("count", s.count, Required{}, IntIn{1, kMaxUavs});
  v("leader_start", s.leader_start);
  v("spacing", s.spacing, Positive{});
  v("half_angle_deg", s.half_angle_deg, Open{0, 90});
  v("formation", s.formation);  // `lattice` or a list for UAVs 1..count-1
  v("slot_tolerance", s.slot_tolerance, Positive{});
  v("starts", s.starts, OmitIfEmpty{}, NonEmpty{});
  v("algorithm", s.algorithm);  // epbha | reynolds | olfati-saber | vasarhelyi
}

// algorithms.<name> (docs/baselines.md): an unset parameter takes its scaled default
template <class V> void Fields(V& v, sim::ReynoldsDef& r) {
  v("r_sep", r.r_sep, Positive{});
  v("r_neighbour", r.r_neighbour, Positive{});
  v("w_sep", r.w_sep, NonNegative{});
  v("w_align", r.w_align, NonNegative{});
  v("w_cohesion", r.w_cohesion, NonNegative{});
  v("w_goal", r.w_goal, NonNegative{});
  v("v_max", r.v_max, Positive{});
  v("f_max", r.f_max, Positive{});
}

template <class V> void Fields(V& v, sim::OlfatiSaberDef& o) {
  v("d", o.d, Positive{});
  v("r", o.r, Positive{});
  v("d_beta", o.d_beta, Positive{});
  v("r_beta", o.r_beta, Positive{});
  v("epsilon", o.epsilon, Positive{});
  v("h_alpha", o.h_alpha, Open{0, 1});
  v("h_beta", o.h_beta, Open{0, 1});
  v("a", o.a, Positive{});
  v("b", o.b, Positive{});
  v("c1_alpha", o.c1_alpha, NonNegative{});
  v("c2_alpha", o.c2_alpha, NonNegative{});
  v("c1_beta", o.c1_beta, NonNegative{});
  v("c2_beta", o.c2_beta, NonNegative{});
  v("c1_gamma", o.c1_gamma, NonNegative{});
  v("c2_gamma", o.c2_gamma, NonNegative{});
}

template <class V> void Fields(V& v, sim::VasarhelyiDef& p) {
  v("v_flock", p.v_flock, NonNegative{});
  v("v_max", p.v_max, Positive{});
  v("r0_rep", p.r0_rep, Positive{});
  v("p_rep", p.p_rep, NonNegative{});
  v("v_rep", p.v_rep, NonNegative{});
  v("r0_frict", p.r0_frict, NonNegative{});
  v("p_frict", p.p_frict, Positive{});
  v("a_frict", p.a_frict, Positive{});
  v("v_frict", p.v_frict, NonNegative{});
  v("c_frict", p.c_frict, NonNegative{});
  v("v_shill", p.v_shill, NonNegative{});
  v("r0_shill", p.r0_shill, NonNegative{});
  v("p_shill", p.p_shill, Positive{});
  v("a_shill", p.a_shill, Positive{});
}

template <class V> void Fields(V& v, sim::AlgorithmsDef& a) {
  v("reynolds", a.reynolds, OmitIfDefault{});
  v("olfati-saber", a.olfati_saber, OmitIfDefault{});
  v("vasarhelyi", a.vasarhelyi, OmitIfDefault{});
}

template <class V> void Fields(V& v, sim::IndividualGoal& g) {
  v("uav", g.uav, Required{}, IntIn{0, kMaxUavs - 1});
  v("goal", g.goal, Required{});
}

template <class V> void Fields(V& v, sim::MissionDef& m) {
  v("goal", m.waypoints, SingleWaypoint{});  // or:
  v("waypoints", m.waypoints, NonEmpty{}, MaxEntries{kMaxWaypoints, "a message's waypoint index has 16 bits"});
  v("individual", m.individual, OmitIfEmpty{});
}

template <class V> void Fields(V& v, sim::UavFailure& f) {
  v("uav", f.uav, Required{}, IntIn{0, kMaxUavs - 1});
  v("at", f.at, Required{}, NonNegative{});
}

template <class V> void Fields(V& v, sim::FaultsDef& f) {
  v("sensor_noise", f.sensor_noise, NonNegative{});
  v("sensor_dropout", f.sensor_dropout, Closed{0, 1});
  v("uav_failures", f.uav_failures, OmitIfEmpty{});
}

template <class V> void Fields(V& v, sim::OutputDef& o) {
  v("every", o.every, IntIn{1, kMaxOutputEvery});
  v("trajectory", o.trajectory);  // csv | hdf5 | none
  v("events", o.events);
}

template <class V> void Fields(V& v, sim::Box& b) {
  v("min", b.min, Required{});
  v("max", b.max, Required{});
}

template <class V> void Fields(V& v, WallShape& s) {
  v("from", s.from, Required{});
  v("to", s.to, Required{});
  v("height", s.height, Required{}, Positive{});
  v("thickness", s.thickness, Positive{});
}

template <class V> void Fields(V& v, TableShape& s) {
  v("center", s.center, Required{});
  v("size", s.size, Required{}, Positive{});
  v("height", s.height, Required{}, Positive{});
  v("top", s.top, Positive{});
  v("leg", s.leg, Positive{});
}

template <class V> void Fields(V& v, PillarShape& s) {
  v("at", s.at, Required{});
  v("size", s.size, Required{}, Positive{});
  v("height", s.height, Required{}, Positive{});
}

template <class V> void Fields(V& v, ForestShape& s) {
  v("count", s.count, Required{}, IntIn{0, kMaxForestPillars});
  v("min", s.min, Required{});
  v("max", s.max, Required{});
  v("size", s.size, Required{}, Positive{});
  v("height", s.height, Required{}, Positive{});
  v("seed", s.seed);
}

template <class V> void Fields(V& v, sim::WorldDef& w) {
  FormatVersion format;
  v("format", format, Required{});
  v("name", w.name);           // default: the file's stem
  v("seed", w.seed);
  v("sim", w.sim);
  v("arena", w.arena, Required{});
  v("uav", w.uav);
  v("sensors", w.sensors);
  v("planner", w.planner);
  v("comms", w.comms);
  v("faults", w.faults);
  v("swarm", w.swarm, Required{});
  v("mission", w.mission, Required{});
  v("obstacles", w.obstacles, OmitIfEmpty{});  // shapes in; boxes out
  v("output", w.output, OmitIfDefault{});       // what the run writes; never the flight
  v("algorithms", w.algorithms, OmitIfDefault{});  // per-algorithm parameters (docs/baselines.md)
}

// Collects the keys of one field list.
struct KeyLister {
  std::vector<std::string_view> keys;
  template <class T, class... Tags> void operator()(std::string_view key, T&, const Tags&...) {
    keys.push_back(key);
  }
};

template <class T>
concept HasFields = requires(KeyLister& v, T& t) { Fields(v, t); };

template <class Tag, class... Tags>
inline constexpr bool kHas = (std::is_same_v<Tag, Tags> || ...);

}  // namespace triflock::scenario::fields
