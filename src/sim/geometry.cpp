#include "triflock/sim/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace triflock::sim {

using core::AxisOf;
using core::Dir;
using core::SignOf;

double ConeToBox(const Box& box, Vec3 p, Dir dir, double tan_half) {
  const int k = AxisOf(dir);
  const int u = (k + 1) % 3;
  const int v = (k + 2) % 3;
  // the box's extent along the cone axis, in the sensor frame
  double lo;
  double hi;
  if (SignOf(dir) > 0) {
    lo = box.min[k] - p[k];
    hi = box.max[k] - p[k];
  } else {
    lo = p[k] - box.max[k];
    hi = p[k] - box.min[k];
  }
  if (hi < 0.0) return -1.0;
  // nearest point of the box's cross-section to the axis
  const double gu = std::max({box.min[u] - p[u], 0.0, p[u] - box.max[u]});
  const double gv = std::max({box.min[v] - p[v], 0.0, p[v] - box.max[v]});
  const double rho = std::sqrt(gu * gu + gv * gv);
  // the nearest feasible point sits at the smallest axial distance where the
  // cone's cross-section reaches that point: x >= rho / tan(half angle)
  const double x = std::max({lo, 0.0, rho / tan_half});
  if (x > hi) return -1.0;
  return std::sqrt(x * x + rho * rho);
}

double ConeToArena(const ArenaDef& arena, Vec3 p, Dir dir, double sin_half) {
  const int k = AxisOf(dir);
  double best = -1.0;
  // the face straight ahead
  const double ahead = SignOf(dir) > 0 ? arena.max[k] - p[k] : p[k] - arena.min[k];
  best = ahead < 0.0 ? 0.0 : ahead;
  // the four faces beside the axis: met at the cone's edge, distance gap / sin
  for (int a = 0; a < 3; ++a) {
    if (a == k) continue;
    const double gap = std::min(p[a] - arena.min[a], arena.max[a] - p[a]);
    const double d = gap <= 0.0 ? 0.0 : gap / sin_half;
    if (d < best) best = d;
  }
  return best;
}

double ConeToSphere(Vec3 c, double radius, Vec3 p, Dir dir, double cos_half, double sin_half) {
  const int k = AxisOf(dir);
  const Vec3 rel = c - p;
  const double along = rel[k] * SignOf(dir);
  const double u = rel[(k + 1) % 3];
  const double v = rel[(k + 2) % 3];
  const double lateral = std::sqrt(u * u + v * v);
  const double dist2 = along * along + lateral * lateral;
  const double r2 = radius * radius;
  if (dist2 <= r2) return 0.0;
  const double dist = std::sqrt(dist2);
  // the sphere's nearest point lies along the centre direction; inside the cone?
  if (along > 0.0 && lateral <= along * (sin_half / cos_half)) return dist - radius;
  // otherwise the nearest point is on the cone's boundary ray toward the centre
  const double proj = along * cos_half + lateral * sin_half;
  if (proj <= 0.0) return -1.0;
  const double disc = proj * proj - (dist2 - r2);
  if (disc < 0.0) return -1.0;
  const double s = proj - std::sqrt(disc);
  return s < 0.0 ? 0.0 : s;
}

void SenseArena(const ArenaDef& arena, Vec3 p, double sin_half, double best[core::kDirCount]) {
  // the same arithmetic as ConeToArena, with each face's gap computed once
  double side[3];
  for (int a = 0; a < 3; ++a) {
    const double gap = std::min(p[a] - arena.min[a], arena.max[a] - p[a]);
    side[a] = gap <= 0.0 ? 0.0 : gap / sin_half;
  }
  for (int k = 0; k < 3; ++k) {
    const double beside = std::min(side[(k + 1) % 3], side[(k + 2) % 3]);
    const double ahead_pos = arena.max[k] - p[k];
    const double ahead_neg = p[k] - arena.min[k];
    best[2 * k] = std::min(ahead_pos < 0.0 ? 0.0 : ahead_pos, beside);
    best[2 * k + 1] = std::min(ahead_neg < 0.0 ? 0.0 : ahead_neg, beside);
  }
}

void SenseBox(const Box& box, Vec3 p, double tan_half, double range, double best[core::kDirCount]) {
  double g[3];
  for (int a = 0; a < 3; ++a) g[a] = std::max({box.min[a] - p[a], 0.0, p[a] - box.max[a]});
  // no point of the box within range: every reading of it would exceed the
  // range (the margin covers rounding in the readings)
  if (g[0] * g[0] + g[1] * g[1] + g[2] * g[2] > range * range * (1.0 + 1e-9)) return;
  for (int k = 0; k < 3; ++k) {
    const double gu = g[(k + 1) % 3];
    const double gv = g[(k + 2) % 3];
    const double rho = std::sqrt(gu * gu + gv * gv);
    const double edge = rho / tan_half;
    // the +k cone, then the -k cone; a reading is at least the axial distance
    // to the box, so a box starting beyond the range along the axis is skipped
    const double lo_pos = box.min[k] - p[k];
    const double hi_pos = box.max[k] - p[k];
    if (hi_pos >= 0.0 && lo_pos <= range) {
      const double x = std::max({lo_pos, 0.0, edge});
      if (x <= hi_pos) {
        const double r = std::sqrt(x * x + rho * rho);
        if (r < best[2 * k]) best[2 * k] = r;
      }
    }
    const double lo_neg = p[k] - box.max[k];
    const double hi_neg = p[k] - box.min[k];
    if (hi_neg >= 0.0 && lo_neg <= range) {
      const double x = std::max({lo_neg, 0.0, edge});
      if (x <= hi_neg) {
        const double r = std::sqrt(x * x + rho * rho);
        if (r < best[2 * k + 1]) best[2 * k + 1] = r;
      }
    }
  }
}

void SenseSphere(Vec3 c, double radius, Vec3 p, double cos_half, double sin_half, double best[core::kDirCount]) {
  const Vec3 rel = c - p;
  const double margin = radius * (1.0 + 1e-6) + 1e-12;
  const double dist2 = rel.x * rel.x + rel.y * rel.y + rel.z * rel.z;
  const bool inside = dist2 <= radius * radius * (1.0 + 1e-6);  // every cone reads 0 (or nearly): compute all
  for (int k = 0; k < 3; ++k) {
    const double u = rel[(k + 1) % 3];
    const double v = rel[(k + 2) % 3];
    const double lateral = std::sqrt(u * u + v * v);
    for (int sign = 0; sign < 2; ++sign) {
      const double along = sign == 0 ? rel[k] : -rel[k];
      if (!inside) {
        // wholly behind the sensor: every point of the sphere is at an axial
        // distance below 0, where the cone has none
        if (along < -margin) continue;
        // wholly beside the cone: the centre is farther than the radius from
        // the cone's surface (distance lateral cos - along sin to it)
        if (lateral * cos_half - along * sin_half > margin) continue;
      }
      const Dir d = static_cast<Dir>(2 * k + sign);
      const double r = ConeToSphere(c, radius, p, d, cos_half, sin_half);
      if (r >= 0.0 && r < best[2 * k + sign]) best[2 * k + sign] = r;
    }
  }
}

double DistanceToBox(const Box& box, Vec3 p) {
  return std::sqrt(DistanceSquaredToBox(box, p));
}

bool Contains(const Box& box, Vec3 p) {
  for (int a = 0; a < 3; ++a) {
    if (p[a] < box.min[a] || p[a] > box.max[a]) return false;
  }
  return true;
}

}  // namespace triflock::sim
