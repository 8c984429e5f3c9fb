#include "triflock/sim/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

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

constexpr int kModeDebounceSteps = 10;  // a mode must hold this long to be an event

// UAVs sensed, controlled and integrated together: the block's controller
// inputs and outputs stay in the core's caches between the three passes
constexpr std::size_t kBlock = 256;
// UAVs whose formation errors are summed together: fixed blocks make the sum
// the same for any number of threads (one block below this many UAVs)
constexpr std::size_t kObserveBlock = 512;
// the UAV grid has at most max(kMinUavCells, kUavCellsPerUav * count) cells
// (two a UAV: about half the candidate pairs of one a UAV, for few empty
// cells), over a box around the swarm recomputed every kBoxRefresh steps
constexpr std::int64_t kMinUavCells = 1024;
constexpr std::int64_t kUavCellsPerUav = 2;
constexpr std::int64_t kBoxRefresh = 16;

// flags_: what the last controller output said
constexpr std::uint8_t kFlagNarrow = 1;
constexpr std::uint8_t kFlagGoal = 2;
constexpr std::uint8_t kFlagDissolved = 4;
constexpr std::uint8_t kFlagRepaired = 8;
// slot_side_: the slot of a follower is neither side's offset of the plan
constexpr std::uint8_t kSlotFromPlan = 2;
// failed_: failed at an earlier step, or failing at this one
constexpr std::uint8_t kFailed = 1;
constexpr std::uint8_t kFailing = 2;
// Watch::seen: what the metrics have already seen
constexpr std::uint8_t kSeenNarrow = 1;
constexpr std::uint8_t kSeenGoal = 2;
constexpr std::uint8_t kSeenTouching = 4;  // touching an obstacle
constexpr std::uint8_t kSeenPassage = 8;   // has been in a narrow passage
// UAVs within sensing range of a UAV kept by the pair sweep for the next
// sensing step; with more, that step asks the grid
constexpr int kCloseSlots = 1;

// The next of a UAV's close slots, counted up to kCloseSlots + 1 (= more than
// fit) by whichever thread finds a pair.
int Claim(std::uint8_t& count) {
  std::atomic_ref<std::uint8_t> c(count);
  std::uint8_t v = c.load(std::memory_order_relaxed);
  while (v <= kCloseSlots) {
    if (c.compare_exchange_weak(v, static_cast<std::uint8_t>(v + 1), std::memory_order_relaxed)) return v;
  }
  return kCloseSlots;
}
// Claim for a sweep on one thread: the same count, without the atomic.
int ClaimAlone(std::uint8_t& count) {
  if (count > kCloseSlots) return kCloseSlots;
  return count++;
}
// near_static_: an arena face or a box within sensing range
constexpr std::uint8_t kNearFace = 1;
constexpr std::uint8_t kNearBox = 2;

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point from, Clock::time_point to) { return std::chrono::duration<double>(to - from).count(); }

}  // namespace

double UniformFromIds(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t h = SplitMix(seed);
  h = SplitMix(h ^ a);
  h = SplitMix(h ^ (b * 0x9E3779B97F4A7C15ULL));
  h = SplitMix(h ^ (c * 0xD1B54A32D192ED03ULL));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}


// What one thread keeps for itself: its block's controller inputs and outputs,
// and its share of a step's results, merged in thread (= UAV id) order.
struct alignas(64) Simulation::ThreadScratch {
  std::vector<core::ControllerInput> inputs;    // kBlock
  std::vector<core::ControllerOutput> outputs;  // kBlock
  std::vector<Event> events;                    // per-UAV events of this thread's UAVs, in id order
  std::vector<Event> team_events;
  std::vector<std::uint64_t> touching;
  PhaseSeconds seconds;                         // since the start
  std::int64_t sent = 0;
  std::int64_t delivered = 0;
  std::int64_t collisions_obstacle = 0;
  std::int64_t followers = 0;
  std::int32_t reached = 0;
  std::int32_t repairs = 0;
  std::int64_t dropped = 0;                     // readings lost to faults.sensor_dropout
  double min_sep2 = 0.0;
  double min_clearance = 0.0;  // m, to the arena's faces
  double min_box_d2 = 0.0;     // m^2, to the boxes
  double formation_max2 = 0.0; // m^2
  std::int32_t passage_uavs = 0;  // UAVs in a narrow passage for the first time
  bool narrow = false;            // a UAV is in a narrow passage
};

