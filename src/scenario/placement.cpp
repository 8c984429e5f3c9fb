// Geometry checks of a scenario (docs/scenario-format.md, "Obstacles" and
// "Swarm"): starts and goals inside the arena, obstacle shapes expanded to
// boxes clear of every start and goal, and a large lattice against the arena.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "resolve.hpp"
#include "triflock/core/formation.hpp"
#include "triflock/scenario/scenario.hpp"
#include "triflock/scenario/shapes.hpp"
#include "triflock/sim/cell_grid.hpp"
#include "triflock/sim/geometry.hpp"

namespace triflock::scenario::detail {

namespace {

using Vec3 = core::Vec3d;  // the world in double; the core in float (core::Vec3d)

// A uniform grid over the XY footprint of a point set, so that checking N
// points against M boxes costs about N + M, not N * M.
class PointGrid {
 public:
  explicit PointGrid(const std::vector<Vec3>& points) : points_(points) {
    if (points.empty()) return;
    x0_ = x1_ = points[0].x;
    y0_ = y1_ = points[0].y;
    for (const Vec3& p : points) {
      x0_ = std::min(x0_, p.x);
      x1_ = std::max(x1_, p.x);
      y0_ = std::min(y0_, p.y);
      y1_ = std::max(y1_, p.y);
    }
    const double n = static_cast<double>(points.size());
    const double wx = x1_ - x0_;
    const double wy = y1_ - y0_;
    cell_ = std::max({std::sqrt(wx * wy / n), std::max(wx, wy) / n, 1e-9});
    nx_ = Cells(wx);
    ny_ = Cells(wy);
    grid_.Sort(static_cast<std::size_t>(nx_ * ny_), points.size(),
               [&](std::size_t id) { return static_cast<std::uint32_t>(CellOf(points[id])); });
  }

  // The smallest id of a point closer than `clearance` to the box, or -1.
  std::int64_t FirstNear(const sim::Box& box, double clearance) const {
    if (points_.empty()) return -1;
    const double qx0 = box.min.x - clearance;
    const double qx1 = box.max.x + clearance;
    const double qy0 = box.min.y - clearance;
    const double qy1 = box.max.y + clearance;
    if (qx1 < x0_ || qx0 > x1_ || qy1 < y0_ || qy0 > y1_) return -1;
    const std::int64_t ix0 = Index(qx0 - x0_, nx_);
    const std::int64_t ix1 = Index(qx1 - x0_, nx_);
    const std::int64_t iy0 = Index(qy0 - y0_, ny_);
    const std::int64_t iy1 = Index(qy1 - y0_, ny_);
    std::int64_t best = -1;
    const double limit = clearance * clearance;
    for (std::int64_t iy = iy0; iy <= iy1; ++iy) {
      const auto row = static_cast<std::size_t>(iy * nx_);
      for (const std::int32_t id : grid_.Cells(row + static_cast<std::size_t>(ix0), row + static_cast<std::size_t>(ix1))) {
        if (best >= 0 && id >= best) continue;
        if (sim::DistanceSquaredToBox(box, points_[static_cast<std::size_t>(id)]) < limit) best = id;
      }
    }
    return best;
  }

 private:
  std::int64_t Cells(double width) const {
    const double cells = width / cell_;
    if (!(cells < static_cast<double>(points_.size()))) return static_cast<std::int64_t>(points_.size()) + 1;
    return static_cast<std::int64_t>(cells) + 1;
  }
  std::int64_t Index(double offset, std::int64_t count) const {
    const double t = offset / cell_;
    if (!(t > 0)) return 0;
    if (t >= static_cast<double>(count - 1)) return count - 1;
    return static_cast<std::int64_t>(t);
  }
  std::size_t CellOf(Vec3 p) const {
    return static_cast<std::size_t>(Index(p.y - y0_, ny_) * nx_ + Index(p.x - x0_, nx_));
  }

