#include "triflock/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "triflock/sim/geometry.hpp"

namespace triflock::sim {

using core::Dir;
using core::kDirCount;
using core::Mode;

const char* EventTypeName(Event::Type type) {
  switch (type) {
    case Event::Type::kMode: return "mode";
    case Event::Type::kWaypoint: return "waypoint";
    case Event::Type::kTeamGoal: return "team_goal";
    case Event::Type::kGoalReached: return "goal_reached";
    case Event::Type::kCollisionObstacle: return "collision_obstacle";
    case Event::Type::kCollisionUav: return "collision_uav";
    case Event::Type::kNarrowEnter: return "narrow_enter";
    case Event::Type::kNarrowExit: return "narrow_exit";
    case Event::Type::kFailure: return "failure";
    case Event::Type::kRepair: return "repair";
  }
  return "mode";
}

namespace {

std::uint64_t SplitMix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint32_t CellHash(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  const std::uint64_t h = SplitMix(static_cast<std::uint64_t>(ix) * 0x9E3779B185EBCA87ULL ^
                                   static_cast<std::uint64_t>(iy) * 0xC2B2AE3D27D4EB4FULL ^
                                   static_cast<std::uint64_t>(iz) * 0x165667B19E3779F9ULL);
  return static_cast<std::uint32_t>(h);
}

constexpr int kModeDebounceSteps = 10;  // a mode must hold this long to be an event

}  // namespace

double UniformFromIds(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t h = SplitMix(seed);
  h = SplitMix(h ^ a);
  h = SplitMix(h ^ (b * 0x9E3779B97F4A7C15ULL));
  h = SplitMix(h ^ (c * 0xD1B54A32D192ED03ULL));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

Simulation::Simulation(const World& world, int threads, std::unique_ptr<SwarmController> controller)
    : world_(world), pool_(threads), controller_(std::move(controller)) {
  const auto n = static_cast<std::size_t>(world.count);
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    x_[i] = world.starts[i].x;
    y_[i] = world.starts[i].y;
    z_[i] = world.starts[i].z;
  }
  readings_.resize(n);
  sensor_bits_.assign(n, 0);
  inputs_.resize(n);
  outputs_.resize(n);
  mode_.assign(n, Mode::kWait);
  following_.assign(n, 0);
  leader_.assign(n, -1);
  for (std::size_t i = 1; i < n; ++i) {
    following_[i] = 1;
    leader_[i] = world.links[i].leader;
  }
  failed_.assign(n, 0);
  landing_z_.assign(n, 0.0);
  dropped_.assign(n, 0);
  listener_start_.assign(n + 1, 0);
  listener_ids_.resize(n);
  inbox_.resize(n * kInboxCapacity);
  inbox_count_.assign(n, 0);
  std::uint32_t table = 16;
  while (table < 2 * n) table <<= 1;
  grid_mask_ = table - 1;
  grid_start_.assign(table + 1, 0);
  grid_ids_.resize(n);
  grid_bucket_.resize(n);
  path_length_.assign(n, 0.0);
  wait_time_.assign(n, 0.0);
  touching_obstacle_.assign(n, 0);
  narrow_first_.assign(n, -1.0);
  narrow_last_.assign(n, -1.0);
  in_narrow_.assign(n, 0);
  goal_reached_.assign(n, 0);
  reported_mode_.assign(n, Mode::kWait);
  current_mode_.assign(n, Mode::kWait);
  mode_since_.assign(n, 0);
  controller_->Init(world_);
  for (std::size_t i = 0; i < n; ++i) {
    outputs_[i].target = world.starts[i];
    outputs_[i].leader = world.links[i].leader;
  }
  events_.reserve(64);
  // at most one transmission per sender per step, to at most two followers each
  in_flight_.reserve(n * static_cast<std::size_t>(2 * (world.latency_steps + 1)));
  touching_now_.reserve(64);
  touching_pairs_.reserve(64);
}

bool Simulation::MissionAccomplished() const {
  // every surviving UAV at its goal, no collision
  return reached_count_ == world_.count - failed_count_ && collisions_obstacle_ == 0 && collisions_uav_ == 0;
}

void Simulation::BuildUavGrid() {
  // counting sort of UAV ids into hash buckets of cubic cells (ids stay in order)
  const auto n = static_cast<std::size_t>(world_.count);
  const double inv = 1.0 / world_.uav_cell_m;
  const Vec3 o = world_.def.arena.min;
  std::fill(grid_start_.begin(), grid_start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto ix = static_cast<std::int64_t>(std::floor((x_[i] - o.x) * inv));
    const auto iy = static_cast<std::int64_t>(std::floor((y_[i] - o.y) * inv));
    const auto iz = static_cast<std::int64_t>(std::floor((z_[i] - o.z) * inv));
    grid_bucket_[i] = CellHash(ix, iy, iz) & grid_mask_;
    ++grid_start_[grid_bucket_[i] + 1];
  }
  for (std::size_t b = 1; b < grid_start_.size(); ++b) grid_start_[b] += grid_start_[b - 1];
  // fill with a running cursor per bucket (reuses the start array shifted by one)
  std::vector<std::int32_t>& cursor = grid_start_;
  for (std::size_t i = 0; i < n; ++i) grid_ids_[static_cast<std::size_t>(cursor[grid_bucket_[i]]++)] = static_cast<std::int32_t>(i);
  // cursor[b] now equals the old start[b + 1]: shift back
  for (std::size_t b = grid_start_.size() - 1; b > 0; --b) grid_start_[b] = grid_start_[b - 1];
  grid_start_[0] = 0;
}

template <class Fn>
void Simulation::ForNeighbours(std::size_t i, double radius, Fn&& fn) const {
  // every UAV j != i whose centre is within `radius` (<= uav_cell_m) of UAV i
  const double inv = 1.0 / world_.uav_cell_m;
  const Vec3 o = world_.def.arena.min;
  const auto ix = static_cast<std::int64_t>(std::floor((x_[i] - o.x) * inv));
  const auto iy = static_cast<std::int64_t>(std::floor((y_[i] - o.y) * inv));
  const auto iz = static_cast<std::int64_t>(std::floor((z_[i] - o.z) * inv));
  std::uint32_t seen[27];
  int seen_count = 0;
  const double r2 = radius * radius;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const std::uint32_t b = CellHash(ix + dx, iy + dy, iz + dz) & grid_mask_;
        bool dup = false;
        for (int k = 0; k < seen_count; ++k) dup = dup || seen[k] == b;
        if (dup) continue;
        seen[seen_count++] = b;
        for (std::int32_t s = grid_start_[b]; s < grid_start_[b + 1]; ++s) {
          const auto j = static_cast<std::size_t>(grid_ids_[static_cast<std::size_t>(s)]);
          if (j == i) continue;
          const double ex = x_[j] - x_[i];
          const double ey = y_[j] - y_[i];
          const double ez = z_[j] - z_[i];
          const double d2 = ex * ex + ey * ey + ez * ez;
          if (d2 <= r2) fn(j, d2);
        }
      }
    }
  }
}

