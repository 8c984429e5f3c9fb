#include "triflock/io/bench.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "triflock/io/output_error.hpp"
#include "triflock/sim/cell_grid.hpp"
#include "triflock/sim/geometry.hpp"
#include "triflock/sim/random.hpp"
#include "triflock/sim/simulation.hpp"

namespace triflock::io {

namespace {

constexpr std::int32_t kGroupSize = 3;   // a triangle: leader and two followers
constexpr double kPitch = 4.0;           // m, lattice of group start cells
constexpr double kJitter = 1.0;          // m, a group's leader within its cell (each axis)
constexpr double kMargin = 2.0;          // m, free border of the arena
constexpr double kHeight = 3.0;          // m, arena and pillar height
constexpr double kDensity = 0.05;        // pillar volume / arena volume
constexpr double kClear = 0.6;           // m, starts and goals keep this far from pillars
constexpr int kTries = 16;               // jittered positions tried per start cell or goal

// uniform in [0, 1) from a 64-bit engine, the same on every platform
double Uniform(std::mt19937_64& rng) { return sim::UnitFromBits(rng()); }

// pillars near a point: a uniform grid of the pillars' reach-expanded boxes
class PillarLookup {
 public:
  PillarLookup(const std::vector<sim::Box>& boxes, const sim::ArenaDef& arena, double cell)
      : boxes_(boxes), origin_(arena.min), cell_(cell) {
    nx_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((arena.max.x - arena.min.x) / cell)));
    ny_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((arena.max.y - arena.min.y) / cell)));
    grid_.Bucket(static_cast<std::size_t>(nx_ * ny_), boxes.size(), [&](std::size_t i, auto&& add) {
      ForCells(boxes[i].min.x - kClear, boxes[i].max.x + kClear, boxes[i].min.y - kClear, boxes[i].max.y + kClear, add);
    });
  }
  // no pillar within kClear of p
  bool Clear(sim::Vec3 p) const {
    for (std::int32_t id : grid_.Cell(Cell(p.x, p.y))) {
      if (sim::DistanceToBox(boxes_[static_cast<std::size_t>(id)], p) <= kClear) return false;
    }
    return true;
  }

 private:
  std::int64_t Index(double v, double o, std::int64_t dims) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((v - o) / cell_)), 0, dims - 1);
  }
  std::size_t Cell(double x, double y) const {
    return static_cast<std::size_t>(Index(y, origin_.y, ny_) * nx_ + Index(x, origin_.x, nx_));
  }
  template <class Fn>
  void ForCells(double x0, double x1, double y0, double y1, Fn&& fn) const {
    for (std::int64_t y = Index(y0, origin_.y, ny_); y <= Index(y1, origin_.y, ny_); ++y) {
      for (std::int64_t x = Index(x0, origin_.x, nx_); x <= Index(x1, origin_.x, nx_); ++x) {
        fn(static_cast<std::size_t>(y * nx_ + x));
      }
    }
  }

  const std::vector<sim::Box>& boxes_;
  sim::Vec3 origin_;
  double cell_;
  std::int64_t nx_ = 1;
  std::int64_t ny_ = 1;
  sim::CellGrid grid_;  // each cell's pillars (by their reach-expanded boxes)
};

double PeakRssMib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  }
  return 0.0;
}

}  // namespace