  const std::vector<Vec3>& points_;
  double x0_ = 0, x1_ = 0, y0_ = 0, y1_ = 0;
  double cell_ = 1;
  std::int64_t nx_ = 0, ny_ = 0;
  sim::CellGrid grid_;
};

// Every start and goal, with where it came from.
struct Points {
  std::vector<Vec3> all;  // starts (UAV order), then waypoints, then individual goals
  std::size_t starts = 0;
  std::size_t waypoints = 0;
  bool starts_given = false;
  bool from_goal = false;

  Path PathOf(std::size_t id) const {
    if (id < starts) return starts_given ? Item({"swarm", "starts"}, id) : Path{"swarm", "leader_start"};
    if (id < starts + waypoints)
      return from_goal ? Path{"mission", "goal"} : Item({"mission", "waypoints"}, id - starts);
    return Child(Item({"mission", "individual"}, id - starts - waypoints), "goal");
  }
  std::string Describe(std::size_t id) const {
    if (id < starts) {
      return starts_given || id == 0 ? fmt::format("the start of UAV {}", id)
                                     : fmt::format("the start slot of UAV {} (leader_start + formation offset)", id);
    }
    if (id < starts + waypoints) return from_goal ? "the goal" : fmt::format("waypoint {}", id - starts);
    return fmt::format("individual goal {}", id - starts - waypoints);
  }
};

Points CollectPoints(const sim::WorldDef& world, bool has_goal) {
  Points points;
  points.all = StartPositions(world);
  points.starts = points.all.size();
  points.starts_given = !world.swarm.starts.empty();
  points.from_goal = has_goal;
  points.waypoints = world.mission.waypoints.size();
  points.all.insert(points.all.end(), world.mission.waypoints.begin(), world.mission.waypoints.end());
  for (const sim::IndividualGoal& goal : world.mission.individual) points.all.push_back(goal.goal);
  return points;
}

// every start and goal inside the arena with a radius of clearance
void CheckInsideArena(const Document& doc, const sim::WorldDef& world, const Points& points) {
  const double radius = world.uav.radius;
  for (std::size_t id = 0; id < points.all.size(); ++id) {
    const Vec3 p = points.all[id];
    for (int axis = 0; axis < 3; ++axis) {
      if (!(p[axis] - world.arena.min[axis] >= radius && world.arena.max[axis] - p[axis] >= radius)) {
        doc.FailAt(
            points.PathOf(id),
            fmt::format("{} {} must lie inside the arena (min {}, max {}), at least uav.radius ({}) from "
                        "its faces",
                        points.Describe(id), Show(p), ShowList(world.arena.min), ShowList(world.arena.max), radius));
      }
    }
  }
}

// far from the origin a shape's size can round away (a pillar at 1e20 m):
// every box must keep an extent on every axis
void CheckExtent(const Document& doc, const ParsedShape& parsed, const sim::Box& box) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!(box.max[axis] > box.min[axis])) {
      doc.FailAt(Child(Item({"obstacles"}, parsed.index), ShapeName(parsed)),
                 fmt::format("a box of this {} has no extent on {} ({} to {}): its coordinates are too large for "
                             "its size",
                             ShapeName(parsed), "xyz"[axis], Show(box.min), Show(box.max)));
    }
  }
}

// The boxes of a shape other than a forest.
std::vector<sim::Box> SolidBoxes(const ParsedShape& parsed, double floor_z) {
  if (const auto* box = std::get_if<sim::Box>(&parsed.shape)) return {*box};
  if (const auto* wall = std::get_if<WallShape>(&parsed.shape)) return {WallBox(*wall, floor_z)};
  if (const auto* table = std::get_if<TableShape>(&parsed.shape)) {
    const auto parts = TableBoxes(*table, floor_z);
    return {parts.begin(), parts.end()};
  }
  return {PillarBox(std::get<PillarShape>(parsed.shape), floor_z)};
}