void Simulation::Sense() {
  // sensors sample at their own rate; between samples the last reading holds
  if (step_ % world_.sensor_period_steps != 0) return;
  const double range = world_.def.sensors.range;
  const double radius = world_.def.uav.radius;
  const bool see_uavs = world_.def.sensors.detect_uavs;
  const auto& boxes = world_.obstacles.boxes();
  const FaultsDef& faults = world_.def.faults;
  pool_.For(world_.count, [&](std::int64_t begin, std::int64_t end) {
    for (auto i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i) {
      const Vec3 p{x_[i], y_[i], z_[i]};
      double best[kDirCount];
      for (int d = 0; d < kDirCount; ++d) best[d] = ConeToArena(world_.def.arena, p, static_cast<Dir>(d), world_.sin_half);
      for (std::int32_t id : world_.obstacles.Near(p)) {
        const Box& b = boxes[static_cast<std::size_t>(id)];
        for (int d = 0; d < kDirCount; ++d) {
          const double r = ConeToBox(b, p, static_cast<Dir>(d), world_.tan_half);
          if (r >= 0.0 && r < best[d]) best[d] = r;
        }
      }
      if (see_uavs || failed_count_ > 0) {
        ForNeighbours(i, range + radius, [&](std::size_t j, double) {
          if (!see_uavs && !failed_[j]) return;  // a fallen UAV is an obstacle like any other
          const Vec3 c{x_[j], y_[j], z_[j]};
          for (int d = 0; d < kDirCount; ++d) {
            const double r = ConeToSphere(c, radius, p, static_cast<Dir>(d), world_.cos_half, world_.sin_half);
            if (r >= 0.0 && r < best[d]) best[d] = r;
          }
        });
      }
      // sensor faults: a seen reading may drop out or carry Gaussian noise
      // (counter-based draws from seed, step, UAV and sensor: thread-order free)
      if (faults.sensor_dropout > 0.0 || faults.sensor_noise > 0.0) {
        for (int d = 0; d < kDirCount; ++d) {
          if (!(best[d] <= range)) continue;
          const std::uint64_t key = static_cast<std::uint64_t>(i) * kDirCount + static_cast<std::uint64_t>(d);
          if (faults.sensor_dropout > 0.0 &&
              UniformFromIds(world_.def.seed, 0x5e05u, static_cast<std::uint64_t>(step_), key) < faults.sensor_dropout) {
            best[d] = 1e300;
            ++dropped_[i];
            continue;
          }
          if (faults.sensor_noise > 0.0) {
            const double u1 = UniformFromIds(world_.def.seed, 0x401eu, static_cast<std::uint64_t>(step_), key);
            const double u2 = UniformFromIds(world_.def.seed, 0x401fu, static_cast<std::uint64_t>(step_), key);
            const double gauss = std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * core::kPi * u2);
            best[d] = std::max(0.0, best[d] + faults.sensor_noise * gauss);
          }
        }
      }
      std::uint8_t bits = 0;
      for (int d = 0; d < kDirCount; ++d) {
        const bool active = best[d] <= range;
        readings_[i].range_m[d] = active ? best[d] : core::kNoReading;
        if (active) bits = static_cast<std::uint8_t>(bits | (1u << d));
      }
      sensor_bits_[i] = bits;
    }
  });
}

