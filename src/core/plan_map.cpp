// The planning map (docs/algorithm.md §12): a UAV that plans for itself and
// whose reactive rules have stalled records the cells its sensors see
// occupied on a coarse grid over the arena and descends a breadth-first
// distance field from its goal, searched a bounded number of cells a decision
// while it hovers. A search that exhausts the whole arena twice (the marks
// forgotten in between) proves the goal unreachable.
//
// Layout of PlanMap::words: a nibble a cell (bits 0-1 the distance from the
// goal cell mod 3, 3: not reached; bit 2 marked occupied; bit 3 suspected
// occupied: a column above and below a cell seen beside), then a bit a cell
// for the cells the UAV has flown through (free whatever a reading later
// marks there: another UAV), then the ring of marked cells, then the search
// queue (cell indices, 16 bits each).
//
// Three tiers of search: the first counts suspected cells as occupied (walls
// and pillars stand on the floor: the way round them is at the same
// altitude, as boundary following finds it); the second too, but for the
// columns at and beside the UAV (a probe over and under what it faces, where
// it is: a face closed across the arena at one altitude is seldom open at
// another); the third only marked ones (over a partition elsewhere, through
// a ceiling); only the third proves anything. A search started again after a
// blocked move keeps its tier.
#include "controller_internal.hpp"