// obstacles: shapes to boxes, in file order; starts and goals clear of every box
void PlaceObstacles(const Document& doc, const ParseState& state, const Points& points, sim::WorldDef& world) {
  const PointGrid grid(points.all);
  const double floor_z = world.arena.min.z;
  const double radius = world.uav.radius;
  world.obstacles.clear();
  for (const ParsedShape& parsed : state.shapes) {
    if (const auto* forest = std::get_if<ForestShape>(&parsed.shape)) {
      const std::uint64_t seed = forest->seed ? *forest->seed : DefaultForestSeed(world.seed, parsed.index);
      // a pillar that would touch a start or goal is left out, so that a
      // forest can be drawn over the flight zone
      for (const sim::Box& candidate : ForestCandidates(*forest, seed, floor_z)) {
        CheckExtent(doc, parsed, candidate);
        if (grid.FirstNear(candidate, radius) < 0) world.obstacles.push_back(candidate);
      }
      continue;
    }
    for (const sim::Box& box : SolidBoxes(parsed, floor_z)) {
      CheckExtent(doc, parsed, box);
      const std::int64_t id = grid.FirstNear(box, radius);
      if (id >= 0) {
        const auto point = static_cast<std::size_t>(id);
        doc.FailAt(
            points.PathOf(point),
            fmt::format("{} {} lies inside obstacles[{}] ({}) or within uav.radius ({}) of it", points.Describe(point),
                        Show(points.all[point]), parsed.index, ShapeName(parsed), radius));
      }
      world.obstacles.push_back(box);
    }
  }
}

}  // namespace

// The lattice of core::LatticeFormation puts UAV k of row r (row r holds r + 1
// UAVs) at leader_start + (-r cos(theta), (r - 2k) sin(theta), 0) * spacing, so
// its extent follows from the count alone.
void CheckLatticeFits(const Document& doc, const sim::WorldDef& world) {
  const std::int64_t last = world.swarm.count - 1;
  std::int64_t rows = static_cast<std::int64_t>((std::sqrt(8.0 * static_cast<double>(last) + 1) - 1) / 2);
  while (rows * (rows + 1) / 2 > last) --rows;
  while ((rows + 1) * (rows + 2) / 2 <= last) ++rows;
  const std::int64_t in_last_row = last - rows * (rows + 1) / 2;  // k of the last UAV
  const double theta = world.swarm.half_angle_deg * core::kPiD / 180.0;
  const double back = static_cast<double>(rows) * std::cos(theta) * world.swarm.spacing;
  const double side = std::sin(theta) * world.swarm.spacing;
  const double left = static_cast<double>(rows) * side;
  // the rows before the last reach -(rows - 1) * side; the last reaches (rows - 2k) * side
  const double right = std::max(static_cast<double>(rows - 1), static_cast<double>(2 * in_last_row - rows)) * side;
  const Vec3 at = world.swarm.leader_start;
  const Vec3 lo{at.x - back, at.y - right, at.z};
  const Vec3 hi{at.x, at.y + left, at.z};
  constexpr double kSlack = 1e-6;  // m: within it, the exact check below decides
  const double r = world.uav.radius;
  for (int axis = 0; axis < 3; ++axis) {
    if (lo[axis] - world.arena.min[axis] < r - kSlack || world.arena.max[axis] - hi[axis] < r - kSlack) {
      doc.FailAt({"swarm", "count"},
                 fmt::format("a lattice of {} UAVs spans {} to {} from leader_start; it does not fit in the arena "
                             "(min {}, max {}) at least uav.radius ({}) from its faces",
                             world.swarm.count, Show(lo), Show(hi), ShowList(world.arena.min),
                             ShowList(world.arena.max), r));
    }
  }
}

void PlaceStartsAndObstacles(const Document& doc, const ParseState& state, bool has_goal, sim::WorldDef& world) {
  const Points points = CollectPoints(world, has_goal);
  CheckInsideArena(doc, world, points);
  PlaceObstacles(doc, state, points, world);
}

}  // namespace triflock::scenario::detail
