// The shared random pieces (triflock/sim/random.hpp) against published and
// hand-written reference values: a change here would move every forest,
// bench world and fault draw.
#include <gtest/gtest.h>

#include <cstdint>

#include "triflock/sim/random.hpp"

namespace triflock::sim {
namespace {

TEST(Random, SplitMix64MatchesTheReferenceGenerator) {
  static_assert(SplitMix64(0) == 0xe220a8397b1dcdafULL);  // the first output of a generator seeded 0
  // the generator's stream from seed 1234567 (state += 0x9e3779b97f4a7c15 per draw)
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL,
                                    4593380528125082431ULL, 16408922859458223821ULL};
  std::uint64_t state = 1234567;
  for (std::uint64_t want : expected) {
    EXPECT_EQ(SplitMix64(state), want);
    state += 0x9e3779b97f4a7c15ULL;
  }
}

TEST(Random, UnitFromBitsCoversZeroToOne) {
  static_assert(UnitFromBits(0) == 0.0);
  static_assert(UnitFromBits(1ull << 63) == 0.5);
  static_assert(UnitFromBits(~0ull) == 1.0 - 0x1.0p-53);  // below 1
  static_assert(UnitFromBits(0x7ff) == 0.0);              // the low 11 bits are dropped
  EXPECT_EQ(UnitFromBits(1ull << 11), 0x1.0p-53);
}

TEST(Random, UniformFromIdsIsTheChainOfMixes) {
  const std::uint64_t h = SplitMix64(SplitMix64(SplitMix64(SplitMix64(7) ^ 1) ^ (2 * 0x9E3779B97F4A7C15ULL)) ^
                                     (3 * 0xD1B54A32D192ED03ULL));
  EXPECT_EQ(UniformFromIds(7, 1, 2, 3), UnitFromBits(h));
  EXPECT_NE(UniformFromIds(7, 1, 2, 3), UniformFromIds(8, 1, 2, 3));
  EXPECT_GE(UniformFromIds(7, 1, 2, 3), 0.0);
  EXPECT_LT(UniformFromIds(7, 1, 2, 3), 1.0);
}

}  // namespace
}  // namespace triflock::sim