BenchWorldDef MakeBenchWorld(const BenchOptions& o) {
  if (o.uavs <= 0) throw std::invalid_argument("bench: --uavs must be positive");
  if (o.obstacles < 0) throw std::invalid_argument("bench: --obstacles must not be negative");
  if (!(o.pillar_size_m >= 0.0) || o.pillar_size_m > 1e3) throw std::invalid_argument("bench: --pillar-size out of range");
  const std::int64_t group_count = (o.uavs + kGroupSize - 1) / kGroupSize;
  BenchWorldDef w;
  sim::WorldDef& def = w.base;
  def.name = "bench";
  def.seed = o.seed;
  def.planner.memory_kib = o.memory_kib;
  def.sim.max_time = 1e6;  // the bench decides how long to fly
  std::mt19937_64 rng(o.seed);

  // spare start cells for the ones a pillar takes; more if the forest took too many
  for (double spare = 1.15;; spare *= 1.2) {
    const auto side_cells = static_cast<std::int64_t>(std::ceil(std::sqrt(static_cast<double>(group_count) * spare)));
    const double side = static_cast<double>(side_cells) * kPitch;
    const double swarm_width = side + 2.0 * kMargin;  // the swarm's square, [-margin, side + margin]
    // the forest: full-height square pillars, 5% of the volume. By default
    // they fill the swarm's square (their size follows); with a given size
    // they fill a square of their own, around the swarm's when larger
    const double forest_width =
        o.pillar_size_m > 0.0 ? std::sqrt(static_cast<double>(o.obstacles) * o.pillar_size_m * o.pillar_size_m / kDensity)
                              : swarm_width;
    const double width = std::max(swarm_width, forest_width);
    const double border = kMargin + 0.5 * (width - swarm_width);
    def.arena.min = {-border, -border, 0.0};
    def.arena.max = {side + border, side + border, kHeight};
    def.obstacles.clear();
    w.pillar_size_m = o.pillar_size_m > 0.0 ? o.pillar_size_m
                      : o.obstacles > 0    ? std::sqrt(kDensity * width * width / static_cast<double>(o.obstacles))
                                           : 0.0;
    const double half = 0.5 * w.pillar_size_m;
    def.obstacles.reserve(static_cast<std::size_t>(o.obstacles));
    const double forest_min = 0.5 * side - 0.5 * forest_width;  // the forest's square, centred on the swarm's
    for (std::int64_t m = 0; m < o.obstacles; ++m) {
      const double cx = forest_min + half + (forest_width - w.pillar_size_m) * Uniform(rng);
      const double cy = forest_min + half + (forest_width - w.pillar_size_m) * Uniform(rng);
      def.obstacles.push_back({{cx - half, cy - half, 0.0}, {cx + half, cy + half, kHeight}});
    }
    const PillarLookup pillars(def.obstacles, def.arena, std::max(kPitch, w.pillar_size_m));

    // groups: a triangle per lattice cell, row by row, where it starts clear of the pillars
    const double lateral = def.swarm.spacing * std::sin(def.swarm.half_angle_deg * core::kPiD / 180.0);
    const double behind = def.swarm.spacing * std::cos(def.swarm.half_angle_deg * core::kPiD / 180.0);
    w.groups.clear();
    w.groups.reserve(static_cast<std::size_t>(group_count));
    for (std::int64_t cell = 0; cell < side_cells * side_cells && static_cast<std::int64_t>(w.groups.size()) < group_count;
         ++cell) {
      const double x0 = static_cast<double>(cell % side_cells) * kPitch + 0.5 * kPitch;
      const double y0 = static_cast<double>(cell / side_cells) * kPitch + 0.5 * kPitch;
      for (int t = 0; t < kTries; ++t) {
        const sim::Vec3 lead{x0 + kJitter * (2.0 * Uniform(rng) - 1.0), y0 + kJitter * (2.0 * Uniform(rng) - 1.0),
                             1.2 + 0.6 * Uniform(rng)};
        if (!pillars.Clear(lead) || !pillars.Clear(lead + sim::Vec3{-behind, lateral, 0.0}) ||
            !pillars.Clear(lead + sim::Vec3{-behind, -lateral, 0.0})) {
          continue;
        }
        sim::GroupDef g;
        g.leader_start = lead;
        g.size = static_cast<std::int32_t>(
            std::min<std::int64_t>(kGroupSize, o.uavs - static_cast<std::int64_t>(w.groups.size()) * kGroupSize));
        // its own goal: anywhere in the swarm's square clear of the pillars
        g.goal = lead;
        for (int u = 0; u < 4 * kTries; ++u) {
          const sim::Vec3 goal{-kMargin + 1.0 + (swarm_width - 2.0) * Uniform(rng),
                               -kMargin + 1.0 + (swarm_width - 2.0) * Uniform(rng), 0.8 + 1.4 * Uniform(rng)};
          if (pillars.Clear(goal)) {
            g.goal = goal;
            break;
          }
        }
        w.groups.push_back(g);
        break;
      }
    }
    if (static_cast<std::int64_t>(w.groups.size()) == group_count) break;
  }
  def.swarm.count = static_cast<std::int32_t>(o.uavs);
  return w;
}

sim::World BuildBenchWorld(const BenchOptions& options) {
  const BenchWorldDef def = MakeBenchWorld(options);
  return sim::BuildGroupWorld(def.base, def.groups);
}

