// Basic freestanding types of the controller core: vectors, the six axis
// directions and the named capacities. No heap, no exceptions, no I/O.
#pragma once

#include <cstdint>

#include "triflock/core/assert.hpp"

namespace triflock::core {

// every length is in metres, every time in seconds.
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  constexpr double& operator[](int axis) { return axis == 0 ? x : (axis == 1 ? y : z); }
  constexpr double operator[](int axis) const { return axis == 0 ? x : (axis == 1 ? y : z); }
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// The six sensor / move directions, in the fixed tie-break order of the planner.
enum class Dir : std::uint8_t { kFront = 0, kBack = 1, kLeft = 2, kRight = 3, kTop = 4, kBottom = 5 };
inline constexpr int kDirCount = 6;
// the directions' names (index = Dir), as the outputs write them
inline constexpr const char* kDirNames[kDirCount] = {"front", "back", "left", "right", "top", "bottom"};
constexpr const char* DirName(Dir d) {
  TRIFLOCK_ASSERT(static_cast<int>(d) < kDirCount);
  return kDirNames[static_cast<int>(d)];
}

constexpr int AxisOf(Dir d) { return static_cast<int>(d) / 2; }             // 0 x, 1 y, 2 z
constexpr double SignOf(Dir d) { return (static_cast<int>(d) % 2) == 0 ? 1.0 : -1.0; }
constexpr Dir Opposite(Dir d) { return static_cast<Dir>(static_cast<int>(d) ^ 1); }
constexpr Dir DirOf(int axis, bool positive) { return static_cast<Dir>(axis * 2 + (positive ? 0 : 1)); }
constexpr Vec3 UnitOf(Dir d) {
  Vec3 v;
  v[AxisOf(d)] = SignOf(d);
  return v;
}

constexpr double Abs(double v) { return v < 0.0 ? -v : v; }
constexpr double Min(double a, double b) { return a < b ? a : b; }
constexpr double Max(double a, double b) { return a > b ? a : b; }

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace triflock::core