void Simulation::Think() {
  // deliver the messages due now
  std::fill(inbox_count_.begin(), inbox_count_.end(), 0);
  while (in_flight_head_ < in_flight_.size() && in_flight_[in_flight_head_].deliver_step <= step_) {
    const Pending& p = in_flight_[in_flight_head_];
    const auto r = static_cast<std::size_t>(p.receiver);
    if (inbox_count_[r] < kInboxCapacity) {
      inbox_[r * kInboxCapacity + inbox_count_[r]++] = p.message;
      ++messages_delivered_;
    } else {
      ++inbox_overflow_;
    }
    ++in_flight_head_;
  }
  // drop the delivered prefix in place once it is most of the buffer (no allocation)
  if (in_flight_head_ > 0 && in_flight_head_ * 2 >= in_flight_.size()) {
    in_flight_.erase(in_flight_.begin(), in_flight_.begin() + static_cast<std::ptrdiff_t>(in_flight_head_));
    in_flight_head_ = 0;
  }
  const double t = time();
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    core::ControllerInput& in = inputs_[i];
    in.time_s = t;
    in.position = {x_[i], y_[i], z_[i]};
    in.sensors = readings_[i];
    in.inbox = inbox_.data() + i * kInboxCapacity;
    in.inbox_count = inbox_count_[i];
  }
  pool_.For(world_.count, [&](std::int64_t begin, std::int64_t end) {
    controller_->Step(world_, static_cast<std::int32_t>(begin), static_cast<std::int32_t>(end), inputs_.data(),
                      outputs_.data());
  });
  // failed UAVs: no control, no radio; they come straight down and rest
  for (; next_failure_ < world_.failures.size() && world_.failures[next_failure_].step <= step_; ++next_failure_) {
    const auto i = static_cast<std::size_t>(world_.failures[next_failure_].uav);
    if (failed_[i]) continue;
    failed_[i] = 1;
    ++failed_count_;
    // rest on the highest box top under the UAV, or the floor
    double rest = world_.def.arena.min.z;
    for (std::int32_t id : world_.obstacles.Near({x_[i], y_[i], z_[i]})) {
      const Box& b = world_.obstacles.boxes()[static_cast<std::size_t>(id)];
      if (x_[i] >= b.min.x && x_[i] <= b.max.x && y_[i] >= b.min.y && y_[i] <= b.max.y && b.max.z <= z_[i]) {
        rest = std::max(rest, b.max.z);
      }
    }
    landing_z_[i] = std::min(z_[i], rest + world_.def.uav.radius);
    events_.push_back({t, Event::Type::kFailure, static_cast<std::int32_t>(i), -1, Mode::kFailed});
    if (goal_reached_[i]) {
      goal_reached_[i] = 0;
      --reached_count_;
    }
  }
  if (failed_count_ > 0) {
    for (std::size_t i = 0; i < outputs_.size(); ++i) {
      if (!failed_[i]) continue;
      core::ControllerOutput& out = outputs_[i];
      out = core::ControllerOutput{};
      out.target = {x_[i], y_[i], landing_z_[i]};
      out.speed_mps = world_.def.uav.speed;
      out.mode = Mode::kFailed;
      out.dissolved = true;
    }
  }
}

