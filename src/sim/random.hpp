// Counter-based random numbers for the simulator's faults (sensor dropout and
// noise, radio loss): a draw depends only on its seed and ids, never on the
// order in which threads reach it.
#pragma once

#include <cstdint>

namespace triflock::sim {

inline std::uint64_t SplitMix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) from a seed and three ids: the same inputs give the same
// number on every thread and platform.
inline double UniformFromIds(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t h = SplitMix(seed);
  h = SplitMix(h ^ a);
  h = SplitMix(h ^ (b * 0x9E3779B97F4A7C15ULL));
  h = SplitMix(h ^ (c * 0xD1B54A32D192ED03ULL));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace triflock::sim
