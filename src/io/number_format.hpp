// Fast exact number formatting for the per-step output files: the same bytes
// as fmt's "{}" (integers) and "{:.Nf}" (doubles), several times faster,
// written straight into a caller's buffer.
#pragma once

#include <cstdint>

namespace triflock::io {

// Longest output of WriteFixed / WriteInt, in bytes.
inline constexpr int kMaxNumberChars = 32;

// Writes `value` with `decimals` (0..6) digits after the point, rounded half
// to even on its exact binary value (fmt and printf do the same), and returns
// the end. Values beyond 2^40 in magnitude, infinities and NaN go through fmt.
char* WriteFixed(char* out, double value, int decimals);

// Writes a decimal integer; returns the end.
char* WriteInt(char* out, std::int64_t value);

}  // namespace triflock::io