void Simulation::Act() {
  // radio: one-way broadcasts to the sender's followers, in sender id order
  step_messages_ = 0;
  const CommsDef& comms = world_.def.comms;
  const double range2 = comms.range * comms.range;
  // who listens to whom this step (a repaired tree differs from the plan): CSR by leader
  const std::size_t n = outputs_.size();
  std::fill(listener_start_.begin(), listener_start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t l = outputs_[i].leader;
    if (l >= 0 && !failed_[i]) ++listener_start_[static_cast<std::size_t>(l) + 1];
  }
  for (std::size_t i = 1; i <= n; ++i) listener_start_[i] += listener_start_[i - 1];
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t l = outputs_[i].leader;
    if (l >= 0 && !failed_[i]) listener_ids_[static_cast<std::size_t>(listener_start_[static_cast<std::size_t>(l)]++)] = static_cast<std::int32_t>(i);
  }
  for (std::size_t i = n; i > 0; --i) listener_start_[i] = listener_start_[i - 1];
  listener_start_[0] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const core::ControllerOutput& out = outputs_[i];
    if (!out.send) continue;
    ++messages_sent_;
    ++step_messages_;
    for (std::int32_t s = listener_start_[i]; s < listener_start_[i + 1]; ++s) {
      const std::int32_t f = listener_ids_[static_cast<std::size_t>(s)];
      const auto fi = static_cast<std::size_t>(f);
      const double ex = x_[fi] - x_[i];
      const double ey = y_[fi] - y_[i];
      const double ez = z_[fi] - z_[i];
      if (ex * ex + ey * ey + ez * ez > range2) continue;
      if (comms.loss > 0.0 &&
          UniformFromIds(world_.def.seed, i, out.message.sequence, static_cast<std::uint64_t>(f)) < comms.loss) {
        continue;
      }
      in_flight_.push_back({step_ + world_.latency_steps, f, out.message});
    }
  }
}

void Simulation::Integrate() {
  const double dt = world_.def.sim.dt;
  pool_.For(world_.count, [&](std::int64_t begin, std::int64_t end) {
    for (auto i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i) {
      const core::ControllerOutput& out = outputs_[i];
      const double ex = out.target.x - x_[i];
      const double ey = out.target.y - y_[i];
      const double ez = out.target.z - z_[i];
      const double dist = std::sqrt(ex * ex + ey * ey + ez * ez);
      const double reach = out.speed_mps * dt;
      double moved;
      if (dist <= reach + 1e-9) {
        x_[i] = out.target.x;
        y_[i] = out.target.y;
        z_[i] = out.target.z;
        moved = dist;
      } else {
        const double f = reach / dist;
        x_[i] += ex * f;
        y_[i] += ey * f;
        z_[i] += ez * f;
        moved = reach;
      }
      path_length_[i] += moved;
      mode_[i] = out.mode;
      following_[i] = (out.leader >= 0 && !out.dissolved) ? 1 : 0;
      leader_[i] = following_[i] ? out.leader : -1;
    }
  });
}

