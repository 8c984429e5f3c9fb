// The project's random-number pieces, one copy each: SplitMix64, the map of
// 64 random bits to [0, 1), and the simulator's counter-based draws for its
// faults (sensor dropout and noise, radio loss), which depend only on their
// seed and ids, never on the order in which threads reach them. All are exact
// integer and power-of-two arithmetic: the same numbers on every platform.
#pragma once

#include <cstdint>

namespace triflock::sim {

// SplitMix64 (Steele, Lea, Flood 2014): the output for the state x before the
// step, i.e. the mix of x + 0x9e3779b97f4a7c15. A generator with state s draws
// SplitMix64(s) and steps s += 0x9e3779b97f4a7c15.
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Maps 64 random bits (a raw generator output) to [0, 1): (bits >> 11) * 2^-53.
constexpr double UnitFromBits(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// Uniform in [0, 1) from a seed and three ids: the same inputs give the same
// number on every thread and platform.
constexpr double UniformFromIds(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t h = SplitMix64(seed);
  h = SplitMix64(h ^ a);
  h = SplitMix64(h ^ (b * 0x9E3779B97F4A7C15ULL));
  h = SplitMix64(h ^ (c * 0xD1B54A32D192ED03ULL));
  return UnitFromBits(h);
}

}  // namespace triflock::sim
