#include "observer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "obstacle_index.hpp"
#include "triflock/sim/geometry.hpp"

namespace triflock::sim {

using core::Mode;

namespace {

constexpr int kModeDebounceSteps = 10;  // a mode must hold this long to be an event
// UAVs whose formation errors are summed together: fixed blocks make the sum
// the same for any number of threads (one block below this many UAVs)
constexpr std::size_t kObserveBlock = 512;
// Watch::seen: what the metrics have already seen
constexpr std::uint8_t kSeenNarrow = 1;
constexpr std::uint8_t kSeenGoal = 2;
constexpr std::uint8_t kSeenTouching = 4;  // touching an obstacle
constexpr std::uint8_t kSeenPassage = 8;   // has been in a narrow passage
constexpr std::uint8_t kSeenUnreachable = 16;  // reported its goal unreachable

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point from, Clock::time_point to) { return std::chrono::duration<double>(to - from).count(); }

}  // namespace

Observer::Observer(const World& world, int threads)
    : world_(world),
      path_length_(static_cast<std::size_t>(world.count), 0.0),
      wait_steps_(static_cast<std::size_t>(world.count), 0),
      watch_(static_cast<std::size_t>(world.count)),
      formation_block_sq_((static_cast<std::size_t>(world.count) + kObserveBlock - 1) / kObserveBlock, 0.0),
      team_at_goal_(static_cast<std::size_t>(world.team_count()), 0),
      threads_(static_cast<std::size_t>(threads)),
      swarm_(world) {
  for (Thread& s : threads_) {
    s.events.reserve(64);
    s.team_events.reserve(8);
  }
  // room for one event per UAV (pages are touched only when used): a
  // swarm-wide mode change does not grow the list step by step
  events_.reserve(std::max<std::size_t>(64, static_cast<std::size_t>(world.count)));
  touching_now_.reserve(64);
  touching_pairs_.reserve(64);
}

double Observer::seconds() const {
  double total = 0.0;
  for (const Thread& s : threads_) total += s.seconds;
  return total;
}

void Observer::Fail(std::int64_t step, std::size_t i) {
  events_.push_back({static_cast<std::int32_t>(step), static_cast<std::int32_t>(i), -1, Event::Type::kFailure,
                     Mode::kFailed});
  if (watch_[i].seen & kSeenGoal) {
    watch_[i].seen = static_cast<std::uint8_t>(watch_[i].seen & ~kSeenGoal);
    --reached_count_;
  }
}

void Observer::NewContacts(const UavGrid& grid, std::int32_t now) {
  // the pair sweep's UAV-UAV contacts that were not touching at the last
  // step, in pair order (before the per-UAV events)
  const auto n = static_cast<std::uint64_t>(world_.count);
  std::vector<std::uint64_t>& touching = touching_now_;
  touching.clear();
  for (int t = 0; t < grid.threads(); ++t) {
    const std::vector<std::uint64_t>& found = grid.sweep(t).touching;
    touching.insert(touching.end(), found.begin(), found.end());
  }
  std::sort(touching.begin(), touching.end());
  for (std::uint64_t key : touching) {
    if (!std::binary_search(touching_pairs_.begin(), touching_pairs_.end(), key)) {
      ++collisions_uav_;
      events_.push_back({now, static_cast<std::int32_t>(key / n), static_cast<std::int32_t>(key % n),
                         Event::Type::kCollisionUav, Mode::kCruise});
    }
  }
  touching_pairs_.swap(touching);
}