Simulation::Simulation(const World& world, int threads, std::unique_ptr<SwarmController> controller)
    : world_(world), pool_(threads), controller_(std::move(controller)) {
  const auto n = static_cast<std::size_t>(world.count);
  // steps are counted in 32 bits per UAV (scenario format 1 allows 1e9)
  if (world.max_steps > std::numeric_limits<std::int32_t>::max()) {
    throw std::invalid_argument("sim.max_time / sim.dt: at most 2^31 - 1 steps");
  }
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 start = world.Start(static_cast<std::int32_t>(i));
    x_[i] = start.x;
    y_[i] = start.y;
    z_[i] = start.z;
  }
  next_x_.resize(n);
  next_y_.resize(n);
  next_z_.resize(n);
  if (world.sensor_period_steps > 1) held_.resize(n);
  sensor_bits_.assign(n, 0);
  mode_.assign(n, Mode::kWait);
  following_.assign(n, 0);
  leader_.resize(n);
  slot_side_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::FormationLink link = world.Link(static_cast<std::int32_t>(i));
    leader_[i] = link.leader;
    slot_side_[i] = static_cast<std::uint8_t>(link.side);
    if (leader_[i] >= 0) {
      following_[i] = 1;
      ++follower_count_;
    }
  }
  flags_.assign(n, 0);
  failed_.assign(n, 0);
  if (!world.failures.empty()) landing_z_.assign(n, 0.0);
  failing_now_.reserve(world.failures.size());
  team_at_goal_.assign(static_cast<std::size_t>(world.team_count()), 0);
  scratch_.resize(static_cast<std::size_t>(pool_.size()));
  for (ThreadScratch& s : scratch_) {
    s.inputs.resize(kBlock);
    s.outputs.resize(kBlock);
    s.events.reserve(64);
    s.team_events.reserve(8);
    s.touching.reserve(64);
  }

  const auto latency = static_cast<std::size_t>(world.latency_steps);
  sending_.assign(n, 0);
  outbox_.resize(n);
  mailbox_.resize(latency * n);
  mail_full_.assign(latency * n, 0);

  // UAV grid: at most max(kMinUavCells, kUavCellsPerUav * count) cells, planned every step over
  // the swarm's bounding box (PlanUavGrid)
  grid_budget_ = std::max(kMinUavCells, kUavCellsPerUav * static_cast<std::int64_t>(n));
  grid_start_.assign(static_cast<std::size_t>(grid_budget_) + 1, 0);
  grid_ids_.resize(n);
  grid_cell_.resize(n);
  near_static_.assign(n, kNearFace | kNearBox);  // the first step senses everything
  near_uav_.assign(n, kCloseSlots + 1);  // the first step asks the grid
  close_ids_.assign(n * kCloseSlots, 0);

  path_length_.assign(n, 0.0);
  wait_steps_.assign(n, 0);
  watch_.assign(n, Watch{});
  formation_block_sq_.assign((n + kObserveBlock - 1) / kObserveBlock, 0.0);
  controller_->Init(world_);
  // room for one event per UAV (pages are touched only when used): a
  // swarm-wide mode change does not grow the list step by step
  events_.reserve(std::max<std::size_t>(64, n));
  touching_now_.reserve(64);
  touching_pairs_.reserve(64);
}

Simulation::~Simulation() = default;

bool Simulation::MissionAccomplished() const {
  // every surviving UAV at its goal, no collision
  return reached_count_ == world_.count - failed_count_ && collisions_obstacle_ == 0 && collisions_uav_ == 0;
}

void Simulation::StartFailures() {
  // UAVs failing at this step: their controllers still tick, but from now on
  // they neither fly nor talk; they come straight down and rest
  failing_now_.clear();
  const auto now = static_cast<std::int32_t>(step_);
  for (; next_failure_ < world_.failures.size() && world_.failures[next_failure_].step <= step_; ++next_failure_) {
    const auto i = static_cast<std::size_t>(world_.failures[next_failure_].uav);
    if (failed_[i]) continue;
    failed_[i] = kFailing;
    failing_now_.push_back(static_cast<std::int32_t>(i));
    // rest on the highest box top under the UAV, or the floor
    double rest = world_.def.arena.min.z;
    for (std::int32_t id : world_.obstacles.Near({x_[i], y_[i], z_[i]})) {
      const Box& b = world_.obstacles.boxes()[static_cast<std::size_t>(id)];
      if (x_[i] >= b.min.x && x_[i] <= b.max.x && y_[i] >= b.min.y && y_[i] <= b.max.y && b.max.z <= z_[i]) {
        rest = std::max(rest, b.max.z);
      }
    }
    landing_z_[i] = std::min(z_[i], rest + world_.def.uav.radius);
    events_.push_back({now, static_cast<std::int32_t>(i), -1, Event::Type::kFailure, Mode::kFailed});
    if (watch_[i].seen & kSeenGoal) {
      watch_[i].seen = static_cast<std::uint8_t>(watch_[i].seen & ~kSeenGoal);
      --reached_count_;
    }
  }
}

namespace {

// cell index along one axis of a grid, clamped into it (monotone in v)
inline std::int32_t GridIndex(double v, double origin, double inv_cell, std::int32_t dims) {
  const double f = (v - origin) * inv_cell;
  if (!(f >= 0.0)) return 0;
  if (f >= static_cast<double>(dims - 1)) return dims - 1;
  return static_cast<std::int32_t>(f);
}

}  // namespace

