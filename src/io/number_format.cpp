#include "number_format.hpp"

#include <cmath>
#include <cstring>

#include <fmt/format.h>

namespace triflock::io {

namespace {

__extension__ typedef unsigned __int128 Uint128;  // GCC and Clang

constexpr std::uint64_t kPow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000};

// "00" .. "99"
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// writes the digits of v, zero-padded to `width`, and returns the end
char* WriteDigits(char* out, std::uint64_t v, int width) {
  char buf[24];
  char* p = buf + sizeof buf;
  while (v >= 100) {
    p -= 2;
    std::memcpy(p, kPairs + 2 * (v % 100), 2);
    v /= 100;
  }
  if (v >= 10) {
    p -= 2;
    std::memcpy(p, kPairs + 2 * v, 2);
  } else {
    *--p = static_cast<char>('0' + v);
  }
  while (buf + sizeof buf - p < width) *--p = '0';
  const auto n = static_cast<std::size_t>(buf + sizeof buf - p);
  std::memcpy(out, p, n);
  return out + n;
}

// round(value * 10^decimals) exactly, half to even, for |value| < 2^40
template <int kDecimals>
std::uint64_t ScaledExact(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  // value = mantissa * 2^-shift exactly (shift > 0 below 2^40)
  const std::uint64_t mantissa = biased == 0 ? fraction : (fraction | (std::uint64_t{1} << 52));
  const int shift = biased == 0 ? 1074 : 1075 - biased;
  // value * 10^decimals, rounded half to even; below 2^73 before the shift
  const Uint128 scaled = static_cast<Uint128>(mantissa) * kPow10[kDecimals];
  std::uint64_t q = 0;
  if (shift < 127) {
    Uint128 whole = scaled >> shift;
    const Uint128 rest = scaled - (whole << shift);
    const Uint128 half = static_cast<Uint128>(1) << (shift - 1);
    if (rest > half || (rest == half && (whole & 1) != 0)) ++whole;
    q = static_cast<std::uint64_t>(whole);
  }
  return q;
}

template <int kDecimals>
char* WriteFixedDecimals(char* out, double value) {
  // the product in double is within half an ulp (scaled * 2^-53) of the exact
  // one, and the fraction below is exact: farther than that from a tie, its
  // rounding is the exact rounding; near a tie, do it exactly
  const bool negative = std::signbit(value);
  const double magnitude = std::fabs(value);
  const double scaled = magnitude * static_cast<double>(kPow10[kDecimals]);
  const double floor = std::floor(scaled);
  const double fraction = scaled - floor;
  std::uint64_t q;
  if (std::fabs(fraction - 0.5) > scaled * 0x1p-52) {
    q = static_cast<std::uint64_t>(floor) + (fraction > 0.5 ? 1 : 0);
  } else {
    q = ScaledExact<kDecimals>(magnitude);
  }
  if (negative) *out++ = '-';
  constexpr std::uint64_t kUnit = kPow10[kDecimals];
  const std::uint64_t whole = q / kUnit;
  if (whole < 10) {
    *out++ = static_cast<char>('0' + whole);
  } else if (whole < 100) {
    std::memcpy(out, kPairs + 2 * whole, 2);
    out += 2;
  } else {
    out = WriteDigits(out, whole, 1);
  }
  if constexpr (kDecimals > 0) {
    *out++ = '.';
    std::uint64_t part = q % kUnit;
    char* end = out + kDecimals;
    char* p = end;
    for (int k = 0; k < kDecimals / 2; ++k) {
      p -= 2;
      std::memcpy(p, kPairs + 2 * (part % 100), 2);
      part /= 100;
    }
    if constexpr (kDecimals % 2 == 1) *--p = static_cast<char>('0' + part);
    out = end;
  }
  return out;
}

}  // namespace

char* WriteInt(char* out, std::int64_t value) {
  if (value >= 0 && value < 100) {
    if (value < 10) {
      *out++ = static_cast<char>('0' + value);
      return out;
    }
    std::memcpy(out, kPairs + 2 * value, 2);
    return out + 2;
  }
  if (value < 0) {
    *out++ = '-';
    return WriteDigits(out, static_cast<std::uint64_t>(-(value + 1)) + 1, 1);
  }
  return WriteDigits(out, static_cast<std::uint64_t>(value), 1);
}

char* WriteFixed(char* out, double value, int decimals) {
  if (!(std::fabs(value) < 0x1p40)) return fmt::format_to(out, "{:.{}f}", value, decimals);
  switch (decimals) {
    case 0: return WriteFixedDecimals<0>(out, value);
    case 1: return WriteFixedDecimals<1>(out, value);
    case 2: return WriteFixedDecimals<2>(out, value);
    case 3: return WriteFixedDecimals<3>(out, value);
    case 4: return WriteFixedDecimals<4>(out, value);
    case 5: return WriteFixedDecimals<5>(out, value);
    case 6: return WriteFixedDecimals<6>(out, value);
    default: return fmt::format_to(out, "{:.{}f}", value, decimals);
  }
}

}  // namespace triflock::io
