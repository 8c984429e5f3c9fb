// Exact cone sensing and distances against boxes, arena faces and spheres.
//
// A sensor is a cone with its apex at the UAV centre, its axis along one of the
// six directions, full apex angle fov and length range. Its reading is the
// distance from the apex to the nearest obstacle point inside the cone.
#pragma once

#include "triflock/core/types.hpp"
#include "triflock/sim/config.hpp"

namespace triflock::sim {

// per-axis distance from `p` to the box's extent on that axis (0 inside it)
Vec3 BoxGaps(const Box& box, Vec3 p);

// Distance from the apex `p` to the nearest point of `box` inside the cone along
// `dir` (half-angle tangent `tan_half`), or a negative value if the cone (of
// unbounded length) does not meet the box. Exact for axis-aligned boxes.
double ConeToBox(const Box& box, Vec3 p, core::Dir dir, double tan_half);

// Same for the solid outside of the arena (its six faces).
double ConeToArena(const ArenaDef& arena, Vec3 p, core::Dir dir, double sin_half);

// Same for a sphere of radius `radius` centred at `c`.
double ConeToSphere(Vec3 c, double radius, Vec3 p, core::Dir dir, double cos_half, double sin_half);

// Distance from p to the box (0 inside) and to the nearest arena face (negative outside).
double DistanceToBox(const Box& box, Vec3 p);
double DistanceToArenaFaces(const ArenaDef& arena, Vec3 p);

bool Contains(const Box& box, Vec3 p);

}  // namespace triflock::sim