void Simulation::PlanUavGrid() {
  // cells of at least the separation distance (so that a pair within it is in
  // adjacent cells) over the box [swarm_lo_, swarm_hi_], no more than the
  // budget; an axis shorter than two cells (the height of a flat swarm) is not
  // divided. Results never depend on the grid: it only finds candidates.
  const Vec3 size = swarm_hi_ - swarm_lo_;
  const double min_cell = world_.uav_cell_m * (1.0 + 1e-6);
  bool whole[3] = {false, false, false};
  double cell = min_cell;
  for (int pass = 0; pass < 3; ++pass) {
    double volume = 1.0;
    int divided = 0;
    for (int a = 0; a < 3; ++a) {
      if (whole[a]) continue;
      volume *= std::max(size[a], 1e-3);
      ++divided;
    }
    cell = divided == 0 ? min_cell
                        : std::max(min_cell, std::pow(volume / static_cast<double>(grid_budget_), 1.0 / divided));
    bool changed = false;
    for (int a = 0; a < 3; ++a) {
      if (!whole[a] && size[a] < 2.0 * cell) whole[a] = changed = true;
    }
    if (!changed) break;
  }
  for (int a = 0; a < 3; ++a) whole[a] = whole[a] || !std::isfinite(size[a]);
  for (;;) {
    // counted in double first: a huge extent must not overflow the integers
    double total = 1.0;
    for (int a = 0; a < 3; ++a) total *= whole[a] ? 1.0 : std::max(1.0, std::ceil(size[a] / cell));
    if (total <= static_cast<double>(grid_budget_)) break;
    cell *= 1.1;
  }
  for (int a = 0; a < 3; ++a) {
    grid_dims_[a] = whole[a] ? 1 : static_cast<std::int32_t>(std::max(1.0, std::ceil(size[a] / cell)));
  }
  grid_origin_ = swarm_lo_;
  for (int a = 0; a < 3; ++a) grid_inv_cell_[a] = whole[a] ? 0.0 : 1.0 / cell;
  grid_cells_ = static_cast<std::size_t>(grid_dims_[0]) * static_cast<std::size_t>(grid_dims_[1]) *
                static_cast<std::size_t>(grid_dims_[2]);
}

void Simulation::BuildUavGrid() {
  // the grid spans a box around the swarm: exact every kBoxRefresh steps, in
  // between grown by the farthest a UAV can fly in a step. A UAV outside the
  // box still lands in an edge cell, and a pair within a cell's width still in
  // adjacent cells: the box only makes the grid fit, never changes a result.
  const auto n = static_cast<std::size_t>(world_.count);
  if (step_ % kBoxRefresh == 0) {
    if (n > 0) swarm_lo_ = swarm_hi_ = {x_[0], y_[0], z_[0]};
    for (std::size_t i = 0; i < n; ++i) {
      swarm_lo_.x = std::min(swarm_lo_.x, x_[i]);
      swarm_hi_.x = std::max(swarm_hi_.x, x_[i]);
    }
    for (std::size_t i = 0; i < n; ++i) {
      swarm_lo_.y = std::min(swarm_lo_.y, y_[i]);
      swarm_hi_.y = std::max(swarm_hi_.y, y_[i]);
    }
    for (std::size_t i = 0; i < n; ++i) {
      swarm_lo_.z = std::min(swarm_lo_.z, z_[i]);
      swarm_hi_.z = std::max(swarm_hi_.z, z_[i]);
    }
  } else {
    const UavDef& uav = world_.def.uav;
    const double reach = uav.speed * std::max(1.0, uav.boost) * world_.def.sim.dt + 1e-9;
    swarm_lo_ = swarm_lo_ - Vec3{reach, reach, reach};
    swarm_hi_ = swarm_hi_ + Vec3{reach, reach, reach};
  }
  PlanUavGrid();
  // counting sort of UAV ids into row-major cells (ids ascending in a cell):
  // counts, inclusive prefix sums (= ends), then a reverse scatter that leaves
  // each cell's start behind
  std::int32_t* start = grid_start_.data();
  const std::size_t cells = grid_cells_;
  std::fill(start, start + cells, 0);
  const auto dx = static_cast<std::uint32_t>(grid_dims_[0]);
  const auto dy = static_cast<std::uint32_t>(grid_dims_[1]);
  auto cell_of = [&](std::size_t i) {
    const auto cx = static_cast<std::uint32_t>(GridIndex(x_[i], grid_origin_.x, grid_inv_cell_[0], grid_dims_[0]));
    const auto cy = static_cast<std::uint32_t>(GridIndex(y_[i], grid_origin_.y, grid_inv_cell_[1], grid_dims_[1]));
    // a flat swarm's height is one cell: no z index to compute
    const auto cz = grid_dims_[2] > 1
                        ? static_cast<std::uint32_t>(GridIndex(z_[i], grid_origin_.z, grid_inv_cell_[2], grid_dims_[2]))
                        : 0u;
    return (cz * dy + cy) * dx + cx;
  };
  std::uint32_t* cell = grid_cell_.data();  // each UAV's cell, for the scatter
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(i);
    ++start[cell[i]];
  }
  std::int32_t sum = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    sum += start[c];
    start[c] = sum;
  }
  start[cells] = sum;
  // the positions too, in cell order, for the pair sweep: they go into the
  // next-position buffers, free until the next step integrates into them
  double* sx = next_x_.data();
  double* sy = next_y_.data();
  double* sz = next_z_.data();
  for (std::size_t i = n; i-- > 0;) {
    const auto k = static_cast<std::size_t>(--start[cell[i]]);
    grid_ids_[k] = static_cast<std::int32_t>(i);
    sx[k] = x_[i];
    sy[k] = y_[i];
    sz[k] = z_[i];
  }
}

