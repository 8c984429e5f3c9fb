// Exact cone sensing and distances against boxes, arena faces and spheres.
//
// A sensor is a cone with its apex at the UAV centre, its axis along one of the
// six directions, full apex angle fov and length range. Its reading is the
// distance from the apex to the nearest obstacle point inside the cone.
#pragma once

#include <algorithm>

#include "triflock/core/types.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::sim {

// per-axis distance from `p` to the box's extent on that axis (0 inside it)
inline Vec3 BoxGaps(const Box& box, Vec3 p) {
  Vec3 g;
  g.x = std::max({box.min.x - p.x, 0.0, p.x - box.max.x});
  g.y = std::max({box.min.y - p.y, 0.0, p.y - box.max.y});
  g.z = std::max({box.min.z - p.z, 0.0, p.z - box.max.z});
  return g;
}

// Distance from the apex `p` to the nearest point of `box` inside the cone along
// `dir` (half-angle tangent `tan_half`), or a negative value if the cone (of
// unbounded length) does not meet the box. Exact for axis-aligned boxes.
double ConeToBox(const Box& box, Vec3 p, core::Dir dir, double tan_half);

// Same for the solid outside of the arena (its six faces).
double ConeToArena(const ArenaDef& arena, Vec3 p, core::Dir dir, double sin_half);

// Same for a sphere of radius `radius` centred at `c`.
double ConeToSphere(Vec3 c, double radius, Vec3 p, core::Dir dir, double cos_half, double sin_half);

// All six sensors at once (index = Dir), for the simulator's hot loop. The
// values are bit-identical to the single-cone functions above.
// SenseArena sets best[d] to ConeToArena's reading for every direction;
// SenseBox lowers best[d] to ConeToBox's reading where the box is seen, but
// only where that reading can be within `range` (the others are skipped).
void SenseArena(const ArenaDef& arena, Vec3 p, double sin_half, double best[core::kDirCount]);
void SenseBox(const Box& box, Vec3 p, double tan_half, double range, double best[core::kDirCount]);
// Lowers best[d] to ConeToSphere's reading of the sphere where it is seen; a
// direction the sphere is clearly behind or beside (by a margin far above
// rounding) is not computed, since ConeToSphere finds nothing there.
void SenseSphere(Vec3 c, double radius, Vec3 p, double cos_half, double sin_half, double best[core::kDirCount]);

// Squared distance from p to the box (0 inside).
inline double DistanceSquaredToBox(const Box& box, Vec3 p) {
  const Vec3 g = BoxGaps(box, p);
  return g.x * g.x + g.y * g.y + g.z * g.z;
}
// Distance from p to the box (0 inside) and to the nearest arena face (negative outside).
double DistanceToBox(const Box& box, Vec3 p);
inline double DistanceToArenaFaces(const ArenaDef& arena, Vec3 p) {
  return std::min({1e300, p.x - arena.min.x, arena.max.x - p.x, p.y - arena.min.y, arena.max.y - p.y,
                   p.z - arena.min.z, arena.max.z - p.z});
}

bool Contains(const Box& box, Vec3 p);

}  // namespace triflock::sim