void Simulation::Observe() {
  const auto n = static_cast<std::size_t>(world_.count);
  const double t = time();  // after this step
  const double dt = world_.def.sim.dt;
  const double radius = world_.def.uav.radius;
  const auto& boxes = world_.obstacles.boxes();
  BuildUavGrid();

  // separation and UAV-UAV contacts (pairs i < j)
  double min_sep2 = std::numeric_limits<double>::infinity();
  std::vector<std::uint64_t>& touching = touching_now_;
  touching.clear();
  const double contact2 = 4.0 * radius * radius;
  for (std::size_t i = 0; i < n; ++i) {
    ForNeighbours(i, world_.uav_cell_m, [&](std::size_t j, double d2) {
      if (j < i) return;
      min_sep2 = std::min(min_sep2, d2);
      if (d2 < contact2) touching.push_back(static_cast<std::uint64_t>(i) * n + j);
    });
  }
  std::sort(touching.begin(), touching.end());
  for (std::uint64_t key : touching) {
    if (!std::binary_search(touching_pairs_.begin(), touching_pairs_.end(), key)) {
      ++collisions_uav_;
      events_.push_back({t, Event::Type::kCollisionUav, static_cast<std::int32_t>(key / n),
                         static_cast<std::int32_t>(key % n), Mode::kCruise});
    }
  }
  touching_pairs_.swap(touching);
  summary_.t = t;
  summary_.min_separation_m.reset();
  if (std::isfinite(min_sep2)) {
    const double sep = std::sqrt(min_sep2);
    summary_.min_separation_m = sep;
    if (!min_separation_ || sep < *min_separation_) min_separation_ = sep;
  }

  // per UAV: obstacle contact and clearance, formation error, waiting, passages, goals
  double formation_sq = 0.0;
  double formation_max = 0.0;
  std::int64_t followers = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p{x_[i], y_[i], z_[i]};
    double clearance = DistanceToArenaFaces(world_.def.arena, p);
    for (std::int32_t id : world_.obstacles.Near(p)) {
      clearance = std::min(clearance, DistanceToBox(boxes[static_cast<std::size_t>(id)], p));
    }
    if (!failed_[i]) min_clearance_ = std::min(min_clearance_, clearance);  // a fallen UAV rests on the floor
    const bool touching_now = clearance < radius && !failed_[i];  // a fallen UAV rests on what is below it
    if (touching_now && !touching_obstacle_[i]) {
      ++collisions_obstacle_;
      events_.push_back({t, Event::Type::kCollisionObstacle, static_cast<std::int32_t>(i), -1, mode_[i]});
    }
    touching_obstacle_[i] = touching_now ? 1 : 0;

    if (following_[i]) {
      const auto l = static_cast<std::size_t>(leader_[i]);
      const Vec3 slot = Vec3{x_[l], y_[l], z_[l]} + outputs_[i].slot_offset;
      const Vec3 e = p - slot;
      const double e2 = core::Dot(e, e);
      formation_sq += e2;
      formation_max = std::max(formation_max, std::sqrt(e2));
      ++followers;
      if (mode_[i] == Mode::kWait) wait_time_[i] += dt;
    }

    const bool narrow = outputs_[i].in_narrow;
    if (narrow != static_cast<bool>(in_narrow_[i])) {
      events_.push_back({t, narrow ? Event::Type::kNarrowEnter : Event::Type::kNarrowExit, static_cast<std::int32_t>(i),
                         -1, mode_[i]});
      in_narrow_[i] = narrow ? 1 : 0;
    }
    if (narrow) {
      if (narrow_first_[i] < 0.0) narrow_first_[i] = t;
      narrow_last_[i] = t;
    }

    if (outputs_[i].repaired) {
      ++repairs_;
      events_.push_back({t, Event::Type::kRepair, static_cast<std::int32_t>(i), outputs_[i].leader, mode_[i]});
    }
    if (outputs_[i].goal_reached && !goal_reached_[i] && !failed_[i]) {
      goal_reached_[i] = 1;
      ++reached_count_;
      events_.push_back({t, Event::Type::kGoalReached, static_cast<std::int32_t>(i), -1, mode_[i]});
    }

    // mode events, debounced so a one-step hover between moves is not an event
    if (mode_[i] != current_mode_[i]) {
      current_mode_[i] = mode_[i];
      mode_since_[i] = step_;
    } else if (current_mode_[i] != reported_mode_[i] && step_ - mode_since_[i] >= kModeDebounceSteps) {
      reported_mode_[i] = current_mode_[i];
      events_.push_back({static_cast<double>(mode_since_[i]) * dt, Event::Type::kMode, static_cast<std::int32_t>(i), -1,
                         current_mode_[i]});
    }
  }
  // the team goal: the team's leader (UAV 0, or the one promoted) dissolves the formation
  for (std::size_t i = 0; i < n && !team_dissolved_; ++i) {
    if (!failed_[i] && outputs_[i].leader < 0 && outputs_[i].dissolved) {
      team_dissolved_ = true;
      time_to_goal_ = t;
      events_.push_back({t, Event::Type::kTeamGoal, static_cast<std::int32_t>(i), -1, mode_[i]});
    }
  }
  formation_sq_sum_ += formation_sq;
  formation_samples_ += followers;
  formation_max_ = std::max(formation_max_, formation_max);
  summary_.formation_error_rms_m = followers > 0 ? std::sqrt(formation_sq / static_cast<double>(followers)) : 0.0;
  summary_.formation_error_max_m = formation_max;
  summary_.messages_sent = step_messages_;
  if (!completion_time_ && reached_count_ == world_.count - failed_count_) completion_time_ = t;
}

