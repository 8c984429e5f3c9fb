// The fast per-step number formatting writes exactly fmt's bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <fmt/format.h>

#include "io/number_format.hpp"

namespace triflock::io {
namespace {

std::string Fixed(double v, int decimals) {
  char buf[kMaxNumberChars + 400];
  return std::string(buf, WriteFixed(buf, v, decimals));
}

TEST(NumberFormat, FixedMatchesFmtOnTiesAndEdges) {
  const double values[] = {0.0, -0.0, 0.015625, 0.046875, 0.25, 0.35, 0.75, 2.675, -1e-9, 1e-300, 5e-324,
                           -5e-324, 1.0, -1.0, 0.5, 1.5, 2.5, 123456.789012345, -99999.999995, 0x1p40 - 1,
                           0x1p40, 1e300, std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(), std::nan("")};
  for (double v : values) {
    for (int d = 0; d <= 6; ++d) EXPECT_EQ(Fixed(v, d), fmt::format("{:.{}f}", v, d)) << v << " " << d;
  }
}

TEST(NumberFormat, FixedMatchesFmtOnRandomValues) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200000; ++k) {
    double v;
    switch (k % 4) {
      case 0: v = std::uniform_real_distribution<double>(-50.0, 50.0)(rng); break;
      case 1: v = static_cast<double>(rng() % 2000001) / 100000.0 - 10.0; break;  // near decimal ties
      case 2: v = static_cast<double>(static_cast<std::int64_t>(rng() % 4000001) - 2000000) / 64.0; break;  // exact ties
      default: {
        const std::uint64_t bits = rng();
        std::memcpy(&v, &bits, sizeof v);
        break;
      }
    }
    const int d = static_cast<int>(rng() % 7);
    ASSERT_EQ(Fixed(v, d), fmt::format("{:.{}f}", v, d)) << v << " " << d;
  }
}

TEST(NumberFormat, IntegersMatchFmt) {
  const std::int64_t values[] = {0, 1, -1, 9, 10, -10, 123456789, std::numeric_limits<std::int64_t>::max(),
                                 std::numeric_limits<std::int64_t>::min()};
  for (std::int64_t v : values) {
    char buf[kMaxNumberChars];
    EXPECT_EQ(std::string(buf, WriteInt(buf, v)), fmt::format("{}", v));
  }
}

}  // namespace
}  // namespace triflock::io
