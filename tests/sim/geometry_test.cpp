// Exact cone sensing (docs/algorithm.md §2): a sensor sees the nearest obstacle
// point inside its cone of full apex angle fov (45 degrees: half angle 22.5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "triflock/sim/geometry.hpp"

namespace triflock::sim {
namespace {

using core::Dir;

constexpr double kDeg = core::kPiD / 180.0;
const double kHalf = 22.5 * kDeg;
const double kTan = std::tan(kHalf);
const double kSin = std::sin(kHalf);
const double kCos = std::cos(kHalf);

// Unit vectors of a sensor frame: the axis and one direction across it.
struct Frame {
  Vec3 axis;
  Vec3 across;
};

Frame FrameOf(Dir d, int across_axis) {
  Frame f;
  f.axis = core::ToWorld(core::UnitOf(d));
  f.across[across_axis] = 1.0;
  return f;
}

// A thin pillar (square cross-section `size`, long along the third axis) whose
// nearest corner is at distance `d` from the sensor, `angle` off its axis
// toward `across`. The pillar extends away from the sensor.
Box Pillar(Vec3 sensor, const Frame& f, double d, double angle, double size) {
  const Vec3 corner = sensor + (d * std::cos(angle)) * f.axis + (d * std::sin(angle)) * f.across;
  Box b;
  for (int a = 0; a < 3; ++a) {
    const bool along = f.axis[a] != 0.0;
    const bool side = f.across[a] != 0.0;
    if (along || side) {
      const double sign = along ? f.axis[a] : f.across[a];
      const double far = corner[a] + sign * size;
      b.min[a] = std::min(corner[a], far);
      b.max[a] = std::max(corner[a], far);
    } else {
      b.min[a] = sensor[a] - 2.0;  // the long axis
      b.max[a] = sensor[a] + 2.0;
    }
  }
  return b;
}

struct SensorCase {
  Dir dir;
  int across_axis;
  const char* name;
};

const SensorCase kSensors[] = {
    {Dir::kFront, 1, "front toward +y"}, {Dir::kFront, 2, "front toward +z"}, {Dir::kLeft, 0, "left toward +x"},
    {Dir::kLeft, 2, "left toward +z"},   {Dir::kTop, 0, "top toward +x"},     {Dir::kTop, 1, "top toward +y"},
    {Dir::kBack, 1, "back toward +y"},   {Dir::kRight, 0, "right toward +x"}, {Dir::kBottom, 1, "bottom toward +y"},
};

TEST(ConeToBox, PillarCornerTwentyDegreesOffIsSeenTwentyFiveIsNot) {
  const Vec3 sensor{1.0, -0.5, 1.2};
  for (const SensorCase& c : kSensors) {
    for (double d : {0.1, 0.25, 0.4, 0.49}) {
      const Frame f = FrameOf(c.dir, c.across_axis);
      const double size = 0.05 * d;  // thin
      const double seen = ConeToBox(Pillar(sensor, f, d, 20 * kDeg, size), sensor, c.dir, kTan);
      EXPECT_NEAR(seen, d, 1e-12) << c.name << " at " << d << ": the corner itself is the nearest point";
      const double missed = ConeToBox(Pillar(sensor, f, d, 25 * kDeg, size), sensor, c.dir, kTan);
      EXPECT_LT(missed, 0.0) << c.name << " at " << d;
      // the other side of the axis too
      const Frame g{f.axis, -1.0 * f.across};
      EXPECT_NEAR(ConeToBox(Pillar(sensor, g, d, 20 * kDeg, size), sensor, c.dir, kTan), d, 1e-12) << c.name;
      EXPECT_LT(ConeToBox(Pillar(sensor, g, d, 25 * kDeg, size), sensor, c.dir, kTan), 0.0) << c.name;
    }
  }
}

TEST(ConeToBox, EdgeOfTheConeIsTheHalfAngle) {
  const Vec3 sensor{0, 0, 0};
  const Frame f = FrameOf(Dir::kFront, 1);
  EXPECT_GT(ConeToBox(Pillar(sensor, f, 0.3, 22.4 * kDeg, 0.001), sensor, Dir::kFront, kTan), 0.0);
  EXPECT_LT(ConeToBox(Pillar(sensor, f, 0.3, 22.6 * kDeg, 0.001), sensor, Dir::kFront, kTan), 0.0);
}

TEST(ConeToBox, BoxBehindTheSensorIsNotSeen) {
  const Vec3 p{0, 0, 1};
  const Box behind{{-0.5, -0.2, 0.8}, {-0.2, 0.2, 1.2}};
  EXPECT_LT(ConeToBox(behind, p, Dir::kFront, kTan), 0.0);
  EXPECT_NEAR(ConeToBox(behind, p, Dir::kBack, kTan), 0.2, 1e-12);
  const Box below{{-0.2, -0.2, 0.3}, {0.2, 0.2, 0.6}};
  EXPECT_LT(ConeToBox(below, p, Dir::kTop, kTan), 0.0);
  EXPECT_NEAR(ConeToBox(below, p, Dir::kBottom, kTan), 0.4, 1e-12);
}

TEST(ConeToBox, WallFacingTheSensorReadsItsDistance) {
  const Vec3 p{0, 0, 1};
  // narrow enough that the side cones (which reach y >= 0.3 / tan 22.5) miss it
  const Box wall{{0.3, -0.5, 0.5}, {0.4, 0.5, 1.5}};
  EXPECT_NEAR(ConeToBox(wall, p, Dir::kFront, kTan), 0.3, 1e-12);
  EXPECT_LT(ConeToBox(wall, p, Dir::kBack, kTan), 0.0);
  EXPECT_LT(ConeToBox(wall, p, Dir::kLeft, kTan), 0.0);
  // the sensor inside a box reads zero
  EXPECT_EQ(ConeToBox(Box{{-1, -1, 0}, {1, 1, 2}}, p, Dir::kFront, kTan), 0.0);
}

TEST(ConeToBox, OffsetBoxReadsTheNearestPointOnTheConesEdge) {
  // a wall beside the axis, parallel to it: met where the cone's edge reaches it
  const Vec3 p{0, 0, 1};
  const Box side_wall{{-2, 0.1, 0}, {2, 0.2, 2}};
  EXPECT_NEAR(ConeToBox(side_wall, p, Dir::kFront, kTan), 0.1 / kSin, 1e-12);
}

// Brute force: the nearest sample point of the box inside the cone.
double SampledConeDistance(const Box& b, Vec3 p, Dir dir, int n) {
  const int k = core::AxisOf(dir);
  double best = -1.0;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      for (int l = 0; l <= n; ++l) {
        const Vec3 q{b.min.x + (b.max.x - b.min.x) * i / n, b.min.y + (b.max.y - b.min.y) * j / n,
                     b.min.z + (b.max.z - b.min.z) * l / n};
        const Vec3 r = q - p;
        const double along = r[k] * core::SignOf(dir);
        const double u = r[(k + 1) % 3];
        const double v = r[(k + 2) % 3];
        if (along < 0.0 || std::sqrt(u * u + v * v) > along * kTan) continue;
        const double dist = std::sqrt(core::Dot(r, r));
        if (best < 0.0 || dist < best) best = dist;
      }
    }
  }
  return best;
}