void Simulation::Step() {
  if (finished_) return;
  events_.clear();
  if (step_ == 0) BuildUavGrid();
  Sense();
  Think();
  Act();
  Integrate();
  ++step_;
  Observe();
  if (completion_time_ || step_ >= world_.max_steps) finished_ = true;
}

Metrics Simulation::metrics() const {
  Metrics m;
  const auto n = static_cast<std::size_t>(world_.count);
  m.uav_count = world_.count;
  m.steps = step_;
  m.sim_time_s = time();
  m.time_to_goal_s = time_to_goal_;
  m.completion_time_s = completion_time_;
  m.collisions_uav_obstacle = collisions_obstacle_;
  m.collisions_uav_uav = collisions_uav_;
  m.success = MissionAccomplished();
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
  m.messages_sent = messages_sent_;
  m.messages_delivered = messages_delivered_;
  m.message_bytes = messages_sent_ * static_cast<std::int64_t>(core::kMessageBytes);
  double wait_sum = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    wait_sum += wait_time_[i];
    m.follower_wait_max_s = std::max(m.follower_wait_max_s, wait_time_[i]);
  }
  m.follower_wait_mean_s = n > 1 ? wait_sum / static_cast<double>(n - 1) : 0.0;
  double first = 1e300;
  double last = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (narrow_first_[i] < 0.0) continue;
    ++m.passage_uavs;
    first = std::min(first, narrow_first_[i]);
    last = std::max(last, narrow_last_[i]);
  }
  if (m.passage_uavs >= 2 && last > first) m.passage_flow_uavs_per_s = m.passage_uavs / (last - first);
  m.sensor_faults = controller_->FaultCount();
  m.goals_reached = reached_count_;
  m.uav_failures = failed_count_;
  m.repairs = repairs_;
  for (std::uint32_t d : dropped_) m.readings_dropped += d;
  return m;
}

}  // namespace triflock::sim