void Observer::Observe(ThreadPool& pool, const SwarmState& state, const UavGrid& grid, SensingHints& hints,
                       std::int64_t step, std::int64_t messages) {
  for (Thread& s : threads_) {
    s.events.clear();
    s.team_events.clear();
    s.collisions_obstacle = 0;
    s.box_contacts = 0;
    s.followers = 0;
    s.reached = 0;
    s.repairs = 0;
    s.min_clearance = 1e300;
    s.min_box_d2 = std::numeric_limits<double>::infinity();
    s.formation_max2 = 0.0;
    s.passage_uavs = 0;
    s.narrow = false;
  }
  NewContacts(grid, static_cast<std::int32_t>(step));

  const auto blocks = static_cast<std::int64_t>(formation_block_sq_.size());
  const bool parallel = pool.ChunksFor(world_.count, ThreadPool::kMinPerThread) > 1;
  pool.ForThreads(blocks, parallel ? 1 : blocks + 1, [&](std::int64_t first, std::int64_t last, int thread) {
    const auto t0 = Clock::now();
    Thread& s = threads_[static_cast<std::size_t>(thread)];
    // per-UAV events in id order: one pass appends them straight to the
    // step's list (a million UAVs reporting their first mode at once would
    // otherwise be held twice); threads keep theirs for the merge
    std::vector<Event>& events = parallel ? s.events : events_;
    for (auto block = static_cast<std::size_t>(first); block < static_cast<std::size_t>(last); ++block) {
      ObserveBlock(state, hints, block, step, s, events);
    }
    s.seconds += Seconds(t0, Clock::now());
  });

  if (swarm_on_) {
    std::int64_t box_contacts = 0;
    for (const Thread& s : threads_) box_contacts += s.box_contacts;
    swarm_.Observe(pool, state, grid, step, box_contacts);
    summary_.swarm = swarm_.step_values();
  }

  const auto t0 = Clock::now();
  double min_sep2 = std::numeric_limits<double>::infinity();
  for (int t = 0; t < grid.threads(); ++t) min_sep2 = std::min(min_sep2, grid.sweep(t).min_sep2);
  if (min_sep2 > world_.uav_cell_m * world_.uav_cell_m) min_sep2 = std::numeric_limits<double>::infinity();
  summary_.messages_sent = messages;
  Merge(state, step, min_sep2, parallel);
  threads_[0].seconds += Seconds(t0, Clock::now());
}