TEST(ConeToBox, ReadingIsTheExactNearestPointInsideTheCone) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-0.6, 0.6);
  std::uniform_real_distribution<double> size(0.02, 0.3);
  const Vec3 p{0, 0, 0};
  int seen = 0;
  int missed = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Vec3 c{pos(rng), pos(rng), pos(rng)};
    const Vec3 h{size(rng), size(rng), size(rng)};
    const Box b{c - h, c + h};
    if (Contains(b, p)) continue;
    const Dir dir = static_cast<Dir>(trial % core::kDirCount);
    constexpr int kN = 40;
    const double exact = ConeToBox(b, p, dir, kTan);
    const double sampled = SampledConeDistance(b, p, dir, kN);
    if (sampled >= 0.0) {
      ++seen;
      ASSERT_GE(exact, 0.0) << "trial " << trial << ": a sampled point of the box is inside the cone";
      // no sample is nearer than the exact value
      EXPECT_LE(exact, sampled + 1e-12) << "trial " << trial;
      // and the exact point is within one grid cell of a sample
      const double cell = std::sqrt(core::Dot(2.0 * h, 2.0 * h)) / kN;
      EXPECT_GE(exact, sampled - cell - 1e-12) << "trial " << trial;
    } else if (exact < 0.0) {
      ++missed;
    }
  }
  EXPECT_GT(seen, 50);
  EXPECT_GT(missed, 20);
}

TEST(ConeToArena, FaceAheadReadsItsDistance) {
  const ArenaDef arena{{-1, -4, 0}, {14, 4, 3}};
  EXPECT_NEAR(ConeToArena(arena, {13.7, 0, 1.5}, Dir::kFront, kSin), 0.3, 1e-12);
  EXPECT_NEAR(ConeToArena(arena, {-0.6, 0, 1.5}, Dir::kBack, kSin), 0.4, 1e-12);
  EXPECT_NEAR(ConeToArena(arena, {5, 0, 2.75}, Dir::kTop, kSin), 0.25, 1e-12);
  EXPECT_NEAR(ConeToArena(arena, {5, 0, 0.2}, Dir::kBottom, kSin), 0.2, 1e-12);
  EXPECT_NEAR(ConeToArena(arena, {5, 3.9, 1.5}, Dir::kLeft, kSin), 0.1, 1e-12);
  EXPECT_NEAR(ConeToArena(arena, {5, -3.65, 1.5}, Dir::kRight, kSin), 0.35, 1e-12);
}

