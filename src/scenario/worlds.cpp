// Random worlds (docs/worlds.md). Every random draw comes from std::mt19937_64
// mapped to [0, 1) as (u >> 11) * 2^-53, as the forest generator does
// (docs/scenario-format.md), so the bytes do not depend on the standard library.
#include "triflock/scenario/worlds.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "triflock/core/formation.hpp"
#include "triflock/scenario/optimum.hpp"
#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario {

namespace {

using sim::Vec3;

constexpr int kMaxDraws = 200;
constexpr double kSpeed = 0.5;     // uav.speed (the default, not written)
constexpr double kSpacing = 1.0;   // swarm.spacing (the default)
constexpr double kHalfAngle = 30;  // swarm.half_angle_deg (the default)

std::uint64_t SplitMix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  std::uint64_t Next() { return g_(); }
  double U() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double Uniform(double a, double b) { return a + (b - a) * U(); }
  int Int(int n) { return std::min(n - 1, static_cast<int>(U() * n)); }  // 0 .. n-1
  bool Chance(double p) { return U() < p; }

 private:
  std::mt19937_64 g_;
};

// 0.1 m and 0.01 m roundings; + 0.0 turns -0 into 0
double R1(double v) { return std::round(v * 10.0) / 10.0 + 0.0; }
double R2(double v) { return std::round(v * 100.0) / 100.0 + 0.0; }
std::string P3(Vec3 p) { return fmt::format("[{}, {}, {}]", R2(p.x), R2(p.y), R2(p.z)); }
std::string P2(double x, double y) { return fmt::format("[{}, {}]", R2(x), R2(y)); }

std::string BoxText(Vec3 mn, Vec3 mx) {
  return fmt::format("box: {{ min: {}, max: {} }}", P3(mn), P3(mx));
}

// The frame a section is drawn in: the arena's half-width and height, and
// the straight line from the leader's start (y = 0) to the goal.
struct Frame {
  double W = 4;
  double H = 3;
  double goal_x = 20;
  double goal_y = 0;
  double LineY(double x) const { return goal_x > 0 ? goal_y * std::clamp(x / goal_x, 0.0, 1.0) : 0.0; }
};

