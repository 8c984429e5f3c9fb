#include "triflock/core/formation.hpp"

#include <cmath>

namespace triflock::core {

Vec3d SlotOffset(Side side, double spacing_m, double half_angle_rad) {
  const double lateral = spacing_m * std::sin(half_angle_rad);
  return {-spacing_m * std::cos(half_angle_rad), side == Side::kLeft ? lateral : -lateral, 0.0};
}

std::int32_t LatticeRow(std::int32_t id) {
  std::int32_t row = 0;
  while ((row + 1) * (row + 2) / 2 <= id) ++row;
  return row;
}

void LatticeFormation(std::int32_t count, FormationLink* links) {
  if (count <= 0) return;
  links[0] = {-1, Side::kLeft};
  std::int32_t id = 1;
  for (std::int32_t row = 1; id < count; ++row) {
    const std::int32_t prev_start = (row - 1) * row / 2;  // id of (row - 1, 0)
    for (std::int32_t k = 0; k <= row && id < count; ++k, ++id) {
      links[id] = k == 0 ? FormationLink{prev_start, Side::kLeft}
                         : FormationLink{prev_start + k - 1, Side::kRight};
    }
  }
}

namespace {
// scratch bits for the tree check
constexpr std::int32_t kLeftUsed = 1;
constexpr std::int32_t kRightUsed = 2;
constexpr std::int32_t kOnPath = 4;
constexpr std::int32_t kRooted = 8;
}  // namespace

FormationCheck CheckFormationTree(std::int32_t count, const FormationLink* links, std::int32_t* scratch) {
  if (count <= 0 || links[0].leader != -1) return {FormationFault::kNoRoot, 0, -1};
  for (std::int32_t i = 0; i < count; ++i) scratch[i] = 0;
  // at most one follower per side of each leader
  for (std::int32_t i = 1; i < count; ++i) {
    const std::int32_t leader = links[i].leader;
    if (leader < 0 || leader >= count) return {FormationFault::kLeaderOutOfRange, i, leader};
    if (leader == i) return {FormationFault::kSelfLead, i, leader};
    const std::int32_t bit = links[i].side == Side::kLeft ? kLeftUsed : kRightUsed;
    if (scratch[leader] & bit) {
      std::int32_t taken = 1;  // the earlier follower on that side (only looked for on a fault)
      while (links[taken].leader != leader || links[taken].side != links[i].side) ++taken;
      return {FormationFault::kSideTaken, i, taken};
    }
    scratch[leader] |= bit;
  }
  // every chain of leaders reaches UAV 0: walk up marking the path, stop at a
  // node already known rooted; meeting the current path again is a cycle.
  scratch[0] |= kRooted;
  for (std::int32_t i = 1; i < count; ++i) {
    std::int32_t at = i;
    while (!(scratch[at] & kRooted)) {
      if (scratch[at] & kOnPath) return {FormationFault::kCycle, at, links[at].leader};
      scratch[at] |= kOnPath;
      at = links[at].leader;
    }
    for (at = i; !(scratch[at] & kRooted); at = links[at].leader) {
      scratch[at] = (scratch[at] & ~kOnPath) | kRooted;
    }
  }
  return {};
}

void SlotPositions(std::int32_t count, const FormationLink* links, double spacing_m,
                   double half_angle_rad, Vec3d* offsets, std::int32_t* scratch) {
  if (count <= 0) return;
  // scratch[i] = 1 once offsets[i] is known; unresolved ancestors are resolved
  // top-down by walking up, then back down the same chain one hop at a time.
  for (std::int32_t i = 0; i < count; ++i) scratch[i] = 0;
  offsets[0] = {0, 0, 0};
  scratch[0] = 1;
  for (std::int32_t i = 1; i < count; ++i) {
    while (!scratch[i]) {
      // find the highest unresolved ancestor on i's chain: its leader is resolved
      std::int32_t at = i;
      while (!scratch[links[at].leader]) at = links[at].leader;
      offsets[at] = offsets[links[at].leader] + SlotOffset(links[at].side, spacing_m, half_angle_rad);
      scratch[at] = 1;
    }
  }
}

}  // namespace triflock::core