TEST(ConeToArena, FaceBesideIsMetAtTheConesEdge) {
  const ArenaDef arena{{-1, -4, 0}, {14, 4, 3}};
  // 0.1 m from the left face, far from every face ahead
  for (double gap : {0.05, 0.1, 0.18}) {
    EXPECT_NEAR(ConeToArena(arena, {5, 4 - gap, 1.5}, Dir::kFront, kSin), gap / kSin, 1e-12) << gap;
    EXPECT_NEAR(ConeToArena(arena, {5, 4 - gap, 1.5}, Dir::kBack, kSin), gap / kSin, 1e-12) << gap;
    EXPECT_NEAR(ConeToArena(arena, {5, 0, gap}, Dir::kLeft, kSin), gap / kSin, 1e-12) << "floor beside " << gap;
    EXPECT_NEAR(ConeToArena(arena, {5, 0, 3 - gap}, Dir::kFront, kSin), gap / kSin, 1e-12) << "ceiling " << gap;
  }
  // a face beside that is farther than the range / sin is not what is read
  EXPECT_NEAR(ConeToArena(arena, {13.8, 3.5, 1.5}, Dir::kFront, kSin), 0.2, 1e-12);
  // in the middle of the arena: every reading is far beyond any sensor range
  for (int d = 0; d < core::kDirCount; ++d) {
    EXPECT_GT(ConeToArena(arena, {5, 0, 1.5}, static_cast<Dir>(d), kSin), 1.0);
  }
}

TEST(ConeToSphere, SphereOnTheAxisReadsDistanceMinusRadius) {
  const Vec3 p{1, 1, 1};
  for (const SensorCase& c : kSensors) {
    const Vec3 axis = core::ToWorld(core::UnitOf(c.dir));
    for (double dist : {0.2, 0.35, 0.6}) {
      EXPECT_NEAR(ConeToSphere(p + dist * axis, 0.1, p, c.dir, kCos, kSin), dist - 0.1, 1e-12) << c.name;
      EXPECT_LT(ConeToSphere(p - dist * axis, 0.1, p, c.dir, kCos, kSin), 0.0) << c.name << ": behind";
    }
  }
}

TEST(ConeToSphere, SphereOutsideTheConeIsNotSeen) {
  const Vec3 p{0, 0, 0};
  // 60 degrees off the front axis, small enough not to reach the cone
  const Vec3 c{0.4 * std::cos(60 * kDeg), 0.4 * std::sin(60 * kDeg), 0};
  EXPECT_LT(ConeToSphere(c, 0.1, p, Dir::kFront, kCos, kSin), 0.0);
  // abeam
  EXPECT_LT(ConeToSphere({0, 0.4, 0}, 0.1, p, Dir::kFront, kCos, kSin), 0.0);
  // the sensor inside the sphere reads zero
  EXPECT_EQ(ConeToSphere({0.05, 0, 0}, 0.1, p, Dir::kFront, kCos, kSin), 0.0);
}

TEST(ConeToSphere, SpherePartlyInsideTheConeReadsItsNearestPointInside) {
  // centre 30 degrees off the axis: the nearest point of the sphere is outside
  // the cone; the reading is where the cone's edge ray enters the sphere
  const Vec3 p{0, 0, 0};
  const double dist = 0.4;
  const double r = 0.1;
  const Vec3 c{dist * std::cos(30 * kDeg), dist * std::sin(30 * kDeg), 0};
  const double off = 7.5 * kDeg;  // angle between the edge ray and the centre
  const double expected = dist * std::cos(off) - std::sqrt(r * r - dist * dist * std::sin(off) * std::sin(off));
  EXPECT_NEAR(ConeToSphere(c, r, p, Dir::kFront, kCos, kSin), expected, 1e-12);
  // brute force over the sphere's surface inside the cone
  double best = 1e9;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j < 2 * n; ++j) {
      const double th = core::kPiD * i / n;
      const double ph = core::kPiD * j / n;
      const Vec3 q = c + r * Vec3{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
      if (q.x <= 0.0 || std::sqrt(q.y * q.y + q.z * q.z) > q.x * kTan) continue;
      best = std::min(best, std::sqrt(core::Dot(q, q)));
    }
  }
  EXPECT_NEAR(ConeToSphere(c, r, p, Dir::kFront, kCos, kSin), best, 2e-3);
}

TEST(Distances, BoxAndArenaFaces) {
  const Box b{{1, 1, 1}, {2, 2, 2}};
  EXPECT_NEAR(DistanceToBox(b, {0, 1.5, 1.5}), 1.0, 1e-12);
  EXPECT_NEAR(DistanceToBox(b, {0, 0, 1.5}), std::sqrt(2.0), 1e-12);
  EXPECT_EQ(DistanceToBox(b, {1.5, 1.5, 1.5}), 0.0);
  EXPECT_TRUE(Contains(b, {1, 2, 1.5}));
  EXPECT_FALSE(Contains(b, {0.99, 1.5, 1.5}));
  const ArenaDef arena{{0, 0, 0}, {10, 4, 3}};
  EXPECT_NEAR(DistanceToArenaFaces(arena, {5, 2, 0.3}), 0.3, 1e-12);
  EXPECT_LT(DistanceToArenaFaces(arena, {11, 2, 1}), 0.0);
}

}  // namespace
}  // namespace triflock::sim
