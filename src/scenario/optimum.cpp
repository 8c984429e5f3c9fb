// Shortest clearance-keeping lattice paths (docs/worlds.md).
#include "triflock/scenario/optimum.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "triflock/core/formation.hpp"
#include "triflock/core/rules.hpp"
#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario {

namespace {

constexpr double kEps = 1e-9;
constexpr std::int64_t kMaxCells = std::int64_t{1} << 31;

double Axis(const sim::Vec3& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }

}  // namespace

ClearanceGrid::ClearanceGrid(const sim::ArenaDef& arena, std::span<const sim::Box> boxes, sim::Vec3 anchor,
                             double step, double clearance)
    : step_(step) {
  if (!(step > 0.0) || !(clearance >= 0.0)) throw std::invalid_argument("ClearanceGrid: step > 0, clearance >= 0");
  // node range on each axis: the lattice points at least `clearance` inside the arena
  std::int64_t lo[3], count[3];
  for (int a = 0; a < 3; ++a) {
    const double s = Axis(anchor, a);
    const double mn = Axis(arena.min, a) + clearance;
    const double mx = Axis(arena.max, a) - clearance;
    const auto first = static_cast<std::int64_t>(std::ceil((mn - s) / step - kEps));
    const auto last = static_cast<std::int64_t>(std::floor((mx - s) / step + kEps));
    lo[a] = first;
    count[a] = std::max<std::int64_t>(0, last - first + 1);
  }
  nx_ = count[0];
  ny_ = count[1];
  nz_ = count[2];
  if (nx_ * ny_ > kMaxCells || nx_ * ny_ * nz_ > kMaxCells) throw std::invalid_argument("ClearanceGrid: too many cells");
  origin_ = {anchor.x + static_cast<double>(lo[0]) * step, anchor.y + static_cast<double>(lo[1]) * step,
             anchor.z + static_cast<double>(lo[2]) * step};
  blocked_.assign(static_cast<std::size_t>(nx_ * ny_ * nz_), 0);
  if (blocked_.empty()) return;
  for (const sim::Box& b : boxes) {
    // nodes strictly inside the grown box: min - c < p < max - c on every axis
    std::int64_t from[3], to[3];
    bool empty = false;
    for (int a = 0; a < 3; ++a) {
      const double o = Axis(origin_, a);
      const double mn = Axis(b.min, a) - clearance;
      const double mx = Axis(b.max, a) + clearance;
      from[a] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((mn - o) / step + kEps)) + 1);
      to[a] = std::min<std::int64_t>(count[a] - 1, static_cast<std::int64_t>(std::ceil((mx - o) / step - kEps)) - 1);
      if (from[a] > to[a]) empty = true;
    }
    if (empty) continue;
    for (std::int64_t k = from[2]; k <= to[2]; ++k) {
      for (std::int64_t j = from[1]; j <= to[1]; ++j) {
        const std::int64_t row = Index(from[0], j, k);
        std::fill_n(blocked_.begin() + row, to[0] - from[0] + 1, std::uint8_t{1});
      }
    }
  }
}

std::optional<std::int64_t> ClearanceGrid::NodeNear(sim::Vec3 p) const {
  const auto i = static_cast<std::int64_t>(std::llround((p.x - origin_.x) / step_));
  const auto j = static_cast<std::int64_t>(std::llround((p.y - origin_.y) / step_));
  const auto k = static_cast<std::int64_t>(std::llround((p.z - origin_.z) / step_));
  if (i < 0 || j < 0 || k < 0 || i >= nx_ || j >= ny_ || k >= nz_) return std::nullopt;
  return Index(i, j, k);
}

sim::Vec3 ClearanceGrid::Position(std::int64_t node) const {
  const std::int64_t i = node % nx_;
  const std::int64_t j = (node / nx_) % ny_;
  const std::int64_t k = node / (nx_ * ny_);
  return {origin_.x + static_cast<double>(i) * step_, origin_.y + static_cast<double>(j) * step_,
          origin_.z + static_cast<double>(k) * step_};
}