// Non-overlapping intervals of the given widths placed at random in [lo, hi],
// at least `sep` apart; sorted. Fewer when they do not fit.
std::vector<std::pair<double, double>> Openings(Rng& rng, double lo, double hi, int n, double wmin, double wmax,
                                                double sep) {
  std::vector<std::pair<double, double>> out;
  for (int k = 0; k < n; ++k) {
    const double w = R1(rng.Uniform(wmin, wmax));
    for (int tries = 0; tries < 20; ++tries) {
      if (hi - lo < w) break;
      const double a = R1(rng.Uniform(lo, hi - w));
      const double b = R1(a + w);
      bool clash = false;
      for (const auto& o : out) clash = clash || (a < o.second + sep && b > o.first - sep);
      if (!clash) {
        out.emplace_back(a, b);
        break;
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// --- sections: each appends shapes inside x0 .. x0 + length, |y| <= W, and returns its length

double Forest(Rng& rng, double x0, const Frame& f, std::vector<std::string>& out) {
  const double len = R1(rng.Uniform(6, 12));
  const double density = rng.Uniform(0.05, 0.4);  // pillars per m^2
  const double size = R2(rng.Uniform(0.15, 0.4));
  const double height = rng.Chance(0.75) ? f.H : R1(rng.Uniform(1.5, f.H - 0.3));
  const auto count = static_cast<long>(std::lround(density * len * 2 * f.W));
  out.push_back(fmt::format("forest: {{ count: {}, min: {}, max: {}, size: {}, height: {}, seed: {} }}", count,
                            P2(x0, -f.W), P2(x0 + len, f.W), size, height, rng.Next() % 1000000));
  return len;
}

double Walls(Rng& rng, double x0, const Frame& f, std::vector<std::string>& out) {
  const int n = 1 + rng.Int(3);
  const double pitch = R1(rng.Uniform(2.5, 4));
  for (int w = 0; w < n; ++w) {
    const double x = R1(x0 + (w + 0.5) * pitch);
    const double t = R2(rng.Uniform(0.1, 0.3));
    const auto gaps = Openings(rng, -f.W, f.W, 1 + rng.Int(3), 0.6, 3.0, 0.5);
    double y = -f.W;
    auto piece = [&](double a, double b) {
      if (b - a > 0.05) {
        out.push_back(fmt::format("wall: {{ from: {}, to: {}, height: {}, thickness: {} }}", P2(x, a), P2(x, b), f.H, t));
      }
    };
    for (const auto& g : gaps) {
      piece(y, g.first);
      y = g.second;
    }
    piece(y, f.W);
  }
  return n * pitch;
}

double Slabs(Rng& rng, double x0, const Frame& f, std::vector<std::string>& out) {
  const int n = 1 + rng.Int(2);
  const double pitch = R1(rng.Uniform(3, 5));
  for (int s = 0; s < n; ++s) {
    const double t = R2(rng.Uniform(0.1, 1.5));
    const double x = R2(x0 + (s + 0.5) * pitch - t / 2);
    if (rng.Chance(0.75)) {  // a partition standing on the floor: fly over it
      const double h = R1(rng.Uniform(0.4 * f.H, f.H - 0.9));
      out.push_back(BoxText({x, -f.W, 0}, {R2(x + t), f.W, h}));
    } else {                 // one hanging from the ceiling: fly under it
      const double h = R1(rng.Uniform(0.9, 0.6 * f.H));
      out.push_back(BoxText({x, -f.W, h}, {R2(x + t), f.W, f.H}));
    }
  }
  return n * pitch;
}

double Ceilings(Rng& rng, double x0, const Frame& f, std::vector<std::string>& out) {
  const double len = R1(rng.Uniform(4, 8));
  const double zc = R1(rng.Uniform(1.3, f.H - 1.3));  // underside of the ceiling
  const double t = R2(rng.Uniform(0.1, 0.3));
  const double a = R1(x0 + rng.Uniform(0.5, len - 2.5));  // the strip with the openings: a .. a + s
  const double s = R1(rng.Uniform(1.0, 2.0));
  const double top = R2(zc + t);
  out.push_back(BoxText({x0, -f.W, zc}, {a, f.W, top}));
  out.push_back(BoxText({R1(a + s), -f.W, zc}, {R1(x0 + len), f.W, top}));
  double y = -f.W;
  for (const auto& o : Openings(rng, -f.W + 0.2, f.W - 0.2, 1 + rng.Int(3), 1.0, 2.0, 0.5)) {
    if (o.first - y > 0.05) out.push_back(BoxText({a, y, zc}, {R1(a + s), o.first, top}));
    y = o.second;
  }
  out.push_back(BoxText({a, y, zc}, {R1(a + s), f.W, top}));
  // the upper level is closed toward the swarm, the lower one at its far end
  out.push_back(BoxText({x0, -f.W, top}, {R1(x0 + 0.1), f.W, f.H}));
  out.push_back(BoxText({R1(x0 + len - 0.1), -f.W, 0}, {R1(x0 + len), f.W, zc}));
  return len;
}

double Cups(Rng& rng, double x0, const Frame& f, std::vector<std::string>& out) {
  const double len = R1(rng.Uniform(4, 8));
  const int n = 1 + rng.Int(3);
  for (int c = 0; c < n; ++c) {
    const double width = R1(std::min(rng.Uniform(2, 6), 2 * f.W - 1));
    const double depth = R1(rng.Uniform(1, std::min(3.0, len - 0.2)));
    const double xb = R1(x0 + rng.Uniform(depth, len - 0.1));
    // the first cup sits on the straight line to the goal
    double yc = c == 0 ? f.LineY(xb) + rng.Uniform(-0.5, 0.5) : rng.Uniform(-f.W + width / 2, f.W - width / 2);
    yc = R1(std::clamp(yc, -f.W + width / 2, f.W - width / 2));
    const double h = rng.Chance(0.5) ? f.H : R1(rng.Uniform(1.5, f.H - 0.5));
    const double yl = R1(yc + width / 2), yr = R1(yc - width / 2), xf = R1(xb - depth), xe = R1(xb + 0.1);
    out.push_back(BoxText({xb, yr, 0}, {xe, yl, h}));                // the back, across
    out.push_back(BoxText({xf, R1(yl - 0.1), 0}, {xe, yl, h}));      // left wing
    out.push_back(BoxText({xf, yr, 0}, {xe, R1(yr + 0.1), h}));      // right wing
  }
  return len;
}

double Corridors(Rng& rng, double x0, const Frame& f, std::vector<std::string>& out) {
  if (rng.Chance(0.5)) {  // a channel through a wall across the arena
    const double len = R1(rng.Uniform(4, 10));
    const double width = R1(rng.Uniform(1.0, std::min(4.0, 2 * f.W - 1.5)));
    const double room = std::max(0.0, f.W - width / 2 - 0.5);
    const double yc = R1(rng.Uniform(-room, room));
    const double yl = R1(yc + width / 2), yr = R1(yc - width / 2);
    auto wall = [&](double ax, double ay, double bx, double by, double t) {
      out.push_back(fmt::format("wall: {{ from: {}, to: {}, height: {}, thickness: {} }}", P2(ax, ay), P2(bx, by),
                                f.H, t));
    };
    if (yr + f.W > 0.05) wall(x0, -f.W, x0, yr, 0.2);
    if (f.W - yl > 0.05) wall(x0, yl, x0, f.W, 0.2);
    wall(x0, yl, R1(x0 + len), yl, 0.1);
    wall(x0, yr, R1(x0 + len), yr, 0.1);
    return len;
  }
  // a zigzag: staggered walls with their gap on alternate sides
  const int n = 2 + rng.Int(3);
  const double pitch = R1(rng.Uniform(2, 3));
  const double gap = R1(rng.Uniform(1.0, 2.5));
  const bool left_first = rng.Chance(0.5);
  for (int w = 0; w < n; ++w) {
    const double x = R1(x0 + (w + 0.5) * pitch);
    const bool left = (w % 2 == 0) == left_first;  // gap at +y
    const double a = left ? -f.W : R1(-f.W + gap), b = left ? R1(f.W - gap) : f.W;
    out.push_back(fmt::format("wall: {{ from: {}, to: {}, height: {}, thickness: {} }}", P2(x, a), P2(x, b), f.H,
                              R2(rng.Uniform(0.1, 0.2))));
  }
  return n * pitch;
}

double Tables(Rng& rng, double x0, const Frame& f, std::vector<std::string>& out) {
  const double len = R1(rng.Uniform(6, 12));
  const long n = std::max(1L, std::lround(rng.Uniform(0.04, 0.12) * len * 2 * f.W));
  for (long k = 0; k < n; ++k) {
    const double sx = R1(rng.Uniform(0.8, 2.5)), sy = R1(rng.Uniform(0.8, 2.5));
    const double cx = R2(rng.Uniform(x0 + sx / 2, x0 + len - sx / 2));
    const double cy = R2(rng.Uniform(-f.W + sy / 2, f.W - sy / 2));
    const double height = R1(rng.Uniform(0.6, f.H - 0.8));
    const double top = R2(rng.Uniform(0.05, 0.12)), leg = R2(rng.Uniform(0.05, 0.1));
    out.push_back(fmt::format("table: {{ center: {}, size: {}, height: {}, top: {}, leg: {} }}", P2(cx, cy),
                              P2(sx, sy), height, top, leg));
  }
  return len;
}

double Boxes(Rng& rng, double x0, const Frame& f, std::vector<std::string>& out) {
  const double len = R1(rng.Uniform(6, 12));
  const long n = std::max(1L, std::lround(rng.Uniform(0.03, 0.1) * len * 2 * f.W));
  for (long k = 0; k < n; ++k) {
    const double sx = R1(rng.Uniform(0.3, 2.0)), sy = R1(rng.Uniform(0.3, 2.0));
    const double x = R2(rng.Uniform(x0, x0 + len - sx)), y = R2(rng.Uniform(-f.W, f.W - sy));
    double z0 = 0, z1 = 0;
    if (rng.Chance(0.6)) {  // standing on the floor
      z1 = R1(rng.Uniform(0.5, f.H));
    } else {                // floating
      z0 = R1(rng.Uniform(0.3, f.H - 1.0));
      z1 = std::min(f.H, R1(z0 + rng.Uniform(0.3, 1.5)));
    }
    out.push_back(BoxText({x, y, z0}, {R2(x + sx), R2(y + sy), z1}));
  }
  return len;
}

double Section(WorldKind kind, Rng& rng, double x0, const Frame& f, std::vector<std::string>& out) {
  switch (kind) {
    case WorldKind::kForest: return Forest(rng, x0, f, out);
    case WorldKind::kWalls: return Walls(rng, x0, f, out);
    case WorldKind::kSlabs: return Slabs(rng, x0, f, out);
    case WorldKind::kCeilings: return Ceilings(rng, x0, f, out);
    case WorldKind::kCups: return Cups(rng, x0, f, out);
    case WorldKind::kCorridors: return Corridors(rng, x0, f, out);
    case WorldKind::kTables: return Tables(rng, x0, f, out);
    case WorldKind::kBoxes: return Boxes(rng, x0, f, out);
    case WorldKind::kMix: break;
  }
  throw std::logic_error("Section: mix has no section of its own");
}

// Rows of the lattice layout holding n UAVs (row r holds r + 1).
int LatticeRows(int n) {
  int rows = 1;
  while (rows * (rows + 1) / 2 < n) ++rows;
  return rows;
}

// The sections along x: `kind` once or twice (always twice with waypoints
// between them), or two or three distinct kinds for a mix.
std::vector<WorldKind> DrawSections(Rng& rng, WorldKind kind, bool waypoints) {
  std::vector<WorldKind> sections;
  if (kind == WorldKind::kMix) {
    std::vector<WorldKind> pool(std::begin(kAllWorldKinds), std::end(kAllWorldKinds) - 1);
    const int k = 2 + rng.Int(2);
    for (int s = 0; s < k; ++s) {
      const int pick = rng.Int(static_cast<int>(pool.size()));
      sections.push_back(pool[static_cast<std::size_t>(pick)]);
      pool.erase(pool.begin() + pick);
    }
  } else {
    sections.assign(waypoints || rng.Chance(0.3) ? 2 : 1, kind);
  }
  return sections;
}

double Manhattan(Vec3 a, Vec3 c) { return std::abs(a.x - c.x) + std::abs(a.y - c.y) + std::abs(a.z - c.z); }

// swarm.starts: the leader at `leader`, the others in distinct cells of a 1 m
// grid behind it, jittered by up to 0.2 m. Returns the time the followers need
// to assemble on their slots (s).
double WriteScatteredStarts(Rng& rng, int n, double start_depth, const Frame& f, Vec3 leader,
                            const std::vector<Vec3>& slots, std::string& b) {
  double assembly = 0;
  const int cx = static_cast<int>(start_depth), cy = static_cast<int>(2 * f.W - 1);
  std::vector<int> cells(static_cast<std::size_t>(cx * cy));
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = static_cast<int>(c);
  b += "  starts:\n";
  b += fmt::format("    - {}\n", P3(leader));
  for (int u = 1; u < n; ++u) {
    const int pick = u - 1 + rng.Int(static_cast<int>(cells.size()) - (u - 1));
    std::swap(cells[static_cast<std::size_t>(u - 1)], cells[static_cast<std::size_t>(pick)]);
    const int c = cells[static_cast<std::size_t>(u - 1)];
    const Vec3 p{R1(-1.0 - (c / cy) + rng.Uniform(-0.2, 0.2)), R1(-f.W + 1 + (c % cy) + rng.Uniform(-0.2, 0.2)),
                 R1(std::clamp(leader.z + rng.Uniform(-0.4, 0.4), 0.5, f.H - 0.5))};
    b += fmt::format("    - {}\n", P3(p));
    const Vec3 slot{leader.x + slots[static_cast<std::size_t>(u)].x, leader.y + slots[static_cast<std::size_t>(u)].y,
                    leader.z};
    assembly = std::max(assembly, 2.0 * Manhattan(p, slot) / kSpeed + 2.0);
  }
  return assembly;
}

// mission.individual: a few UAVs fly on to their own goals beyond the team
// goal, at least 0.6 m apart. Returns the longest such flight's time (s).
double WriteIndividualGoals(Rng& rng, int n, Vec3 goal, const Frame& f, const std::vector<Vec3>& slots,
                            std::string& b) {
  double longest = 0;
  // a few UAVs fly on to their own goals beyond the team goal, at least 0.6 m apart
  const int k = 1 + rng.Int(std::min(n, 4));
  std::vector<int> uavs(static_cast<std::size_t>(n));
  for (int u = 0; u < n; ++u) uavs[static_cast<std::size_t>(u)] = u;
  std::vector<std::pair<int, Vec3>> goals;
  for (int g = 0; g < k; ++g) {
    const int pick = g + rng.Int(n - g);
    std::swap(uavs[static_cast<std::size_t>(g)], uavs[static_cast<std::size_t>(pick)]);
    for (int tries = 0; tries < 30; ++tries) {
      const Vec3 p{R1(rng.Uniform(goal.x + 1.0, goal.x + 2.5)), R1(rng.Uniform(-f.W + 0.5, f.W - 0.5)),
                   R1(rng.Uniform(0.5, f.H - 0.5))};
      bool close = false;
      for (const auto& o : goals) {
        const double dx = o.second.x - p.x, dy = o.second.y - p.y, dz = o.second.z - p.z;
        close = close || dx * dx + dy * dy + dz * dz < 0.36;
      }
      if (close) continue;
      goals.emplace_back(uavs[static_cast<std::size_t>(g)], p);
      const auto u = static_cast<std::size_t>(uavs[static_cast<std::size_t>(g)]);
      const Vec3 slot{goal.x + slots[u].x, goal.y + slots[u].y, goal.z + slots[u].z};
      longest = std::max(longest, 2.0 * Manhattan(slot, p) / kSpeed);
      break;
    }
  }
  std::sort(goals.begin(), goals.end(), [](const auto& a, const auto& c) { return a.first < c.first; });
  if (!goals.empty()) {
    b += "  individual:\n";
    for (const auto& g : goals) b += fmt::format("    - {{ uav: {}, goal: {} }}\n", g.first, P3(g.second));
  }
  return longest;
}

struct Draft {
  std::string head;       // everything before sim:
  std::string body;       // everything after sim:
  double extra_time = 0;  // s: assembly and individual flights, on top of the leader's path
  double depth = 0;       // m: the formation's depth behind the leader
};

Draft DrawWorld(const std::string& name, int n, WorldKind kind, std::uint64_t draw_seed, std::uint64_t batch_seed,
                int index, int draw) {
  Rng rng(draw_seed);
  const int rows = LatticeRows(n);
  const double half_angle = kHalfAngle * core::kPiD / 180.0;
  const double depth = (rows - 1) * kSpacing * std::cos(half_angle);
  const double half_width = (rows - 1) * kSpacing * std::sin(half_angle);

  const bool waypoints = rng.Chance(0.3);
  const std::vector<WorldKind> sections = DrawSections(rng, kind, waypoints);
  const bool tall = std::any_of(sections.begin(), sections.end(), [](WorldKind k) {
    return k == WorldKind::kSlabs || k == WorldKind::kCeilings;
  });

  Frame f;
  f.H = tall ? (rng.Chance(0.5) ? 3.5 : 4.0) : (rng.Chance(0.5) ? 3.0 : 3.5);
  f.W = std::ceil(2 * std::max(half_width + 1.5 + rng.Uniform(0, 1), rng.Uniform(3.5, 7))) / 2;
  const double z0 = R1(rng.Uniform(1.0, 1.6));
  const double goal_room = std::max(0.0, f.W - half_width - 1.0);
  f.goal_y = R1(rng.Uniform(-goal_room, goal_room));
  f.goal_x = 30;  // refined below; only the line's slope matters for placing cups

  const bool scattered = n > 1 && rng.Chance(0.2);
  const bool individual = rng.Chance(0.25);
  double start_depth = depth;
  if (scattered) start_depth = std::max(depth, std::ceil(1.5 * n / (2 * f.W - 1)));

  std::vector<std::string> obstacles;
  std::vector<Vec3> wps;
  const double gap = 3.0;
  double x = 3.0;
  for (std::size_t s = 0; s < sections.size(); ++s) {
    if (s > 0) {
      if (waypoints) {
        const double wy = std::min(f.W - 1, std::max(1.0, f.W - half_width));
        wps.push_back({R1(x + gap / 2), R1(rng.Uniform(-wy, wy)), R1(rng.Uniform(0.8, f.H - 0.8))});
      }
      x = R1(x + gap);
    }
    x = R1(x + Section(sections[s], rng, x, f, obstacles));
  }
  const Vec3 goal{R1(x + depth + 3.0), f.goal_y, R1(rng.Uniform(0.8, f.H - 0.8))};
  const Vec3 arena_min{R1(-(start_depth + 1.5)), -f.W, 0};
  const Vec3 arena_max{R1(goal.x + 3.0), f.W, f.H};
  const Vec3 leader{0, 0, z0};

  Draft d;
  d.depth = depth;
  std::string& h = d.head;
  std::string list;
  for (WorldKind k : sections) list += fmt::format("{}{}", list.empty() ? "" : ", ", WorldKindName(k));
  h += fmt::format("# Made by `triflock worlds` (docs/worlds.md): {}, {} UAVs; batch seed {}, world {}, draw {}.\n",
                   WorldKindName(kind), n, batch_seed, index, draw);
  h += fmt::format("# Sections along x: {}.\n", list);
  h += "format: triflock/1\n";
  h += fmt::format("name: {}\n", name);
  h += fmt::format("seed: {}\n", draw_seed % 1000000);
  std::string& b = d.body;
  b += fmt::format("arena:    {{ min: {}, max: {} }}\n", P3(arena_min), P3(arena_max));
  b += "swarm:\n";
  b += fmt::format("  count: {}\n", n);
  b += fmt::format("  leader_start: {}\n", P3(leader));

  // slot offsets of the lattice (for the assembly time and individual flights)
  sim::SwarmDef lattice;
  lattice.count = n;
  lattice.spacing = kSpacing;
  lattice.half_angle_deg = kHalfAngle;
  const std::vector<Vec3> slots = sim::FormationSlots(lattice);

  if (scattered) d.extra_time = WriteScatteredStarts(rng, n, start_depth, f, leader, slots, b);

  b += "mission:\n";
  if (wps.empty()) {
    b += fmt::format("  goal: {}\n", P3(goal));
  } else {
    b += "  waypoints:\n";
    for (const Vec3& w : wps) b += fmt::format("    - {}\n", P3(w));
    b += fmt::format("    - {}\n", P3(goal));
  }
  if (individual) d.extra_time = std::max(d.extra_time, WriteIndividualGoals(rng, n, goal, f, slots, b));
  if (!obstacles.empty()) {
    b += "obstacles:\n";
    for (const std::string& o : obstacles) b += fmt::format("  - {}\n", o);
  }
  return d;
}

std::string Assemble(const Draft& d, double max_time) {
  return d.head + fmt::format("sim:      {{ max_time: {} }}\n", max_time) + d.body;
}

// Every slot of the formation at the team goal inside the arena and clear of
// every box by the reference clearance: room for the swarm to arrive.
bool GoalHasRoom(const sim::WorldDef& w) {
  const double c = ReferenceClearance(w);
  const std::vector<Vec3> slots = sim::FormationSlots(w.swarm);
  const Vec3 g = w.mission.waypoints.back();
  for (const Vec3& s : slots) {
    const Vec3 p{g.x + s.x, g.y + s.y, g.z + s.z};
    if (p.x < w.arena.min.x + c || p.y < w.arena.min.y + c || p.z < w.arena.min.z + c || p.x > w.arena.max.x - c ||
        p.y > w.arena.max.y - c || p.z > w.arena.max.z - c) {
      return false;
    }
    for (const sim::Box& b : w.obstacles) {
      if (p.x > b.min.x - c && p.x < b.max.x + c && p.y > b.min.y - c && p.y < b.max.y + c && p.z > b.min.z - c &&
          p.z < b.max.z + c) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

std::string_view WorldKindName(WorldKind kind) {
  switch (kind) {
    case WorldKind::kForest: return "forest";
    case WorldKind::kWalls: return "walls";
    case WorldKind::kSlabs: return "slabs";
    case WorldKind::kCeilings: return "ceilings";
    case WorldKind::kCups: return "cups";
    case WorldKind::kCorridors: return "corridors";
    case WorldKind::kTables: return "tables";
    case WorldKind::kBoxes: return "boxes";
    case WorldKind::kMix: return "mix";
  }
  return "?";
}

WorldKind ParseWorldKind(std::string_view name) {
  std::string known;
  for (WorldKind k : kAllWorldKinds) {
    if (name == WorldKindName(k)) return k;
    known += known.empty() ? "" : ", ";
    known += WorldKindName(k);
  }
  throw std::invalid_argument(fmt::format("unknown world kind '{}' (known: {})", name, known));
}

GeneratedWorld GenerateWorld(const WorldsOptions& options, int index) {
  if (options.uavs.empty() || options.kinds.empty()) throw std::invalid_argument("worlds: no sizes or no kinds");
  for (int n : options.uavs) {
    if (n < 1 || n > 100000) throw std::invalid_argument(fmt::format("worlds: swarm size {} not in 1 .. 100000", n));
  }
  // size and kind are fixed for the world; each draw redraws the rest
  const std::uint64_t world_seed = SplitMix(options.seed ^ SplitMix(static_cast<std::uint64_t>(index) + 1));
  Rng pick(world_seed);
  // sizes weighted by rank: the smallest of k sizes k times as likely as the largest
  std::vector<int> sizes = options.uavs;
  std::sort(sizes.begin(), sizes.end());
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  const int k = static_cast<int>(sizes.size());
  int ticket = pick.Int(k * (k + 1) / 2), rank = 0;
  while (ticket >= k - rank) ticket -= k - rank++;
  GeneratedWorld out;
  out.uavs = sizes[static_cast<std::size_t>(rank)];
  out.kind = options.kinds[static_cast<std::size_t>(pick.Int(static_cast<int>(options.kinds.size())))];
  out.name = fmt::format("w{:04d}-{}-{}", index, WorldKindName(out.kind), out.uavs);
  for (int draw = 1; draw <= kMaxDraws; ++draw) {
    const std::uint64_t draw_seed = SplitMix(world_seed + static_cast<std::uint64_t>(draw) * 0x9E3779B97F4A7C15ull);
    const Draft d = DrawWorld(out.name, out.uavs, out.kind, draw_seed, options.seed, index, draw);
    const std::string file = out.name + ".yaml";
    try {
      const sim::WorldDef probe = LoadScenarioText(Assemble(d, 300), file);
      if (!GoalHasRoom(probe)) continue;
      const Reachability r = CheckReachability(probe);
      if (!r.reachable) continue;
      // generous but finite: three times the leader's path and the formation's depth, plus
      // assembly and individual flights, plus a minute; whole tens of seconds
      const double t = 60 + 3 * r.leader_m / kSpeed + 3 * d.depth / kSpeed + d.extra_time;
      out.text = Assemble(d, std::ceil(t / 10) * 10);
      (void)LoadScenarioText(out.text, file);
      out.optimum_m = r.leader_m;
      out.draws = draw;
      return out;
    } catch (const ScenarioError&) {
      continue;
    }
  }
  throw std::runtime_error(fmt::format("worlds: no valid draw of {} in {} tries", out.name, kMaxDraws));
}

std::vector<GeneratedWorld> GenerateWorlds(const WorldsOptions& options) {
  std::vector<GeneratedWorld> out;
  out.reserve(static_cast<std::size_t>(std::max(0, options.count)));
  for (int i = 0; i < options.count; ++i) out.push_back(GenerateWorld(options, i));
  return out;
}

std::string WorldsCsv(const std::vector<GeneratedWorld>& worlds) {
  std::string csv = "name,uavs,kind,optimum_m\n";
  for (const auto& w : worlds) {
    csv += fmt::format("{},{},{},{}\n", w.name, w.uavs, WorldKindName(w.kind), R2(w.optimum_m));
  }
  return csv;
}

std::vector<GeneratedWorld> WriteWorlds(const WorldsOptions& options, const std::filesystem::path& dir,
                                        const std::function<void(const GeneratedWorld&, int)>& on_world) {
  std::filesystem::create_directories(dir);
  auto write = [](const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write", path.string()));
  };
  std::vector<GeneratedWorld> worlds;
  for (int i = 0; i < options.count; ++i) {
    GeneratedWorld w = GenerateWorld(options, i);
    write(dir / (w.name + ".yaml"), w.text);
    if (on_world) on_world(w, i);
    worlds.push_back(std::move(w));
  }
  write(dir / "worlds.csv", WorldsCsv(worlds));
  return worlds;
}

}  // namespace triflock::scenario