void Observer::ObserveBlock(const SwarmState& state, SensingHints& hints, std::size_t block, std::int64_t step,
                            Thread& s, std::vector<Event>& events) {
  // per UAV: obstacle contact and clearance (and what the next step's sensors
  // can see), formation error, waiting, passages, goals, modes
  const auto n = static_cast<std::size_t>(world_.count);
  const auto now = static_cast<std::int32_t>(step);
  const double radius = world_.def.uav.radius;
  const double range = world_.def.sensors.range;
  const double box_range2 = range * range * (1.0 + 1e-9);  // SenseBox's test
  const double radius2_margin = radius * radius * (1.0 + 1e-6);  // beyond it, sqrt(d2) >= radius
  const Box* boxes = world_.obstacles->boxes().data();
  const double* x = state.x.data();
  const double* y = state.y.data();
  const double* z = state.z.data();
  const std::size_t begin = block * kObserveBlock;
  const std::size_t end = std::min(n, begin + kObserveBlock);
  double formation_sq = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 p{x[i], y[i], z[i]};
    // clearance = min(faces, boxes): the boxes' squared distances are
    // compared, one square root at the end (sqrt is monotone and exact
    // to the last bit, so the minimum is the same)
    const double faces = DistanceToArenaFaces(world_.def.arena, p);
    double box_d2 = std::numeric_limits<double>::infinity();
    std::uint8_t near = faces <= range ? kNearFace : 0;
    std::int32_t box_contacts = 0;  // boxes touched (the swarm metrics' obstacle safety)
    for (std::int32_t id : world_.obstacles->Near(p)) {
      const Vec3 g = BoxGaps(boxes[static_cast<std::size_t>(id)], p);
      const double d2 = g.x * g.x + g.y * g.y + g.z * g.z;
      box_d2 = std::min(box_d2, d2);
      if (d2 < radius2_margin && std::sqrt(d2) < radius) ++box_contacts;
    }
    if (box_d2 <= box_range2) near |= kNearBox;
    hints.near_static[i] = near;
    const bool fallen = state.failed[i] != 0;  // rests on what is below it
    if (!fallen) {
      s.min_clearance = std::min(s.min_clearance, faces);
      s.min_box_d2 = std::min(s.min_box_d2, box_d2);
      s.box_contacts += box_contacts;
    }
    const bool touching_now = !fallen && (faces < radius || (box_d2 < radius2_margin && std::sqrt(box_d2) < radius));
    const Mode mode = state.mode[i];
    Watch w = watch_[i];
    if (touching_now && !(w.seen & kSeenTouching)) {
      ++s.collisions_obstacle;
      events.push_back({now, static_cast<std::int32_t>(i), -1, Event::Type::kCollisionObstacle, mode});
    }
    w.seen = static_cast<std::uint8_t>(touching_now ? (w.seen | kSeenTouching) : (w.seen & ~kSeenTouching));

    const std::int32_t leader = state.leader[i];
    if (state.following[i]) {
      const auto l = static_cast<std::size_t>(leader);
      const std::uint8_t side = state.slot_side[i];
      const Vec3 offset = side < kSlotFromPlan ? core::ToWorld(world_.slot_offset_of_side[side])
                                               : world_.SlotOffset(static_cast<std::int32_t>(i), leader);
      const Vec3 slot = Vec3{x[l], y[l], z[l]} + offset;
      const Vec3 e = p - slot;
      const double e2 = core::Dot(e, e);
      formation_sq += e2;
      s.formation_max2 = std::max(s.formation_max2, e2);  // sqrt at the end: the same maximum
      ++s.followers;
      if (mode == Mode::kWait) ++wait_steps_[i];
    }

    const std::uint8_t flags = state.flags[i];
    const bool narrow = flags & kFlagNarrow;
    if (narrow != static_cast<bool>(w.seen & kSeenNarrow)) {
      events.push_back(
          {now, static_cast<std::int32_t>(i), -1, narrow ? Event::Type::kNarrowEnter : Event::Type::kNarrowExit, mode});
      w.seen = static_cast<std::uint8_t>(narrow ? (w.seen | kSeenNarrow) : (w.seen & ~kSeenNarrow));
    }
    if (narrow) {
      s.narrow = true;
      if (!(w.seen & kSeenPassage)) {
        w.seen |= kSeenPassage;
        ++s.passage_uavs;
      }
    }

    if (flags & kFlagRepaired) {
      ++s.repairs;
      events.push_back({now, static_cast<std::int32_t>(i), leader, Event::Type::kRepair, mode});
    }
    if ((flags & kFlagUnreachable) && !(w.seen & kSeenUnreachable) && !fallen) {
      w.seen |= kSeenUnreachable;
      s.unreachable.push_back(static_cast<std::int32_t>(i));
      events.push_back({now, static_cast<std::int32_t>(i), -1, Event::Type::kGoalUnreachable, mode});
    }
    if ((flags & kFlagGoal) && !(w.seen & kSeenGoal) && !fallen) {
      w.seen |= kSeenGoal;
      ++s.reached;
      events.push_back({now, static_cast<std::int32_t>(i), -1, Event::Type::kGoalReached, mode});
    }

    // mode events, debounced so a one-step hover between moves is not an event
    if (mode != w.current) {
      w.current = mode;
      w.mode_since = now;
    } else if (w.current != w.reported && step - w.mode_since >= kModeDebounceSteps) {
      w.reported = w.current;
      events.push_back({w.mode_since, static_cast<std::int32_t>(i), -1, Event::Type::kMode, w.current});
    }
    watch_[i] = w;

    // a team's goal: its leader (planned, or promoted) dissolves the
    // formation; the first in id order counts (Merge)
    if (!fallen && leader < 0 && (flags & kFlagDissolved) &&
        !team_at_goal_[static_cast<std::size_t>(world_.team_of[i])]) {
      s.team_events.push_back({now, static_cast<std::int32_t>(i), -1, Event::Type::kTeamGoal, mode});
    }
  }
  formation_block_sq_[block] = formation_sq;
}

void Observer::Merge(const SwarmState& state, std::int64_t step, double min_sep2, bool parallel) {
  // the threads' results in thread order (= UAV id order)
  const double t = static_cast<double>(step) * world_.def.sim.dt;
  double formation_max = 0.0;
  std::int64_t followers = 0;
  for (const Thread& s : threads_) {
    // (no box near: sqrt(inf) = inf leaves the minimum as it is)
    min_clearance_ = std::min({min_clearance_, s.min_clearance, std::sqrt(s.min_box_d2)});
    collisions_obstacle_ += s.collisions_obstacle;
    formation_max = std::max(formation_max, std::sqrt(s.formation_max2));
    followers += s.followers;
    reached_count_ += s.reached;
    repairs_ += s.repairs;
    unreachable_.insert(unreachable_.end(), s.unreachable.begin(), s.unreachable.end());
    passage_uavs_ += s.passage_uavs;
    if (s.narrow) {
      if (narrow_first_ < 0) narrow_first_ = step;
      narrow_last_ = step;
    }
  }
  if (parallel) {
    for (const Thread& s : threads_) events_.insert(events_.end(), s.events.begin(), s.events.end());
  }
  for (const Thread& s : threads_) {
    for (const Event& e : s.team_events) {
      const auto team = static_cast<std::size_t>(world_.team_of[static_cast<std::size_t>(e.uav)]);
      if (team_at_goal_[team]) continue;
      team_at_goal_[team] = 1;
      ++teams_at_goal_;
      events_.push_back(e);
    }
  }
  if (!time_to_goal_ && teams_at_goal_ == world_.team_count()) time_to_goal_ = t;

  summary_.t = t;
  summary_.min_separation_m.reset();
  if (std::isfinite(min_sep2)) {
    const double sep = std::sqrt(min_sep2);
    summary_.min_separation_m = sep;
    if (!min_separation_ || sep < *min_separation_) min_separation_ = sep;
  }
  double formation_sq = 0.0;
  for (double block_sq : formation_block_sq_) formation_sq += block_sq;
  formation_sq_sum_ += formation_sq;
  formation_samples_ += followers;
  formation_max_ = std::max(formation_max_, formation_max);
  summary_.formation_error_rms_m = followers > 0 ? std::sqrt(formation_sq / static_cast<double>(followers)) : 0.0;
  summary_.formation_error_max_m = formation_max;
  if (!completion_time_ && reached_count_ == world_.count - state.failed_count) completion_time_ = t;
  if (!unreachable_.empty() && !ended_) ended_ = NothingMoreHappens(state);
}