std::optional<std::int64_t> ClearanceGrid::ShortestMoves(sim::Vec3 from, sim::Vec3 to) const {
  const auto s = NodeNear(from);
  const auto g = NodeNear(to);
  if (!s || !g || Blocked(*s) || Blocked(*g)) return std::nullopt;
  if (*s == *g) return 0;
  const std::int64_t gi = *g % nx_, gj = (*g / nx_) % ny_, gk = *g / (nx_ * ny_);
  auto h = [&](std::int64_t n) {
    const std::int64_t i = n % nx_, j = (n / nx_) % ny_, k = n / (nx_ * ny_);
    return std::abs(i - gi) + std::abs(j - gj) + std::abs(k - gk);
  };
  // A* with a consistent heuristic whose value changes by exactly one a move:
  // f stays or grows by two, so two buckets (this f, f + 2) make the queue.
  // Entries hold the node and its g; a stale entry (g above the best) is skipped.
  constexpr std::int32_t kUnseen = std::numeric_limits<std::int32_t>::max();
  std::vector<std::int32_t> best(blocked_.size(), kUnseen);
  struct Entry {
    std::int64_t node;
    std::int32_t g;
  };
  std::vector<Entry> now, next;
  best[static_cast<std::size_t>(*s)] = 0;
  now.push_back({*s, 0});
  const std::int64_t stride[3] = {1, nx_, nx_ * ny_};
  const std::int64_t size[3] = {nx_, ny_, nz_};
  while (!now.empty() || !next.empty()) {
    if (now.empty()) std::swap(now, next);
    const Entry e = now.back();
    now.pop_back();
    if (e.g != best[static_cast<std::size_t>(e.node)]) continue;
    if (e.node == *g) return e.g;
    const std::int64_t hn = h(e.node);
    const std::int64_t coord[3] = {e.node % nx_, (e.node / nx_) % ny_, e.node / (nx_ * ny_)};
    for (int a = 0; a < 3; ++a) {
      for (int dir = -1; dir <= 1; dir += 2) {
        const std::int64_t c = coord[a] + dir;
        if (c < 0 || c >= size[a]) continue;
        const std::int64_t n = e.node + dir * stride[a];
        const auto ni = static_cast<std::size_t>(n);
        if (blocked_[ni] || best[ni] <= e.g + 1) continue;
        best[ni] = e.g + 1;
        (h(n) < hn ? now : next).push_back({n, e.g + 1});
      }
    }
  }
  return std::nullopt;
}

std::optional<double> ClearanceGrid::ShortestPath(sim::Vec3 from, sim::Vec3 to) const {
  const auto moves = ShortestMoves(from, to);
  if (!moves) return std::nullopt;
  return static_cast<double>(*moves) * step_;
}

double ReferenceClearance(const sim::WorldDef& world) { return core::ClearanceFor(world.uav.radius); }

Reachability CheckReachability(const sim::WorldDef& world) {
  Reachability r;
  const double clearance = ReferenceClearance(world);
  const std::vector<sim::Vec3> starts = StartPositions(world);
  const ClearanceGrid leader(world.arena, world.obstacles, starts[0], world.planner.step, clearance);
  sim::Vec3 at = starts[0];
  for (std::size_t w = 0; w < world.mission.waypoints.size(); ++w) {
    const sim::Vec3 next = world.mission.waypoints[w];
    const auto leg = leader.ShortestPath(at, next);
    if (!leg) {
      r.why = w + 1 == world.mission.waypoints.size() ? "the team goal is unreachable for UAV 0"
                                                        : fmt::format("waypoint {} is unreachable for UAV 0", w);
      return r;
    }
    r.leader_m += *leg;
    at = next;
  }
  if (!world.mission.individual.empty()) {
    const std::vector<sim::Vec3> slots = sim::FormationSlots(world.swarm);
    const sim::Vec3 goal = world.mission.waypoints.back();
    for (std::size_t k = 0; k < world.mission.individual.size(); ++k) {
      const auto& ind = world.mission.individual[k];
      const auto u = static_cast<std::size_t>(ind.uav);
      const sim::Vec3 start = starts[u];
      const ClearanceGrid own(world.arena, world.obstacles, start, world.planner.step, clearance);
      const sim::Vec3 slot{goal.x + slots[u].x, goal.y + slots[u].y, goal.z + slots[u].z};
      if (!own.ShortestMoves(start, slot) || !own.ShortestMoves(slot, ind.goal)) {
        r.why = fmt::format("individual goal {} (UAV {}) is unreachable", k, ind.uav);
        return r;
      }
    }
  }
  r.reachable = true;
  return r;
}

}  // namespace triflock::scenario