template <class Fn>
void Simulation::ForNeighbours(std::size_t i, double radius, Fn&& fn) const {
  // every UAV j != i whose centre is within `radius` of UAV i: the cells that
  // the query's box overlaps (padded against rounding), one run of cells per row
  const double px = x_[i];
  const double py = y_[i];
  const double pz = z_[i];
  const double pad = radius * (1.0 + 1e-9) + 1e-9;
  const std::int32_t x0 = GridIndex(px - pad, grid_origin_.x, grid_inv_cell_[0], grid_dims_[0]);
  const std::int32_t x1 = GridIndex(px + pad, grid_origin_.x, grid_inv_cell_[0], grid_dims_[0]);
  const std::int32_t y0 = GridIndex(py - pad, grid_origin_.y, grid_inv_cell_[1], grid_dims_[1]);
  const std::int32_t y1 = GridIndex(py + pad, grid_origin_.y, grid_inv_cell_[1], grid_dims_[1]);
  const std::int32_t z0 = GridIndex(pz - pad, grid_origin_.z, grid_inv_cell_[2], grid_dims_[2]);
  const std::int32_t z1 = GridIndex(pz + pad, grid_origin_.z, grid_inv_cell_[2], grid_dims_[2]);
  const double r2 = radius * radius;
  const std::int32_t* ids = grid_ids_.data();
  for (std::int32_t cz = z0; cz <= z1; ++cz) {
    for (std::int32_t cy = y0; cy <= y1; ++cy) {
      const auto row = (static_cast<std::size_t>(cz) * static_cast<std::size_t>(grid_dims_[1]) +
                        static_cast<std::size_t>(cy)) * static_cast<std::size_t>(grid_dims_[0]);
      const std::int32_t s1 = grid_start_[row + static_cast<std::size_t>(x1) + 1];
      for (std::int32_t s = grid_start_[row + static_cast<std::size_t>(x0)]; s < s1; ++s) {
        const auto j = static_cast<std::size_t>(ids[s]);
        if (j == i) continue;
        const double ex = x_[j] - px;
        const double ey = y_[j] - py;
        const double ez = z_[j] - pz;
        const double d2 = ex * ex + ey * ey + ez * ez;
        if (d2 <= r2) fn(j, d2);
      }
    }
  }
}

void Simulation::SenseBlock(std::size_t begin, std::size_t end, core::ControllerInput* inputs, std::int64_t* dropped) {
  const FaultsDef& faults = world_.def.faults;
  const double range = world_.def.sensors.range;
  const double radius = world_.def.uav.radius;
  const bool see_uavs = world_.def.sensors.detect_uavs;
  const Box* boxes = world_.obstacles.boxes().data();
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 p{x_[i], y_[i], z_[i]};
    double best[kDirCount];
    const std::uint8_t near = near_static_[i];
    if (near & kNearFace) {
      SenseArena(world_.def.arena, p, world_.sin_half, best);
    } else {
      for (double& b : best) b = std::numeric_limits<double>::infinity();
    }
    if (near & kNearBox) {
      for (std::int32_t id : world_.obstacles.Near(p)) {
        SenseBox(boxes[static_cast<std::size_t>(id)], p, world_.tan_half, range, best);
      }
    }
    const std::uint8_t close = near_uav_[i];
    if ((see_uavs || failed_count_ > 0) && close > 0) {
      auto sense = [&](std::size_t j) {
        if (!see_uavs && failed_[j] != kFailed) return;  // a fallen UAV is an obstacle like any other
        SenseSphere({x_[j], y_[j], z_[j]}, radius, p, world_.cos_half, world_.sin_half, best);
      };
      if (close <= kCloseSlots) {
        // the UAVs the last pair sweep found within range, at these positions
        for (std::uint8_t k = 0; k < close; ++k) sense(static_cast<std::size_t>(close_ids_[i * kCloseSlots + k]));
      } else {
        ForNeighbours(i, range + radius, [&](std::size_t j, double) { sense(j); });
      }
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
          ++*dropped;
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
    core::SensorReadings& out = inputs[i - begin].sensors;
    for (int d = 0; d < kDirCount; ++d) {
      const bool active = best[d] <= range;
      out.range_m[d] = active ? best[d] : core::kNoReading;
      if (active) bits = static_cast<std::uint8_t>(bits | (1u << d));
    }
    sensor_bits_[i] = bits;
    if (!held_.empty()) held_[i] = out;
  }
}