bool Observer::NothingMoreHappens(const SwarmState& state) const {
  // (a serial pass, only once some goal was proved unreachable) a team whose
  // leader cannot reach the team goal never dissolves: its followers are stranded
  std::vector<std::uint8_t> stranded(static_cast<std::size_t>(world_.team_count()), 0);
  for (std::size_t i = 0; i < watch_.size(); ++i) {
    if ((watch_[i].seen & kSeenUnreachable) && state.leader[i] < 0 && !(state.flags[i] & kFlagDissolved)) {
      stranded[static_cast<std::size_t>(world_.team_of[i])] = 1;
    }
  }
  for (std::size_t i = 0; i < watch_.size(); ++i) {
    const bool done = (watch_[i].seen & (kSeenGoal | kSeenUnreachable)) || state.failed[i] ||
                      (stranded[static_cast<std::size_t>(world_.team_of[i])] && !(state.flags[i] & kFlagDissolved));
    if (!done) return false;
  }
  return true;
}

void Observer::Fill(const SwarmState& state, Metrics& m) const {
  const double dt = world_.def.sim.dt;
  const auto n = static_cast<std::size_t>(world_.count);
  m.time_to_goal_s = time_to_goal_;
  m.completion_time_s = completion_time_;
  m.collisions_uav_obstacle = collisions_obstacle_;
  m.collisions_uav_uav = collisions_uav_;
  m.success = MissionAccomplished(state);
  m.min_separation_m = min_separation_;
  m.min_clearance_m = min_clearance_;
  double sum = 0.0;
  for (double l : path_length_) {
    sum += l;
    m.path_length_max_m = std::max(m.path_length_max_m, l);
  }
  m.path_length_mean_m = n > 0 ? sum / static_cast<double>(n) : 0.0;
  m.formation_error_rms_m =
      formation_samples_ > 0 ? std::sqrt(formation_sq_sum_ / static_cast<double>(formation_samples_)) : 0.0;
  m.formation_error_max_m = formation_max_;
  double wait_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (world_.Link(static_cast<std::int32_t>(i)).leader < 0) continue;
    const double wait = static_cast<double>(wait_steps_[i]) * dt;
    wait_sum += wait;
    m.follower_wait_max_s = std::max(m.follower_wait_max_s, wait);
  }
  m.follower_wait_mean_s = state.follower_count > 0 ? wait_sum / static_cast<double>(state.follower_count) : 0.0;
  // the first and last time any UAV was in a passage (the time() of those steps)
  m.passage_uavs = passage_uavs_;
  const double first = static_cast<double>(narrow_first_) * dt;
  const double last = static_cast<double>(narrow_last_) * dt;
  if (m.passage_uavs >= 2 && last > first) m.passage_flow_uavs_per_s = m.passage_uavs / (last - first);
  m.goals_reached = reached_count_;
  m.repairs = repairs_;
  m.planning_memory = world_.def.planner.memory_kib > 0;
  m.unreachable = unreachable_;
  std::sort(m.unreachable.begin(), m.unreachable.end());
  if (swarm_on_) m.swarm = swarm_.Averages();
}

}  // namespace triflock::sim