int RunBench(const BenchOptions& o, std::ostream& out) {
  using Clock = std::chrono::steady_clock;
  const auto build_start = Clock::now();
  std::size_t group_count = 0;
  double pillar_size = 0.0;
  const sim::World world = [&] {
    const BenchWorldDef def = MakeBenchWorld(o);  // freed before the flight
    group_count = def.groups.size();
    pillar_size = def.pillar_size_m;
    return sim::BuildGroupWorld(def.base, def.groups);
  }();
  sim::Simulation simulation(world, o.threads);
  simulation.set_swarm_metrics(o.swarm_metrics != SwarmMetricsMode::kOff);
  // compare: a second flight of the same world without the swarm metrics (the
  // flights are the same: the metrics only watch)
  std::unique_ptr<sim::Simulation> without;
  if (o.swarm_metrics == SwarmMetricsMode::kCompare) {
    without = std::make_unique<sim::Simulation>(world, o.threads);
    without->set_swarm_metrics(false);
  }
  const double build = std::chrono::duration<double>(Clock::now() - build_start).count();
  for (std::int64_t s = 0; s < o.warmup && !simulation.Finished(); ++s) simulation.Step();  // untimed
  if (without) {
    for (std::int64_t s = 0; s < o.warmup && !without->Finished(); ++s) without->Step();
  }
  const sim::PhaseSeconds before = simulation.phase_seconds();
  const std::int64_t first = simulation.step();
  // flies `steps` steps of `sim`; its wall time
  auto fly = [](sim::Simulation& sim, std::int64_t steps) {
    const auto t0 = Clock::now();
    for (std::int64_t s = 0; s < steps && !sim.Finished(); ++s) sim.Step();
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  double wall = 0.0;
  nlohmann::ordered_json cost;
  if (!without) {
    wall = fly(simulation, o.steps);
  } else {
    // rounds of the same steps on both, the order alternating (a drift of the
    // machine's speed falls on both alike); medians of the rounds
    const std::int64_t rounds = std::max<std::int64_t>(1, std::min(o.rounds, o.steps));
    std::vector<double> on_ns, off_ns, ratio;
    std::int64_t done = 0;
    for (std::int64_t r = 0; r < rounds; ++r) {
      const std::int64_t steps = o.steps * (r + 1) / rounds - done;
      done += steps;
      const double uav_steps = static_cast<double>(world.count) * static_cast<double>(steps);
      double on = 0.0, off = 0.0;
      if (r % 2 == 0) {
        on = fly(simulation, steps);
        off = fly(*without, steps);
      } else {
        off = fly(*without, steps);
        on = fly(simulation, steps);
      }
      wall += on;
      on_ns.push_back(on * 1e9 / uav_steps);
      off_ns.push_back(off * 1e9 / uav_steps);
      ratio.push_back(on / off);
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t k = v.size() / 2;
      return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
    };
    cost = {{"rounds", rounds},
            {"on_ns_per_uav_step", median(on_ns)},
            {"off_ns_per_uav_step", median(off_ns)},
            {"ratio", median(ratio)},
            {"on_rounds_ns", on_ns},
            {"off_rounds_ns", off_ns}};
  }
  const std::int64_t steps = simulation.step() - first;
  const double uav_steps = static_cast<double>(world.count) * static_cast<double>(steps);
  const sim::PhaseSeconds after = simulation.phase_seconds();
  auto ns = [&](double a, double b) { return (a - b) * 1e9 / uav_steps; };

  const sim::Metrics m = simulation.metrics();
  std::int64_t modes[core::kModeCount] = {};
  for (core::Mode mode : simulation.modes()) ++modes[static_cast<int>(mode)];
  nlohmann::ordered_json mode_share;
  for (int k = 0; k < core::kModeCount; ++k) {
    mode_share[core::ModeName(static_cast<core::Mode>(k))] =
        static_cast<double>(modes[k]) / static_cast<double>(world.count);
  }
  const sim::Vec3 size = world.def.arena.max - world.def.arena.min;
  double pillar_volume = 0.0;
  for (const sim::Box& b : world.def.obstacles) {
    pillar_volume += (b.max.x - b.min.x) * (b.max.y - b.min.y) * (b.max.z - b.min.z);
  }

  nlohmann::ordered_json j;
  j["uavs"] = world.count;
  j["obstacles"] = o.obstacles;
  j["steps"] = steps;
  j["warmup"] = o.warmup;
  j["threads"] = simulation.threads();
  j["seed"] = o.seed;
  j["memory_kib"] = o.memory_kib;
  j["swarm_metrics"] = o.swarm_metrics == SwarmMetricsMode::kOn    ? "on"
                       : o.swarm_metrics == SwarmMetricsMode::kOff ? "off"
                                                                   : "compare";
  j["world"] = {{"groups", group_count},
                {"arena_m", {size.x, size.y, size.z}},
                {"pillar_size_m", pillar_size},
                {"pillar_volume_share", pillar_volume / (size.x * size.y * size.z)},
                {"dt_s", world.def.sim.dt}};
  j["build_s"] = build;
  j["wall_time_s"] = wall;
  j["uav_steps_per_s"] = uav_steps / wall;
  j["ns_per_uav_step"] = wall * 1e9 / uav_steps;
  j["real_time_factor"] = static_cast<double>(steps) * world.def.sim.dt / wall;
  // CPU time per UAV-step in each phase, summed over the threads
  j["phase_ns_per_uav_step"] = {{"index", ns(after.index, before.index)},
                                {"sense", ns(after.sense, before.sense)},
                                {"control", ns(after.control, before.control)},
                                {"radio", ns(after.radio, before.radio)},
                                {"integrate", ns(after.integrate, before.integrate)},
                                {"metrics", ns(after.metrics, before.metrics)},
                {"swarm", ns(after.swarm, before.swarm)}};
  // compare: the flight with the swarm metrics (the figures above) against the one without
  if (without) j["swarm_metrics_cost"] = cost;
  j["modes_at_end"] = mode_share;
  j["collisions"] = {{"uav_obstacle", m.collisions_uav_obstacle}, {"uav_uav", m.collisions_uav_uav}};
  j["messages"] = {{"sent", m.messages_sent}, {"delivered", m.messages_delivered}};
  j["peak_rss_mib"] = PeakRssMib();
  errno = 0;
  out << j.dump() << std::endl;
  if (!out) throw OutputError::FromErrno("stdout");  // a closed pipe, a full disk
  return 0;
}

}  // namespace triflock::io
