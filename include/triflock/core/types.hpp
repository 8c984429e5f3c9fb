// Basic freestanding types of the controller core: vectors, the six axis
// directions and the named capacities. No heap, no exceptions, no I/O.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

#include "triflock/core/assert.hpp"

namespace triflock::core {

// The core computes in single precision (docs/onboard.md): a Cortex-M4F's FPU
// does float, and double only in software. The simulator's world is double; it
// converts at the sensor and command boundary.
using Real = float;

// every length is in metres, every time in seconds. The core's vectors are
// Vec3 (Real); the simulator's world is Vec3d (double).
template <class T>
struct BasicVec3 {
  T x = 0;
  T y = 0;
  T z = 0;

  // An axis chosen at run time. Built for size (-Os) it is an offset: the
  // ternary's compares and branches at every use are 440 bytes of the core's
  // flash; at -O2 the ternary's conditional selects are faster than storing a
  // vector to index it (docs/firmware.md, "Sizes"). The same value either way.
  // (std::launder of the member at that offset: x, y, z are laid out as an
  // array, asserted below.)
  constexpr T& operator[](int axis) {
#if defined(__OPTIMIZE_SIZE__)
    if (!std::is_constant_evaluated()) {
      TRIFLOCK_ASSERT(axis >= 0 && axis < 3);
      return *std::launder(reinterpret_cast<T*>(reinterpret_cast<unsigned char*>(this) + axis * sizeof(T)));
    }
#endif
    return axis == 0 ? x : (axis == 1 ? y : z);
  }
  constexpr T operator[](int axis) const {
#if defined(__OPTIMIZE_SIZE__)
    if (!std::is_constant_evaluated()) {
      TRIFLOCK_ASSERT(axis >= 0 && axis < 3);
      return *std::launder(reinterpret_cast<const T*>(reinterpret_cast<const unsigned char*>(this) + axis * sizeof(T)));
    }
#endif
    return axis == 0 ? x : (axis == 1 ? y : z);
  }
};
static_assert(offsetof(BasicVec3<float>, y) == sizeof(float) && offsetof(BasicVec3<float>, z) == 2 * sizeof(float));
static_assert(offsetof(BasicVec3<double>, y) == sizeof(double) && offsetof(BasicVec3<double>, z) == 2 * sizeof(double));
using Vec3 = BasicVec3<Real>;
using Vec3d = BasicVec3<double>;

template <class T>
constexpr BasicVec3<T> operator+(BasicVec3<T> a, BasicVec3<T> b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
constexpr BasicVec3<T> operator-(BasicVec3<T> a, BasicVec3<T> b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
constexpr BasicVec3<T> operator*(T s, BasicVec3<T> a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
constexpr T Dot(BasicVec3<T> a, BasicVec3<T> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
constexpr bool operator==(BasicVec3<T> a, BasicVec3<T> b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
// the boundary between the simulator's world and the core: rounded to float, widened exactly
constexpr Vec3 ToCore(Vec3d v) { return {static_cast<Real>(v.x), static_cast<Real>(v.y), static_cast<Real>(v.z)}; }
constexpr Vec3d ToWorld(Vec3 v) { return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)}; }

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
constexpr Real SignOf(Dir d) { return (static_cast<int>(d) % 2) == 0 ? 1.0f : -1.0f; }
constexpr Dir Opposite(Dir d) { return static_cast<Dir>(static_cast<int>(d) ^ 1); }
constexpr Dir DirOf(int axis, bool positive) { return static_cast<Dir>(axis * 2 + (positive ? 0 : 1)); }
constexpr Vec3 UnitOf(Dir d) {
  Vec3 v;
  v[AxisOf(d)] = SignOf(d);
  return v;
}

// (the FPU's absolute value, one instruction: `v < 0 ? -v : v` keeps the sign
// of -0 and so compiles to a compare and a branch; no rule tells -0 from +0)
constexpr Real Abs(Real v) { return __builtin_fabsf(v); }
constexpr Real Min(Real a, Real b) { return a < b ? a : b; }
constexpr Real Max(Real a, Real b) { return a > b ? a : b; }

// (the decision path needs no pi: only the set-up and the simulator, in double)
inline constexpr double kPiD = 3.14159265358979323846;

}  // namespace triflock::core