void Simulation::SenseThinkIntegrate() {
  // sensors sample at their own rate; between samples the last reading holds
  const bool sample = step_ % world_.sensor_period_steps == 0;
  const double t = time();
  const double dt = world_.def.sim.dt;
  const auto n = static_cast<std::size_t>(world_.count);
  const auto slot = static_cast<std::size_t>(step_ % world_.latency_steps);
  core::Message* mail = mailbox_.data() + slot * n;
  std::uint8_t* full = mail_full_.data() + slot * n;
  pool_.ForThreads(world_.count, ThreadPool::kMinPerThread, [&](std::int64_t begin, std::int64_t end, int thread) {
    ThreadScratch& s = scratch_[static_cast<std::size_t>(thread)];
    core::ControllerInput* in = s.inputs.data();
    core::ControllerOutput* out = s.outputs.data();

    for (auto b = static_cast<std::size_t>(begin); b < static_cast<std::size_t>(end); b += kBlock) {
      const std::size_t e = std::min(static_cast<std::size_t>(end), b + kBlock);
      // sense
      const auto t0 = Clock::now();
      if (sample) {
        SenseBlock(b, e, in, &s.dropped);
      } else {
        for (std::size_t i = b; i < e; ++i) in[i - b].sensors = held_[i];
      }
      // think: deliver the message due now (at most one), then tick the controllers
      const auto t1 = Clock::now();
      for (std::size_t i = b; i < e; ++i) {
        core::ControllerInput& input = in[i - b];
        input.time_s = t;
        input.position = {x_[i], y_[i], z_[i]};
        near_uav_[i] = 0;  // found again by this step's metrics
        if (full[i]) {
          full[i] = 0;
          input.inbox = mail + i;
          input.inbox_count = 1;
          ++s.delivered;
        } else {
          input.inbox = nullptr;
          input.inbox_count = 0;
        }
      }
      controller_->Step(world_, static_cast<std::int32_t>(b), static_cast<std::int32_t>(e), in, out);
      for (std::size_t i = b; i < e; ++i) {
        core::ControllerOutput& o = out[i - b];
        if (failed_[i]) {
          // a failed UAV: no control, no radio; it comes straight down
          o = core::ControllerOutput{};
          o.target = {x_[i], y_[i], landing_z_[i]};
          o.speed_mps = world_.def.uav.speed;
          o.mode = Mode::kFailed;
          o.dissolved = true;
        }
        mode_[i] = o.mode;
        flags_[i] = static_cast<std::uint8_t>((o.in_narrow ? kFlagNarrow : 0) | (o.goal_reached ? kFlagGoal : 0) |
                                              (o.dissolved ? kFlagDissolved : 0) | (o.repaired ? kFlagRepaired : 0));
        if (o.leader != leader_[i]) {
          // a repair: the slot relative to the new leader (World::SlotOffset)
          leader_[i] = o.leader;
          const core::FormationLink link = world_.Link(static_cast<std::int32_t>(i));
          slot_side_[i] = link.leader == o.leader ? static_cast<std::uint8_t>(link.side) : kSlotFromPlan;
        }
        sending_[i] = o.send ? 1 : 0;
        if (o.send) {
          outbox_[i] = o.message;
          ++s.sent;
        }
      }
      // integrate into the next positions (this step's stay visible to the radio)
      const auto t2 = Clock::now();
      for (std::size_t i = b; i < e; ++i) {
        const core::ControllerOutput& o = out[i - b];
        const double ex = o.target.x - x_[i];
        const double ey = o.target.y - y_[i];
        const double ez = o.target.z - z_[i];
        const double dist = std::sqrt(ex * ex + ey * ey + ez * ez);
        const double reach = o.speed_mps * dt;
        double moved;
        if (dist <= reach + 1e-9) {
          next_x_[i] = o.target.x;
          next_y_[i] = o.target.y;
          next_z_[i] = o.target.z;
          moved = dist;
        } else {
          const double f = reach / dist;
          next_x_[i] = x_[i] + ex * f;
          next_y_[i] = y_[i] + ey * f;
          next_z_[i] = z_[i] + ez * f;
          moved = reach;
        }
        path_length_[i] += moved;
        following_[i] = (o.leader >= 0 && !o.dissolved) ? 1 : 0;
      }
      const auto t3 = Clock::now();
      s.seconds.sense += Seconds(t0, t1);
      s.seconds.control += Seconds(t1, t2);
      s.seconds.integrate += Seconds(t2, t3);
    }
  });
}

void Simulation::Radio() {
  // one-way broadcasts: each UAV hears this step's message of its leader when
  // in range and not lost (counter-based draw: the same for any thread split);
  // it is delivered latency_steps from now
  const auto n = static_cast<std::size_t>(world_.count);
  const auto slot = static_cast<std::size_t>(step_ % world_.latency_steps);
  core::Message* mail = mailbox_.data() + slot * n;
  std::uint8_t* full = mail_full_.data() + slot * n;
  const CommsDef& comms = world_.def.comms;
  const double range2 = comms.range * comms.range;
  const std::int32_t* leaders = leader_.data();
  pool_.ForThreads(world_.count, 4 * ThreadPool::kMinPerThread, [&](std::int64_t begin, std::int64_t end, int thread) {
    const auto t0 = Clock::now();
    for (auto f = static_cast<std::size_t>(begin); f < static_cast<std::size_t>(end); ++f) {
      // a UAV listens to the leader its controller follows now (a repaired
      // tree differs from the plan); a failed one hears nothing
      const std::int32_t leader = leaders[f];
      if (leader < 0 || failed_[f]) continue;
      const auto l = static_cast<std::size_t>(leader);
      if (!sending_[l]) continue;
      const double ex = x_[f] - x_[l];
      const double ey = y_[f] - y_[l];
      const double ez = z_[f] - z_[l];
      if (ex * ex + ey * ey + ez * ez > range2) continue;
      if (comms.loss > 0.0 &&
          UniformFromIds(world_.def.seed, l, outbox_[l].sequence, static_cast<std::uint64_t>(f)) < comms.loss) {
        continue;
      }
      mail[f] = outbox_[l];
      full[f] = 1;
    }
    scratch_[static_cast<std::size_t>(thread)].seconds.radio += Seconds(t0, Clock::now());
  });
  std::int64_t sent = 0;
  for (ThreadScratch& s : scratch_) {
    sent += s.sent;
    s.sent = 0;
    messages_delivered_ += s.delivered;
    s.delivered = 0;
    readings_dropped_ += s.dropped;
    s.dropped = 0;
  }
  step_messages_ = sent;
  messages_sent_ += sent;
}