namespace triflock::core::detail {

namespace {

constexpr std::uint8_t kSearchIdle = 0;     // a search must start
constexpr std::uint8_t kSearchRunning = 1;  // expanding, kMapBudget cells a decision
constexpr std::uint8_t kSearchReady = 2;    // the UAV's cell is reached: descend the field
constexpr std::uint8_t kSearchForget = 3;   // forget the marks, then search anew
constexpr std::uint8_t kSearchWide = 4;     // search anew breadth-first
constexpr std::uint8_t kSearchPresume = 5;  // under a plate, boxed: PresumeAhead, then search
// PlanMapLink::probe, the vertical probe before the map (MapStep): +1 / -1 up /
// down toward the goal's altitude, +2 / -2 the other way
constexpr std::int8_t kProbeIdle = 0;
constexpr std::int8_t kProbeDone = 3;     // both ways flown: the map
constexpr std::int8_t kProbeLooking = 4;  // up kProbeLook steps, for a plate overhead
constexpr std::uint8_t kUnreached = 3;
constexpr std::uint8_t kMarked = 4;
constexpr std::uint8_t kSuspect = 8;
constexpr std::uint32_t kMaxCells = 65535;  // cell indices are 16 bits

std::uint8_t Nibble(const PlanMap& m, std::uint32_t k) {
  return static_cast<std::uint8_t>((m.words[k >> 2] >> ((k & 3u) * 4u)) & 0xFu);
}
void SetNibble(PlanMap& m, std::uint32_t k, std::uint8_t v) {
  const unsigned shift = (k & 3u) * 4u;
  const unsigned w = m.words[k >> 2];
  m.words[k >> 2] = static_cast<std::uint16_t>((w & ~(0xFu << shift)) | (unsigned{v} << shift));
}
std::uint8_t Label(const PlanMap& m, std::uint32_t k) { return Nibble(m, k) & 3u; }
bool Marked(const PlanMap& m, std::uint32_t k) { return (Nibble(m, k) & kMarked) != 0; }

Real CellM(const PlanMap& m) { return static_cast<Real>(m.cell_m); }

// The cell holding p (-1: outside the grid); `clamp`: the nearest cell instead.
std::int32_t CellOf(const PlanMap& m, Vec3 p, bool clamp) {
  std::int32_t index[3];
  for (int a = 0; a < 3; ++a) {
    const Real u = (p[a] - static_cast<Real>(m.origin[a])) / CellM(m);
    std::int32_t i = static_cast<std::int32_t>(u + (u >= 0.0f ? 0.5f : -0.5f));
    if (i < 0 || i >= m.n[a]) {
      if (!clamp) return -1;
      i = i < 0 ? 0 : m.n[a] - 1;
    }
    index[a] = i;
  }
  return (index[2] * m.n[1] + index[1]) * m.n[0] + index[0];
}

// The centre of cell k. (TRIFLOCK_SMALL: one copy for the readings, the descent and the marks' report.)
TRIFLOCK_SMALL Vec3 CentreOf(const PlanMap& m, std::uint32_t k) {
  const std::uint32_t x = k % m.n[0];
  const std::uint32_t y = (k / m.n[0]) % m.n[1];
  const std::uint32_t z = k / (std::uint32_t{m.n[0]} * m.n[1]);
  return {m.origin[0] + static_cast<Real>(x) * CellM(m), m.origin[1] + static_cast<Real>(y) * CellM(m),
          m.origin[2] + static_cast<Real>(z) * CellM(m)};
}

// The six neighbours of cell k, in the order of Dir (-1: off the grid). (All
// at once: the cell's coordinates are two divisions, and a decision asks for
// most of the six.)
void Neighbours(const PlanMap& m, std::uint32_t k, std::int32_t* out) {
  const std::uint32_t nx = m.n[0];
  const std::uint32_t nxy = nx * m.n[1];
  const std::uint32_t x = k % nx;
  const std::uint32_t y = (k / nx) % m.n[1];
  const std::uint32_t z = k / nxy;
  out[static_cast<int>(Dir::kFront)] = x + 1 < nx ? static_cast<std::int32_t>(k + 1) : -1;
  out[static_cast<int>(Dir::kBack)] = x > 0 ? static_cast<std::int32_t>(k - 1) : -1;
  out[static_cast<int>(Dir::kLeft)] = y + 1u < m.n[1] ? static_cast<std::int32_t>(k + nx) : -1;
  out[static_cast<int>(Dir::kRight)] = y > 0 ? static_cast<std::int32_t>(k - nx) : -1;
  out[static_cast<int>(Dir::kTop)] = z + 1u < m.n[2] ? static_cast<std::int32_t>(k + nxy) : -1;
  out[static_cast<int>(Dir::kBottom)] = z > 0 ? static_cast<std::int32_t>(k - nxy) : -1;
}

// x rounded toward zero. (In 32 bits: a float of magnitude 2^24 or more is
// whole already, and a 64-bit conversion is a software routine on a 32-bit
// target, libgcc's computing in double. TRIFLOCK_SMALL: a copy for its two uses.)
TRIFLOCK_SMALL Real Truncate(Real x) {
  return Abs(x) < 16777216.0f ? static_cast<Real>(static_cast<std::int32_t>(x)) : x;
}

// The cells' nibbles, words [0, n), rewritten as (word & keep) | set, two
// words a load and store: 32-bit accesses, which may alias the 16-bit words
// (PlanMap::words is 4-byte aligned). A search's start and a new grid clear
// every cell in one decision (docs/onboard.md, "What a decision costs on the
// target").
using WordPair [[gnu::may_alias]] = std::uint32_t;
[[gnu::noinline]] void RewriteCells(std::uint16_t* words, std::uint32_t n, std::uint32_t keep, std::uint32_t set) {
  auto* pair = reinterpret_cast<WordPair*>(words);
  for (auto* const end = pair + n / 2u; pair != end; ++pair) *pair = (*pair & keep) | set;
  if (n & 1u) words[n - 1] = static_cast<std::uint16_t>((words[n - 1] & keep) | set);
}

// Lays the grid over [lo, hi] with cells of `k` lattice steps, its centres
// on the UAV's lattice (so it can stand on them); false when it does not fit.
bool TryLayOut(const ControllerParams& params, PlanMap& m, const Vec3& at, const Vec3& lo, const Vec3& hi, int k) {
  m.goal_cell = -1;  // (a new grid: the goal's cell is found again)
  m.free_dirs = 0;   // (and no neighbour is known seen free)
  const Real c = static_cast<Real>(k) * params.step_m;
  std::uint32_t count = 1;
  for (int a = 0; a < 3; ++a) {
    if (hi[a] < lo[a]) return false;
    const Real below = at[a] - lo[a];
    // whole cells from the UAV's coordinate down to lo (negative: it is below lo)
    const Real f0 = below / c;
    const Real f = f0 >= 0.0f ? Truncate(f0 + kEps) : -Truncate(-f0 + 1.0f - kEps);
    const Real origin = at[a] - f * c;
    const Real span = (hi[a] - origin) / c;
    if (span < 0.0f || span > 65534.0f) return false;
    const auto n = static_cast<std::uint32_t>(span + kEps) + 1u;
    m.origin[a] = static_cast<float>(origin);
    m.n[a] = static_cast<std::uint16_t>(n);
    count *= n;
    if (count > kMaxCells) return false;
  }
  const std::uint32_t nibble_words = (count + 3u) / 4u;
  const std::uint32_t visited_words = 2u * ((count + 15u) / 16u);  // flown through; presumed occupied
  // an A* search's open cells are the surface of the box between goal and
  // UAV, or more round what blocks it: the queue gets a tenth of the cells,
  // and of what is left up to a quarter; the marks get the rest (up to one a
  // cell): a ring smaller than the surfaces a UAV has seen forgets the first
  // walls while it maps the last, and it sweeps them again
  const std::uint32_t ring_min = count / 16u > 64u ? count / 16u : 64u;
  const std::uint32_t queue_min = count / 10u > 64u ? count / 10u : 64u;
  if (nibble_words + visited_words + ring_min + queue_min > m.word_count) return false;
  const std::uint32_t free = m.word_count - (nibble_words + visited_words + ring_min + queue_min);
  const std::uint32_t queue_more = count / 4u > queue_min ? count / 4u - queue_min : 0u;
  const std::uint32_t queue = queue_min + (free < queue_more ? free : queue_more);
  const std::uint32_t spare = m.word_count - (nibble_words + visited_words + queue);
  const std::uint32_t ring = spare < count ? spare : count;
  m.cell_m = static_cast<float>(c);
  m.visited_at = nibble_words;
  m.presumed_at = nibble_words + visited_words / 2u;
  m.ring_at = nibble_words + visited_words;
  m.ring_cap = ring;
  m.queue_at = m.ring_at + ring;
  m.queue_cap = m.word_count - m.queue_at;
  m.ring_head = m.ring_count = 0;
  RewriteCells(m.words, nibble_words, 0, 0x33333333u);  // no distance, nothing marked
  __builtin_memset(m.words + nibble_words, 0, visited_words * sizeof(std::uint16_t));
  return true;
}

bool Visited(const PlanMap& m, std::uint32_t k) { return (m.words[m.visited_at + (k >> 4)] >> (k & 15u)) & 1u; }
void SetVisited(PlanMap& m, std::uint32_t k, bool on) {
  std::uint16_t& w = m.words[m.visited_at + (k >> 4)];
  w = static_cast<std::uint16_t>(on ? (w | (1u << (k & 15u))) : (w & ~(1u << (k & 15u))));
}

bool Presumed(const PlanMap& m, std::uint32_t k) { return (m.words[m.presumed_at + (k >> 4)] >> (k & 15u)) & 1u; }
void SetPresumed(PlanMap& m, std::uint32_t k, bool on) {
  std::uint16_t& w = m.words[m.presumed_at + (k >> 4)];
  w = static_cast<std::uint16_t>(on ? (w | (1u << (k & 15u))) : (w & ~(1u << (k & 15u))));
}

void SetBits(PlanMap& m, std::uint32_t k, std::uint8_t bits) {
  SetNibble(m, k, static_cast<std::uint8_t>(Nibble(m, k) | bits));
}
void ClearBits(PlanMap& m, std::uint32_t k, std::uint8_t bits) {
  SetNibble(m, k, static_cast<std::uint8_t>(Nibble(m, k) & ~bits));
}

// The grid: the whole arena in kMapCellM cells if it fits (up to twice as
// large), else a window round the UAV and its goal in the same cells; false
// when neither fits. Cell centres keep clearance + step from the arena's faces.
bool LayOut(const ControllerParams& params, PlanMap& m, const Vec3& at, const Vec3& goal) {
  const Real face = params.clearance_m + params.step_m;
  const Vec3 lo = params.arena_min + Vec3{face, face, face};
  const Vec3 hi = params.arena_max - Vec3{face, face, face};
  int k = static_cast<int>(kMapCellM / params.step_m + 0.5f);
  if (k < 1) k = 1;
  m.n[0] = m.n[1] = m.n[2] = 0;
  for (int whole = k; whole <= 2 * k; ++whole) {  // the whole arena, in cells up to twice as large
    if (TryLayOut(params, m, at, lo, hi, whole)) {
      // a failed search proves the goal unreachable only in kMapCellM cells:
      // a coarser cell can close a gap of a metre
      m.whole_arena = true;
      m.proves = whole == k;
      return true;
    }
  }
  m.whole_arena = false;
  m.proves = false;
  Vec3 wlo, whi;
  for (int a = 0; a < 3; ++a) {
    wlo[a] = (at[a] < goal[a] ? at[a] : goal[a]) - kMapWindowM;
    whi[a] = (at[a] > goal[a] ? at[a] : goal[a]) + kMapWindowM;
    wlo[a] = wlo[a] < lo[a] ? lo[a] : wlo[a];
    whi[a] = whi[a] > hi[a] ? hi[a] : whi[a];
  }
  // (cells over twice kMapCellM would close the gaps the map is for: then no map)
  for (int coarse = k; coarse <= 2 * k; ++coarse) {
    if (TryLayOut(params, m, at, wlo, whi, coarse)) return true;
  }
  m.n[0] = m.n[1] = m.n[2] = 0;
  return false;
}

void ForgetMarks(PlanMap& m) {  // and the suspicions
  m.ring_head = m.ring_count = 0;
  RewriteCells(m.words, m.visited_at, 0x33333333u, 0);
  // the presumed bits, which end where the ring starts
  __builtin_memset(m.words + m.presumed_at, 0, (m.ring_at - m.presumed_at) * sizeof(std::uint16_t));
}

void Mark(PlanMap& m, std::uint32_t k) {
  if (Marked(m, k)) return;
  if (m.ring_count == m.ring_cap) {  // full: the oldest mark is forgotten
    ClearBits(m, m.words[m.ring_at + m.ring_head], kMarked);
  } else {
    ++m.ring_count;
  }
  m.words[m.ring_at + m.ring_head] = static_cast<std::uint16_t>(k);
  m.ring_head = (m.ring_head + 1u) % m.ring_cap;
  SetBits(m, k, kMarked);
  if (static_cast<std::int32_t>(k) == m.next) m.next = -1;
}

// The column of cell k, all but k itself, is suspected occupied.
// Below it, the column is also presumed occupied: a wall stands on the floor
// (the third tier looks for a way over it, or through a plate, not under it).
void Suspect(PlanMap& m, std::uint32_t k) {
  const std::uint32_t nxy = std::uint32_t{m.n[0]} * m.n[1];
  for (std::uint32_t j = k % nxy; j < nxy * m.n[2]; j += nxy) {
    if (j == k) continue;
    SetBits(m, j, kSuspect);
    if (j < k && !Visited(m, j)) SetPresumed(m, j, true);
  }
}

// Cell k seen occupied along `axis`: marked, and the first time, a column seen
// from the side suspected (Suspect), a plate seen over or under presumed
// over the four cells beside it.
void MarkSeen(PlanMap& m, std::uint32_t k, int axis) {
  if (!Marked(m, k)) {
    if (axis != 2) {
      Suspect(m, k);
    } else {  // a plate seen over or under: the cells beside it are presumed occupied
      std::int32_t beside[kDirCount];
      Neighbours(m, k, beside);
      for (int b = 0; b < 4; ++b) {
        const std::int32_t j = beside[b];
        if (j >= 0 && !Visited(m, static_cast<std::uint32_t>(j))) SetPresumed(m, static_cast<std::uint32_t>(j), true);
      }
    }
  }
  Mark(m, k);
}

// Under a plate with the way ahead blocked along `axis`: what blocks it is
// presumed to close the level under the plate across its width, from the
// floor up to the UAV's layer (docs/algorithm.md §12, "Under a plate"): the
// cells ahead of the UAV's, along the other horizontal axis. A lower level
// closed at its far end is found through the plate, not by sweeping the wall.
void PresumeAhead(PlanMap& m, std::uint32_t own, int axis, bool positive) {
  const std::uint32_t nx = m.n[0];
  const std::uint32_t nxy = nx * m.n[1];
  const std::uint32_t step = axis == 0 ? 1u : nx;    // along the blocked axis
  const std::uint32_t along = axis == 0 ? nx : 1u;   // along what blocks it
  const std::uint32_t x = own % nx;
  const std::uint32_t y = (own / nx) % m.n[1];
  const std::uint32_t c = axis == 0 ? x : y;
  if (positive ? c + 1u >= m.n[axis] : c == 0u) return;
  const std::uint32_t ahead = positive ? own + step : own - step;
  // from the row's first cell on the floor, a layer at a time, up to the UAV's
  for (std::uint32_t row = ahead % nxy - (axis == 0 ? y : x) * along; row <= ahead; row += nxy) {
    for (std::uint32_t i = 0, j = row; i < m.n[1 - axis]; ++i, j += along) {
      if (!Visited(m, j)) SetPresumed(m, j, true);
    }
  }
}

// Every active reading marks the cell just behind what it saw (the UAV's own
// cell never: then the next one that way), and one beside the UAV has its
// column suspected. A reading counts only while the UAV is within a step of
// its cell's centre across the reading: a cone seen from a cell's edge
// reaches into the next cell over and would close a gap of two cells. The
// UAV's own cell, and a neighbour no sensor sees anything toward, are seen
// free: no longer suspected.
//
// A neighbour seen free once since the UAV came into its cell is not cleared
// again (PlanMap::free_cell, free_dirs): nothing sets a neighbour's suspected
// or presumed bit while the UAV stays there. A reading suspects and presumes
// only in the column of a cell along its own axis, never the UAV's column nor
// one beside the UAV at its altitude, and presumes over a plate only beside
// that plate's cell, in the UAV's column; what a decision does after
// MarkReadings (marks, labels, ForgetMarks) sets neither bit; a disengaged
// map is not written; a new grid forgets free_dirs (TryLayOut). For the same
// reasons the clearing may come before the marking: they touch no bit in
// common.
void MarkReadings(const ControllerParams& params, PlanMap& m, const Perception& s, Vec3 at, std::uint32_t own,
                  std::uint32_t goal) {
  ClearBits(m, own, kSuspect);
  SetVisited(m, own, true);
  const unsigned inactive = ~s.active_mask & ((1u << kDirCount) - 1u);
  const unsigned seen = m.free_cell == static_cast<std::int32_t>(own) ? m.free_dirs : 0u;
  m.free_cell = static_cast<std::int32_t>(own);
  m.free_dirs = static_cast<std::uint8_t>(seen | inactive);
  const unsigned clear0 = inactive & ~seen;
  if (clear0 == 0 && s.active_mask == 0) return;  // nothing new seen free, nothing seen
  const Vec3 centre = CentreOf(m, own);
  std::int32_t around[kDirCount];
  Neighbours(m, own, around);
  for (unsigned clear = clear0; clear != 0; clear &= clear - 1u) {
    const std::int32_t j = around[__builtin_ctz(clear)];
    if (j >= 0) {
      ClearBits(m, static_cast<std::uint32_t>(j), kSuspect);
      SetPresumed(m, static_cast<std::uint32_t>(j), false);
    }
  }
  for (unsigned active = s.active_mask; active != 0; active &= active - 1u) {
    const int d = __builtin_ctz(active);
    const Dir dir = static_cast<Dir>(d);
    bool centred = true;
    for (int a = 0; a < 3; ++a) {
      if (a != AxisOf(dir) && Abs(at[a] - centre[a]) > params.step_m + kEps) centred = false;
    }
    if (!centred) continue;
    std::int32_t k = CellOf(m, at + (s.reading[d] + 0.5f * params.step_m) * UnitOf(dir), false);
    if (k == static_cast<std::int32_t>(own)) k = around[d];
    if (k < 0 || k == static_cast<std::int32_t>(goal) || Visited(m, static_cast<std::uint32_t>(k))) continue;
    MarkSeen(m, static_cast<std::uint32_t>(k), AxisOf(dir));
  }
}

// The Manhattan distance in cells between cells a and b.
std::uint32_t CellDistance(const PlanMap& m, std::uint32_t a, std::uint32_t b) {
  const std::uint32_t nx = m.n[0];
  const std::uint32_t ny = m.n[1];
  const std::uint32_t ax = a % nx, ay = (a / nx) % ny, az = a / nx / ny;
  const std::uint32_t bx = b % nx, by = (b / nx) % ny, bz = b / nx / ny;
  return (ax > bx ? ax - bx : bx - ax) + (ay > by ? ay - by : by - ay) + (az > bz ? az - bz : bz - az);
}

// A new A* search from the goal cell toward `to`, the UAV's (a decision of its
// own: it clears every cell's distance).
void StartSearch(PlanMap& m, std::uint32_t goal, std::uint32_t to, std::uint8_t tier, bool wide) {
  m.tier = tier;
  m.search_wide = wide;
  RewriteCells(m.words, m.visited_at, 0xFFFFFFFFu, 0x33333333u);
  SetNibble(m, goal, 0);  // distance 0, never marked or suspected
  m.words[m.queue_at] = static_cast<std::uint16_t>(goal);
  m.queue_head = 0;
  m.queue_size = 1;
  m.queue_near = 1;
  m.search_f = wide ? 0u : CellDistance(m, goal, to);
  m.search_to = static_cast<std::int32_t>(to);
  m.next = -1;
  m.search = kSearchRunning;
}

enum class SearchResult : std::uint8_t { kRunning, kFound, kNoPath, kOverflow };

// Expands at most `budget` cells of the A* search from the goal toward the
// cell it heads for (the UAV's), with the Manhattan distance to it as the
// heuristic h. Moves cost one cell each, so a cell's f = g + h is its
// parent's or two more: the queue holds two buckets, the least f at the
// front (last in, first out: the deepest first, which in open space expands
// little more than the way itself) and f + 2 at the back. A cell's label is
// its g mod 3; g and the parity of its Manhattan distance from the goal
// agree, and a queued g is at most 2 over the least, so a label also tells
// whether a new way to a queued cell is shorter (docs/algorithm.md §12). When
// it stops at the UAV's cell, that cell and every cell on a descent of the
// labels from it have their least g: the descent is a shortest way. The
// UAV's own cell is reached even when it is marked; a cell flown through is
// free whatever is marked there. (A decision's instructions are bounded by
// kMapBudget expansions.)
// (Out of MapStep: inlined, its registers are saved and restored by every
// decision of the map, and built for size MapStep's caller grows past the
// inliner's limits; docs/firmware.md.)
TRIFLOCK_HOT [[gnu::noinline]] SearchResult RunSearch(PlanMap& m, int budget) {
  const auto to = static_cast<std::uint32_t>(m.search_to);
  // locals: a store into the words may alias the header's 16-bit fields, so
  // the loop reads none of them
  std::uint16_t* const words = m.words;
  const std::uint16_t* const visited = m.words + m.visited_at;
  std::uint16_t* const queue = m.words + m.queue_at;
  const std::uint32_t cap = m.queue_cap;
  std::uint32_t head = m.queue_head;
  std::uint32_t size = m.queue_size;
  std::uint32_t near = m.queue_near;
  std::uint32_t f = m.search_f;
  const unsigned occupied = m.tier >= 2 ? kMarked : kMarked | kSuspect;
  const std::uint16_t* const presumed = m.tier == 2 ? m.words + m.presumed_at : nullptr;  // the third tier's
  const std::uint32_t nx = m.n[0];
  const std::uint32_t ny = m.n[1];
  const std::uint32_t nz = m.n[2];
  const std::uint32_t nxy = nx * ny;
  const std::uint32_t tx = to % nx;
  const std::uint32_t ty = (to / nx) % ny;
  const std::uint32_t tz = to / nxy;
  const bool wide = m.search_wide;  // breadth-first: h = 0, a bucket per g
  // the second tier probes over and under where the UAV is: a suspected cell
  // counts as free only in the UAV's own column and the four beside it
  const bool probe = m.tier == 1;
  SearchResult result = SearchResult::kRunning;
  for (; budget > 0; --budget) {
    if (near == 0) {  // the bucket is spent: the next one's f
      if (size == 0) {
        result = SearchResult::kNoPath;
        break;
      }
      near = size;
      f += wide ? 1u : 2u;
      if (((words[to >> 2] >> ((to & 3u) * 4u)) & 3u) != kUnreached) {  // queued at this f: the least
        result = SearchResult::kFound;
        break;
      }
    }
    const std::uint32_t k = queue[head];
    if (++head == cap) head = 0;
    --size;
    --near;
    const std::uint32_t x = k % nx;
    const std::uint32_t yz = k / nx;
    const std::uint32_t y = yz % ny;
    const std::uint32_t z = yz / ny;
    const std::uint32_t dx = x > tx ? x - tx : tx - x;
    const std::uint32_t dy = y > ty ? y - ty : ty - y;
    const std::uint32_t dz = z > tz ? z - tz : tz - z;
    const std::uint32_t g = wide ? f : f - (dx + dy + dz);
    const unsigned here = (words[k >> 2] >> ((k & 3u) * 4u)) & 3u;
    // queued again at a less g after it was queued at this f: expanded already
    if (here != g % 3u) continue;
    const unsigned label = here == 2u ? 0u : here + 1u;
    const unsigned longer = wide ? 4u : here;  // g_k + 3, two more than this way's g_k + 1
    // the six neighbours u (at ux, uy) in the order +x, -x, +y, -y, +z, -z; u
    // is `nearer` `to` when its f is the bucket's (breadth-first: never, every
    // cell goes to the next bucket). One body in a loop rather than six
    // copies or calls: the size build's flash and registers
#if !defined(__OPTIMIZE_SIZE__)
#pragma GCC unroll 6
#endif
    for (unsigned d = 0; d < 6u; ++d) {
      std::uint32_t u, ux = x, uy = y;
      bool nearer;
      switch (d) {
        case 0: if (x + 1 >= nx) continue; u = k + 1; ux = x + 1; nearer = x < tx; break;
        case 1: if (x == 0) continue; u = k - 1; ux = x - 1; nearer = x > tx; break;
        case 2: if (y + 1 >= ny) continue; u = k + nx; uy = y + 1; nearer = y < ty; break;
        case 3: if (y == 0) continue; u = k - nx; uy = y - 1; nearer = y > ty; break;
        case 4: if (z + 1 >= nz) continue; u = k + nxy; nearer = z < tz; break;
        default: if (z == 0) continue; u = k - nxy; nearer = z > tz; break;
      }
      nearer = nearer && !wide;
      const unsigned shift = (u & 3u) * 4u;
      const unsigned w = words[u >> 2];
      const unsigned v = (w >> shift) & 0xFu;
      const unsigned had = v & 3u;
      // reached before: with g two less (its label one more, mod 3) or the
      // same, it stays; with g two more (its label two more) this way is
      // shorter (breadth-first, a cell reached before is never further)
      if (had != kUnreached && had != longer) continue;
      const bool blocked = (v & occupied) || (presumed && ((presumed[u >> 4] >> (u & 15u)) & 1u));
      if (blocked && u != to && !((visited[u >> 4] >> (u & 15u)) & 1u)) {
        if (!probe || (v & kMarked)) continue;
        if ((ux > tx ? ux - tx : tx - ux) + (uy > ty ? uy - ty : ty - uy) > 1) continue;
      }
      words[u >> 2] = static_cast<std::uint16_t>((w & ~(3u << shift)) | (label << shift));
      if (u == to && (nearer || wide)) {  // at the least f: no way to it is shorter
        result = SearchResult::kFound;
        break;
      }
      if (size >= cap) {
        result = SearchResult::kOverflow;
        break;
      }
      if (nearer) {  // the front, the bucket expanded now
        head = head == 0 ? cap - 1 : head - 1;
        queue[head] = static_cast<std::uint16_t>(u);
        ++near;
      } else {  // the back, the next bucket
        const std::uint32_t back = head + size;
        queue[back >= cap ? back - cap : back] = static_cast<std::uint16_t>(u);
      }
      ++size;
    }
    if (result != SearchResult::kRunning) break;
  }
  m.queue_head = head;
  m.queue_size = size;
  m.queue_near = near;
  m.search_f = f;
  return result;
}

// The neighbour one cell nearer the goal, in the weights' order (the heaviest
// axis first, as the greedy descent reduces it first): -1 when none is free.
std::int32_t Downhill(const ControllerParams& params, const PlanMap& m, std::uint32_t own) {
  const std::uint8_t lower = static_cast<std::uint8_t>((Label(m, own) + 2u) % 3u);
  // (the probe's suspected cells beside the UAV are free: only marks count)
  const std::uint8_t occupied = m.tier == 0 ? kMarked | kSuspect : kMarked;
  int axes[3] = {0, 1, 2};
  if (m.tier >= 1) {  // over or under: the altitude first
    axes[0] = 2;
    axes[2] = 0;
  }
  for (int i = m.tier >= 1 ? 2 : 1; i < 3; ++i) {  // stable sort by weight, heaviest first
    for (int j = i; j > 0 && params.weights[axes[j]] > params.weights[axes[j - 1]]; --j) {
      const int t = axes[j];
      axes[j] = axes[j - 1];
      axes[j - 1] = t;
    }
  }
  std::int32_t around[kDirCount];
  Neighbours(m, own, around);
  for (int i = 0; i < 6; ++i) {
    const Dir d = DirOf(axes[i / 2], i % 2 == 0);
    const std::int32_t j = around[static_cast<int>(d)];
    if (j < 0) continue;
    const std::uint8_t v = Nibble(m, static_cast<std::uint32_t>(j));
    const bool blocked = (v & occupied) || (m.tier == 2 && Presumed(m, static_cast<std::uint32_t>(j)));
    if ((!blocked || Visited(m, static_cast<std::uint32_t>(j))) && (v & 3u) == lower) return j;
  }
  return -1;
}

// The way toward the goal blocked along x or y, where more than a step of it
// is left (docs/algorithm.md §12, "Under a plate" and "Climbing first").
bool WayBlocked(const ControllerParams& params, const Perception& s, Vec3 at, Vec3 goal) {
  return (Abs(goal.x - at.x) > params.step_m && Blocked(s, DirOf(0, goal.x > at.x))) ||
         (Abs(goal.y - at.y) > params.step_m && Blocked(s, DirOf(1, goal.y > at.y)));
}

bool OnCentre(const ControllerParams& params, const Vec3& at, const Vec3& p) {
  for (int a = 0; a < 3; ++a) {
    if (Abs(p[a] - at[a]) > 0.5f * params.step_m + kEps) return false;
  }
  return true;
}

// The map hands the decisions back to the reactive rules, which start
// counting their progress afresh (unless keep_count: a dissolved follower
// brought into its slot's cell goes on counting, so that one whose slot is
// in or against an obstacle settles by the slot rules, SettleAtSlot, rather
// than leaving the cell and being flown back to it to the end of the mission).
void Disengage(ControllerState* state, PlanMapLink& link, std::int16_t rest, bool keep_count = false) {
  PlanMap& m = *link.plan;
  m.engaged = false;
  m.next = -1;
  link.rest = rest;
  if (!keep_count) {
    state->stall = 0;
    state->best_cost = kHuge;
  }
  state->hold_z = state->target.z;  // the phases hold where the map left it
  state->hold_x = state->target.x;
  ResetManeuver(state);
}

}  // namespace

bool MapStep(const ControllerParams& params, ControllerState* state, const Perception& s, const Vec3& at,
             const Vec3& goal, Mode cls, bool may_prove, Decision* out) {
  PlanMapLink& link = params.workspace->map;
  if (link.plan && link.plan->unreachable) {
    *out = Hover(Mode::kWait);
    return true;
  }
  // an opening overhead: a plate seen at the last kOpeningRun decisions (not
  // a pillar's edge the upward cone grazed in passing), nothing seen up after
  // a move along x or y (not after a hover: what went was another UAV), and
  // the goal higher than any plate the upward sensor could have seen: the
  // held altitude becomes the goal's, and the UAV climbs through it
  // (docs/algorithm.md §12, "An opening overhead")
  const Vec3 moved = at - state->origin;
  const bool opening = may_prove && link.plate_run >= kOpeningRun && !s.active[static_cast<int>(Dir::kTop)] &&
                       Abs(moved.z) < kEps && Abs(moved.x) + Abs(moved.y) > kEps &&
                       goal.z > at.z + params.sensor_range_m;
  // (a plate is level: flown along at one altitude, its reading stays the
  // same, to a 250th of the range, and the run grows only then; other UAVs
  // overhead in a crowd come and go at other distances, and so does a plate's
  // edge as the UAV leaves it)
  const bool plate = PlateOver(params, s, at);
  const std::uint8_t up =
      plate ? static_cast<std::uint8_t>(s.reading[static_cast<int>(Dir::kTop)] / params.sensor_range_m * 250.0f)
            : std::uint8_t{0};
  if (!plate) {
    link.plate_run = 0;
  } else if (link.plate_run == 0 || (up <= link.plate_at + 1 && up + 1 >= link.plate_at)) {
    if (link.plate_run < kOpeningRun) ++link.plate_run;
  }
  link.plate_at = up;
  if (opening) {
    if (link.plan && link.plan->engaged) Disengage(state, link, 0);
    state->hold_z = goal.z;
    state->stall = 0;
    link.since_best = 0;
    ResetManeuver(state);
    if (Blocked(s, Dir::kTop)) return false;
    *out = Move(Dir::kTop, cls);
    return true;
  }
  const float left_m = static_cast<float>(Abs(goal.x - at.x) + Abs(goal.y - at.y) + Abs(goal.z - at.z));
  const Vec3 goal_f{static_cast<float>(goal.x), static_cast<float>(goal.y), static_cast<float>(goal.z)};
  if (!(Vec3{link.goal[0], link.goal[1], link.goal[2]} == goal_f)) {  // a new goal
    link.goal[0] = static_cast<float>(goal.x);
    link.goal[1] = static_cast<float>(goal.y);
    link.goal[2] = static_cast<float>(goal.z);
    link.best_m = left_m;
    link.since_best = 0;
    link.probe = kProbeIdle;
    if (link.plan) {  // a new distance field
      link.plan->goal_cell = -1;
      link.plan->search = kSearchIdle;
      link.plan->tier = 0;
      link.plan->failures = 0;
    }
  }
  if (!link.plan || !link.plan->engaged) {
    if (left_m < link.best_m - kMapProgressM) {
      link.best_m = left_m;
      link.since_best = 0;
      link.probe = kProbeIdle;
    } else if (link.since_best < kMapNoBest) {
      ++link.since_best;
    }
    if (link.rest > 0) {
      --link.rest;
      return false;
    }
    // the reactive rules' own progress count, or ours: theirs starts afresh at
    // each new altitude or search plane, so a UAV that sweeps a wall from one
    // altitude to the next may never stall by it
    // ... or at once under a plate with the way ahead blocked: the reactive
    // rules never look for an opening overhead (after the dissolve too: a
    // follower left under a plate would sweep the wall ahead to the end)
    const bool blocked = WayBlocked(params, s, at, goal);
    const bool boxed = blocked && plate;
    if (state->stall < kMapStall && link.since_best < kMapNoBest && !boxed) return false;
    // a dissolved follower: the map is its last resort, and within a spacing
    // of its slot it settles by the slot rules (SettleAtSlot). Under a plate it
    // takes the map at once, and climbs first, but only over kMapNearSpacings
    // from its slot: nearer, what is over it may be a neighbour settled at its
    // own slot (a formation's rows are a spacing apart) and what blocks it the
    // obstacle its slot is against, where the slot rules settle it
    const bool near =
        Dot(goal - at, goal - at) <= kMapNearSpacings * kMapNearSpacings * params.spacing_m * params.spacing_m;
    if (!may_prove && ((link.since_best < kMapNoBest && (!boxed || near)) || WithinSpacing(params, at, goal))) {
      return false;
    }
    // nothing overhead and the way toward the goal blocked: the vertical probe
    // (docs/algorithm.md §12, "The vertical probe"), a step a decision. Up
    // kProbeLook steps first, to see whether a plate is over the UAV (then the
    // map takes over at its third tier); then toward the goal's altitude (down
    // when the goal is lower, else up), to the floor or the arena's top; then
    // the other way, once: the top of what blocks it, or its bottom (a
    // ceiling's upper level is closed by a wall from the plate to the arena's
    // top). Where the probe no longer sees the way blocked, the map takes over
    // from there. A probe that found the face closed from floor to top makes
    // the next one a climb only (walls and corridors close the whole height);
    // one that found a way makes the next one whole again. A UAV probes again
    // only once it has flown nearer the goal than ever. Never into a
    // neighbour's way: the beacons block it, and the move would be asked for
    // again at every decision.
    if (!blocked && link.probe != kProbeIdle && link.probe != kProbeDone) link.probe_closed = false;  // a way found
    if (blocked && (may_prove || !near) && !plate && link.probe != kProbeDone) {
      if (link.probe == kProbeIdle) {
        link.probe = link.probe_closed ? 2 : kProbeLooking;  // after a face closed from floor to top: a climb only
        link.probe_steps = 0;
      }
      if (link.probe == kProbeLooking) {
        if (link.probe_steps < kProbeLook && at.z + params.block_distance_m < params.arena_max.z &&
            !Blocked(s, Dir::kTop)) {
          ++link.probe_steps;
          *out = Move(Dir::kTop, cls);
          return true;
        }
        link.probe = goal.z < at.z - params.block_distance_m ? -1 : 1;
      }
      for (int leg = 0; leg < 2; ++leg) {
        const bool down = link.probe < 0;
        const Dir v = down ? Dir::kBottom : Dir::kTop;
        const bool room = down ? at.z - params.block_distance_m > params.arena_min.z
                               : at.z + params.block_distance_m < params.arena_max.z;
        // (what the sensor that way sees, but for the arena's floor or top)
        const Real r = s.reading[static_cast<int>(v)];
        const bool seen = s.active[static_cast<int>(v)] && (down ? at.z - r > params.arena_min.z + params.step_m
                                                                  : at.z + r < params.arena_max.z - params.step_m);
        if (room && !seen && !Blocked(s, v)) {
          *out = Move(v, cls);
          return true;
        }
        if (link.probe == 2 || link.probe == -2) {
          link.probe = kProbeDone;
          link.probe_closed = true;
          break;
        }
        link.probe = static_cast<std::int8_t>(down ? 2 : -2);  // the other way, once
      }
    }
    if (!link.plan) {
      link.wants = true;  // the caller hands the map over before the next tick
      return false;
    }
    link.wants = false;
    PlanMap& m = *link.plan;
    TRIFLOCK_ASSERT((reinterpret_cast<std::uintptr_t>(m.words) & 3u) == 0);  // RewriteCells' pairs
    // a window is laid anew round where the UAV and its goal are now
    if ((m.n[0] == 0 || !m.whole_arena) && !LayOut(params, m, at, goal)) {
      link.rest = kMapRestNever;  // too little memory for any grid: the reactive rules fly
      return false;
    }
    m.engaged = true;
    m.decisions = 0;
    m.failures = 0;
    m.search = boxed ? kSearchPresume : kSearchIdle;
    m.tier = boxed ? 2 : 0;
    ResetManeuver(state);
  }
  PlanMap& m = *link.plan;
  ++m.decisions;
  const auto own = static_cast<std::uint32_t>(CellOf(m, at, true));
  // (the goal's cell is found once a grid and goal: its indices are three divisions)
  if (m.goal_cell < 0) m.goal_cell = CellOf(m, goal, true);
  const auto goal_cell = static_cast<std::uint32_t>(m.goal_cell);
  MarkReadings(params, m, s, at, own, goal_cell);
  // two cells nearer the goal than the reactive rules ever came, or in the
  // goal's cell: they fly on (a fine lattice passes gaps a cell closes)
  if (own == goal_cell || static_cast<Real>(left_m) < static_cast<Real>(link.best_m) - 2.0f * CellM(m)) {
    Disengage(state, link, 0, own == goal_cell && !may_prove);
    return false;
  }
  if (m.decisions > kMapMaxDecisions) {
    Disengage(state, link, kMapRest);
    return false;
  }

  if (m.search == kSearchReady && Label(m, own) != kUnreached) {
    const bool under = plate;
    for (int tries = 0; tries < kDirCount + 1; ++tries) {
      if (m.next < 0) {
        m.next = Downhill(params, m, own);
        if (m.next < 0) break;
        // (the next cell's centre is found when the cell is chosen, not every decision)
        const Vec3 c = CentreOf(m, static_cast<std::uint32_t>(m.next));
        m.next_centre[0] = c.x;
        m.next_centre[1] = c.y;
        m.next_centre[2] = c.z;
      }
      // the next cell's centre; under a plate, in the UAV's layer, at its own
      // altitude: where its upward sensor still sees the plate (docs/algorithm.md §12)
      Vec3 to{m.next_centre[0], m.next_centre[1], m.next_centre[2]};
      if (under && Abs(to.z - at.z) < 0.5f * CellM(m)) to.z = at.z;
      if (OnCentre(params, at, to)) {
        m.next = -1;
        continue;
      }
      Dir dir = Dir::kFront;
      if (MoveToward(params, s, at, to, &dir)) {
        m.held = 0;
        *out = Move(dir, cls);
        return true;
      }
      if (m.next == static_cast<std::int32_t>(goal_cell)) {
        Disengage(state, link, 0);  // the way into the goal's cell is blocked: the reactive rules try
        return false;
      }
      const auto next = static_cast<std::uint32_t>(m.next);
      if (Visited(m, next) && ++m.held <= kMapHold) {
        *out = Hover(cls);  // flown through before: something that moves is in the way
        return true;
      }
      m.held = 0;
      SetVisited(m, next, false);
      // the sensors block the way there. Along x or y: as a side reading
      // would record it (a UAV held off its cell's centre under a plate, or
      // against a wall in its own cell, has readings that count for nothing);
      // up or down: a mark only, as the cells beside may be an opening
      // (docs/algorithm.md §12, "Search")
      const std::uint32_t step = next > own ? next - own : own - next;
      if (step == 1u || step == m.n[0]) {
        MarkSeen(m, next, 0);
      } else {
        Mark(m, next);
      }
    }
    m.search = kSearchIdle;  // no free way down the field: search again
  }

  if (m.search != kSearchRunning) {
    // a decision of its own: clearing the distances (and forgetting the marks)
    // costs as much as a budget of expansions
    if (m.search == kSearchForget) ForgetMarks(m);
    if (m.search == kSearchPresume) {
      // (not in the decision that laid the grid out: each is a decision's worth)
      if (m.decisions == 1) {
        *out = Hover(cls);
        return true;
      }
      // the axis WayBlocked found blocked (x first), from the engagement's readings: it has hovered since
      const int axis = Abs(goal.x - at.x) > params.step_m && Blocked(s, DirOf(0, goal.x > at.x)) ? 0 : 1;
      PresumeAhead(m, own, axis, goal[axis] > at[axis]);
    }
    // (an A* search whose queue overflowed is done again breadth-first)
    StartSearch(m, goal_cell, own, m.tier, m.search == kSearchWide);
    *out = Hover(cls);
    return true;
  }
  switch (RunSearch(m, kMapBudget)) {
    case SearchResult::kRunning: break;
    case SearchResult::kFound: m.search = kSearchReady; break;
    case SearchResult::kOverflow:
      if (!m.search_wide) {  // the A* queue is full: breadth-first, whose queue is a shell
        m.search = kSearchWide;
        break;
      }
      Disengage(state, link, kMapRest);
      return false;
    case SearchResult::kNoPath:
      if (m.tier < 3) {  // no way at this altitude: over or under here; then past plates; then anywhere
        m.tier = static_cast<std::uint8_t>(m.tier + 1);
        m.search = kSearchIdle;
        break;
      }
      ++m.failures;
      if (!m.proves || !may_prove) {
        m.n[0] = 0;  // proves nothing: the reactive rules fly on, a new grid next time
        Disengage(state, link, kMapRest);
        return false;
      }
      if (m.failures >= 2) {
        m.unreachable = true;  // twice, with the marks forgotten in between
        *out = Hover(Mode::kWait);
        return true;
      }
      m.search = kSearchForget;  // a mark may have been another UAV: map again
      m.tier = 0;
      break;
  }
  *out = Hover(cls);
  return true;
}

}  // namespace triflock::core::detail

namespace triflock::core {

std::uint32_t PlanMapMarks(const PlanMap& map, float (*centres)[3], std::uint32_t capacity) {
  if (!map.words || map.n[0] == 0 || map.ring_cap == 0) return 0;
  std::uint32_t held = 0;
  const std::uint32_t oldest = (map.ring_head + map.ring_cap - map.ring_count) % map.ring_cap;  // count <= cap
  for (std::uint32_t i = 0; i < map.ring_count; ++i) {
    const std::uint32_t k = map.words[map.ring_at + (oldest + i) % map.ring_cap];
    if (!detail::Marked(map, k)) continue;
    if (held < capacity) {
      const Vec3 c = detail::CentreOf(map, k);
      centres[held][0] = static_cast<float>(c.x);
      centres[held][1] = static_cast<float>(c.y);
      centres[held][2] = static_cast<float>(c.z);
    }
    ++held;
  }
  return held;
}

}  // namespace triflock::core
