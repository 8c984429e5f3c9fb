// Triangular formation geometry and the leader-follower tree of a swarm.
//
// A triangle is a leader L and followers F_left, F_right behind it at the
// inter-robot distance I_d (spacing) with half interior angle theta at L:
//   F = L + I_d * (-cos(theta), +-sin(theta), 0)        (team frame = world frame)
// Large swarms chain triangles into a triangular lattice: row r holds r + 1
// slots, slot (r, k) sits at (-r h, (r/2 - k) w) with h = I_d cos(theta),
// w = 2 I_d sin(theta). Every UAV but UAV 0 follows one leader adjacent to it
// in the row ahead; a leader has at most two followers. See docs/algorithm.md.
#pragma once

#include <cstdint>

#include "triflock/core/types.hpp"

namespace triflock::core {

enum class Side : std::uint8_t { kLeft = 0, kRight = 1 };

struct FormationLink {
  std::int32_t leader = -1;  // id of the leader, -1 for the team leader
  Side side = Side::kLeft;   // which slot of the leader's triangle
};

// Offset of a follower's slot from its leader, in metres.
Vec3d SlotOffset(Side side, double spacing_m, double half_angle_rad);  // (set-up, in double)

// Fills links[0..count) with the deterministic lattice tree (links[0] is the
// team leader with leader = -1). Ids run row by row, left (+y) to right; slot
// (r, 0) is the left follower of (r - 1, 0) and slot (r, k), k >= 1, the right
// follower of (r - 1, k - 1). Five UAVs give the paper's layout: 0 leads
// 1 (left) and 2 (right); 1 leads 3 (left) and 4 (right).
void LatticeFormation(std::int32_t count, FormationLink* links);

// Row of UAV `id` in the lattice layout (0 for the team leader).
std::int32_t LatticeRow(std::int32_t id);

// What is wrong with a formation, the first fault found: UAV 0 not the root,
// then for UAVs 1..count-1 in order a leader out of range, a UAV leading
// itself, a side of a leader taken twice, then a chain of leaders that goes
// round in a cycle instead of reaching UAV 0.
enum class FormationFault : std::uint8_t { kNone, kNoRoot, kLeaderOutOfRange, kSelfLead, kSideTaken, kCycle };
struct FormationCheck {
  FormationFault fault = FormationFault::kNone;
  std::int32_t uav = -1;    // the UAV whose link is at fault (kCycle: the first met twice on its walk)
  std::int32_t other = -1;  // its leader; kSideTaken: the earlier follower on that side
};

// Checks that links[0..count) is a tree rooted at UAV 0 (links[0].leader = -1)
// in which every leader has at most one follower per side. `scratch` holds
// `count` entries of caller-supplied workspace. O(count).
FormationCheck CheckFormationTree(std::int32_t count, const FormationLink* links, std::int32_t* scratch);
inline bool IsFormationTree(std::int32_t count, const FormationLink* links, std::int32_t* scratch) {
  return CheckFormationTree(count, links, scratch).fault == FormationFault::kNone;
}

// Position of every UAV's slot relative to UAV 0 (the team leader), following
// the tree: offsets[0] = {0,0,0}. Requires IsFormationTree; `scratch` holds
// `count` entries of workspace. O(count).
void SlotPositions(std::int32_t count, const FormationLink* links, double spacing_m,
                   double half_angle_rad, Vec3d* offsets, std::int32_t* scratch);

}  // namespace triflock::core