void Simulation::SweepPairs() {
  // every pair of UAVs within the separation distance, once: cell by cell, the
  // UAVs of a cell meet each other and those of the 13 cells "ahead" of it
  // (cells are at least that distance wide). The results (a minimum, a set of
  // pairs, flags) do not depend on the order, so rows of cells are split
  // between the threads.
  const auto n = static_cast<std::size_t>(world_.count);
  const double sense = world_.def.sensors.range + world_.def.uav.radius;
  const double sense2 = sense * sense;  // as ForNeighbours computes it
  const double radius = world_.def.uav.radius;
  const double contact2 = 4.0 * radius * radius;
  // who will see another UAV (every UAV with detect_uavs; else fallen ones only)
  const bool see_uavs = world_.def.sensors.detect_uavs || failed_count_ > 0;
  const std::int32_t dx = grid_dims_[0];
  const std::int32_t dy = grid_dims_[1];
  const std::int32_t dz = grid_dims_[2];
  const std::int64_t rows = std::int64_t{dy} * dz;
  // threads only for a swarm worth it (the rows of an empty arena are cheap)
  const bool parallel = pool_.ChunksFor(world_.count, ThreadPool::kMinPerThread) > 1;
  pool_.ForThreads(rows, parallel ? 1 : rows + 1, [&](std::int64_t first_row, std::int64_t last_row, int thread) {
    const auto t0 = Clock::now();
    ThreadScratch& s = scratch_[static_cast<std::size_t>(thread)];
    const std::int32_t* ids = grid_ids_.data();
    const std::int32_t* start = grid_start_.data();
    // positions in cell order (BuildUavGrid): runs of cells are runs of memory
    const double* xs = next_x_.data();
    const double* ys = next_y_.data();
    const double* zs = next_z_.data();
    std::uint8_t* near = near_uav_.data();
    std::int32_t* close = close_ids_.data();
    double min_sep2 = s.min_sep2;  // over every candidate pair; only meaningful when <= r2
    // a pair within either distance (the rare case: kept out of the sweep's loop)
    const double hit2 = see_uavs ? std::max(contact2, sense2) : contact2;
    auto pair = [&](std::size_t i, std::size_t j, double d2) __attribute__((noinline)) {
      // the rare cases: a contact, or a UAV the other's sensors can see
      if (d2 < contact2) s.touching.push_back(static_cast<std::uint64_t>(std::min(i, j)) * n + std::max(i, j));
      if (see_uavs && d2 <= sense2) {
        // each side counts the other; the first few are kept (a slot is taken
        // by one thread only, whichever finds the pair: the set is the same)
        // (one thread: no other writer, so no atomic read-modify-write)
        const int at_i = parallel ? Claim(near[i]) : ClaimAlone(near[i]);
        if (at_i < kCloseSlots) close[i * kCloseSlots + static_cast<std::size_t>(at_i)] = static_cast<std::int32_t>(j);
        const int at_j = parallel ? Claim(near[j]) : ClaimAlone(near[j]);
        if (at_j < kCloseSlots) close[j * kCloseSlots + static_cast<std::size_t>(at_j)] = static_cast<std::int32_t>(i);
      }
    };
    auto visit = [&](std::int32_t at, std::int32_t from, std::int32_t to) __attribute__((always_inline)) {
      const double px = xs[at];
      const double py = ys[at];
      const double pz = zs[at];
      for (std::int32_t k = from; k < to; ++k) {
        const double ex = xs[k] - px;
        const double ey = ys[k] - py;
        const double ez = zs[k] - pz;
        const double d2 = ex * ex + ey * ey + ez * ez;
        min_sep2 = std::min(min_sep2, d2);
        if (d2 <= hit2) {  // pair() tells a contact from a UAV in sight
          pair(static_cast<std::size_t>(ids[at]), static_cast<std::size_t>(ids[k]), d2);
        }
      }
    };
    for (std::int64_t row = first_row; row < last_row; ++row) {
      const auto y = static_cast<std::int32_t>(row % dy);
      const auto z = static_cast<std::int32_t>(row / dy);
      const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(dx);
      for (std::int32_t x = 0; x < dx; ++x) {
        const std::size_t c = base + static_cast<std::size_t>(x);
        const std::int32_t a = start[c];
        const std::int32_t b = start[c + 1];
        if (a == b) continue;
        // the cells ahead: the next of the row, three of the next row, nine of the next layer
        std::int32_t run_from[5];
        std::int32_t run_to[5];
        int runs = 0;
        if (x + 1 < dx) {
          run_from[runs] = b;
          run_to[runs++] = start[c + 2];
        }
        const std::size_t x0 = static_cast<std::size_t>(std::max(x - 1, 0));
        const std::size_t x1 = static_cast<std::size_t>(std::min(x + 1, dx - 1));
        auto add_row = [&](std::int32_t zz, std::int32_t yy) {
          const std::size_t r = (static_cast<std::size_t>(zz) * static_cast<std::size_t>(dy) + static_cast<std::size_t>(yy)) *
                                static_cast<std::size_t>(dx);
          run_from[runs] = start[r + x0];
          run_to[runs++] = start[r + x1 + 1];
        };
        if (y + 1 < dy) add_row(z, y + 1);
        if (z + 1 < dz) {
          for (std::int32_t yy = std::max(y - 1, 0); yy <= std::min(y + 1, dy - 1); ++yy) add_row(z + 1, yy);
        }
        for (std::int32_t k = a; k < b; ++k) {
          visit(k, k + 1, b);
          for (int r = 0; r < runs; ++r) visit(k, run_from[r], run_to[r]);
        }
      }
    }
    s.min_sep2 = min_sep2;
    s.seconds.metrics += Seconds(t0, Clock::now());
  });
}

void Simulation::Observe() {
  const auto n = static_cast<std::size_t>(world_.count);
  const double t = time();  // after this step
  const auto now = static_cast<std::int32_t>(step_);
  const double radius = world_.def.uav.radius;
  const double range = world_.def.sensors.range;
  const double box_range2 = range * range * (1.0 + 1e-9);  // SenseBox's test
  const double radius2_margin = radius * radius * (1.0 + 1e-6);  // beyond it, sqrt(d2) >= radius
  const Box* boxes = world_.obstacles.boxes().data();
  const auto t0 = Clock::now();
  BuildUavGrid();
  const auto t1 = Clock::now();
  scratch_[0].seconds.index += Seconds(t0, t1);

  for (ThreadScratch& s : scratch_) {
    s.events.clear();
    s.team_events.clear();
    s.touching.clear();
    s.collisions_obstacle = 0;
    s.followers = 0;
    s.reached = 0;
    s.repairs = 0;
    s.min_sep2 = std::numeric_limits<double>::infinity();
    s.min_clearance = 1e300;
    s.min_box_d2 = std::numeric_limits<double>::infinity();
    s.formation_max2 = 0.0;
    s.passage_uavs = 0;
    s.narrow = false;
  }
  // separation, UAV-UAV contacts and who will see another UAV
  SweepPairs();
  // new UAV-UAV contacts, in pair order (before the per-UAV events)
  {
    std::vector<std::uint64_t>& touching = touching_now_;
    touching.clear();
    for (const ThreadScratch& s : scratch_) touching.insert(touching.end(), s.touching.begin(), s.touching.end());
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

  const auto blocks = static_cast<std::int64_t>(formation_block_sq_.size());
  const bool parallel = pool_.ChunksFor(world_.count, ThreadPool::kMinPerThread) > 1;
  pool_.ForThreads(blocks, parallel ? 1 : blocks + 1, [&](std::int64_t first, std::int64_t last, int thread) {
    const auto ta = Clock::now();
    ThreadScratch& s = scratch_[static_cast<std::size_t>(thread)];
    // per-UAV events in id order: one pass appends them straight to the
    // step's list (a million UAVs reporting their first mode at once would
    // otherwise be held twice); threads keep theirs for the merge below
    std::vector<Event>& events = parallel ? s.events : events_;
    for (auto block = static_cast<std::size_t>(first); block < static_cast<std::size_t>(last); ++block) {
      const std::size_t begin = block * kObserveBlock;
      const std::size_t end = std::min(n, begin + kObserveBlock);
      double formation_sq = 0.0;
      for (std::size_t i = begin; i < end; ++i) {
        // obstacle contact and clearance (and what the next step's sensors can see),
        // formation error, waiting, passages, goals
        const Vec3 p{x_[i], y_[i], z_[i]};
        // clearance = min(faces, boxes): the boxes' squared distances are
        // compared, one square root at the end (sqrt is monotone and exact
        // to the last bit, so the minimum is the same)
        const double faces = DistanceToArenaFaces(world_.def.arena, p);
        double box_d2 = std::numeric_limits<double>::infinity();
        std::uint8_t near = faces <= range ? kNearFace : 0;
        for (std::int32_t id : world_.obstacles.Near(p)) {
          const Vec3 g = BoxGaps(boxes[static_cast<std::size_t>(id)], p);
          box_d2 = std::min(box_d2, g.x * g.x + g.y * g.y + g.z * g.z);
        }
        if (box_d2 <= box_range2) near |= kNearBox;
        near_static_[i] = near;
        const bool fallen = failed_[i] != 0;  // rests on what is below it
        if (!fallen) {
          s.min_clearance = std::min(s.min_clearance, faces);
          s.min_box_d2 = std::min(s.min_box_d2, box_d2);
        }
        const bool touching_now =
            !fallen && (faces < radius || (box_d2 < radius2_margin && std::sqrt(box_d2) < radius));
        Watch w = watch_[i];
        if (touching_now && !(w.seen & kSeenTouching)) {
          ++s.collisions_obstacle;
          events.push_back({now, static_cast<std::int32_t>(i), -1, Event::Type::kCollisionObstacle, mode_[i]});
        }
        w.seen = static_cast<std::uint8_t>(touching_now ? (w.seen | kSeenTouching) : (w.seen & ~kSeenTouching));

        if (following_[i]) {
          const std::int32_t leader = leader_[i];
          const auto l = static_cast<std::size_t>(leader);
          const std::uint8_t side = slot_side_[i];
          const Vec3 offset = side < kSlotFromPlan ? world_.slot_offset_of_side[side]
                                                   : world_.SlotOffset(static_cast<std::int32_t>(i), leader);
          const Vec3 slot = Vec3{x_[l], y_[l], z_[l]} + offset;
          const Vec3 e = p - slot;
          const double e2 = core::Dot(e, e);
          formation_sq += e2;
          s.formation_max2 = std::max(s.formation_max2, e2);  // sqrt at the end: the same maximum
          ++s.followers;
          if (mode_[i] == Mode::kWait) ++wait_steps_[i];
        }

        const std::uint8_t flags = flags_[i];
        const bool narrow = flags & kFlagNarrow;
        if (narrow != static_cast<bool>(w.seen & kSeenNarrow)) {
          events.push_back({now, static_cast<std::int32_t>(i), -1,
                            narrow ? Event::Type::kNarrowEnter : Event::Type::kNarrowExit, mode_[i]});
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
          events.push_back({now, static_cast<std::int32_t>(i), leader_[i], Event::Type::kRepair, mode_[i]});
        }
        if ((flags & kFlagGoal) && !(w.seen & kSeenGoal) && !fallen) {
          w.seen |= kSeenGoal;
          ++s.reached;
          events.push_back({now, static_cast<std::int32_t>(i), -1, Event::Type::kGoalReached, mode_[i]});
        }

        // mode events, debounced so a one-step hover between moves is not an event
        const Mode mode = mode_[i];
        if (mode != w.current) {
          w.current = mode;
          w.mode_since = static_cast<std::int32_t>(step_);
        } else if (w.current != w.reported && step_ - w.mode_since >= kModeDebounceSteps) {
          w.reported = w.current;
          events.push_back({w.mode_since, static_cast<std::int32_t>(i), -1, Event::Type::kMode, w.current});
        }
        watch_[i] = w;

        // a team's goal: its leader (planned, or promoted) dissolves the
        // formation; the first in id order counts (merged below)
        if (!fallen && leader_[i] < 0 && (flags & kFlagDissolved) &&
            !team_at_goal_[static_cast<std::size_t>(world_.team_of[i])]) {
          s.team_events.push_back({now, static_cast<std::int32_t>(i), -1, Event::Type::kTeamGoal, mode_[i]});
        }
      }
      formation_block_sq_[block] = formation_sq;
    }
    s.seconds.metrics += Seconds(ta, Clock::now());
  });

  // merge the threads' results in thread order (= UAV id order)
  const auto t2 = Clock::now();
  double min_sep2 = std::numeric_limits<double>::infinity();
  double formation_max = 0.0;
  std::int64_t followers = 0;
  for (const ThreadScratch& s : scratch_) {
    min_sep2 = std::min(min_sep2, s.min_sep2);
    min_clearance_ = std::min(min_clearance_, s.min_clearance);
    if (s.min_box_d2 < std::numeric_limits<double>::infinity()) {
      min_clearance_ = std::min(min_clearance_, std::sqrt(s.min_box_d2));
    }
    collisions_obstacle_ += s.collisions_obstacle;
    formation_max = std::max(formation_max, std::sqrt(s.formation_max2));
    followers += s.followers;
    reached_count_ += s.reached;
    repairs_ += s.repairs;
    passage_uavs_ += s.passage_uavs;
    if (s.narrow) {
      if (narrow_first_ < 0) narrow_first_ = step_;
      narrow_last_ = step_;
    }
  }
  if (min_sep2 > world_.uav_cell_m * world_.uav_cell_m) min_sep2 = std::numeric_limits<double>::infinity();
  if (parallel) {
    for (const ThreadScratch& s : scratch_) events_.insert(events_.end(), s.events.begin(), s.events.end());
  }
  for (const ThreadScratch& s : scratch_) {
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
  summary_.messages_sent = step_messages_;
  if (!completion_time_ && reached_count_ == world_.count - failed_count_) completion_time_ = t;
  scratch_[0].seconds.metrics += Seconds(t2, Clock::now());
}

void Simulation::Step() {
  if (finished_) return;
  events_.clear();
  if (step_ == 0) {
    const auto t0 = Clock::now();
    BuildUavGrid();
    scratch_[0].seconds.index += Seconds(t0, Clock::now());
  }
  StartFailures();
  SenseThinkIntegrate();
  for (std::int32_t i : failing_now_) {
    failed_[static_cast<std::size_t>(i)] = kFailed;
    ++failed_count_;
  }
  Radio();
  x_.swap(next_x_);
  y_.swap(next_y_);
  z_.swap(next_z_);
  ++step_;
  Observe();
  if (completion_time_ || step_ >= world_.max_steps) finished_ = true;
  PhaseSeconds total;
  for (const ThreadScratch& s : scratch_) {
    total.index += s.seconds.index;
    total.sense += s.seconds.sense;
    total.control += s.seconds.control;
    total.radio += s.seconds.radio;
    total.integrate += s.seconds.integrate;
    total.metrics += s.seconds.metrics;
  }
  phase_total_ = total;
}

Metrics Simulation::metrics() const {
  const double dt = world_.def.sim.dt;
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
  for (std::size_t i = 0; i < n; ++i) {
    if (world_.Link(static_cast<std::int32_t>(i)).leader < 0) continue;
    const double wait = static_cast<double>(wait_steps_[i]) * dt;
    wait_sum += wait;
    m.follower_wait_max_s = std::max(m.follower_wait_max_s, wait);
  }
  m.follower_wait_mean_s = follower_count_ > 0 ? wait_sum / static_cast<double>(follower_count_) : 0.0;
  // the first and last time any UAV was in a passage (the time() of those steps)
  m.passage_uavs = passage_uavs_;
  const double first = static_cast<double>(narrow_first_) * dt;
  const double last = static_cast<double>(narrow_last_) * dt;
  if (m.passage_uavs >= 2 && last > first) m.passage_flow_uavs_per_s = m.passage_uavs / (last - first);
  m.sensor_faults = controller_->FaultCount();
  m.goals_reached = reached_count_;
  m.uav_failures = failed_count_;
  m.repairs = repairs_;
  m.readings_dropped = readings_dropped_;
  return m;
}

}  // namespace triflock::sim
