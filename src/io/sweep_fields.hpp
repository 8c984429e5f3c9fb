// The fields of sweep.csv and compare.csv, and the order statistics of their summaries
// (docs/worlds.md, "Sweeps"; docs/compare.md). Internal to io.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace triflock::io::sweep_fields {

// an empty field for "not known"
inline std::string Opt(const std::optional<double>& v, const char* format = "{}") {
  return v ? fmt::format(fmt::runtime(format), *v) : std::string();
}
// times to the microsecond (a step count times dt prints with float noise otherwise)
inline std::optional<double> Micro(const std::optional<double>& v) {
  return v ? std::optional<double>(std::round(*v * 1e6) / 1e6) : std::nullopt;
}
template <typename T>
std::string OptInt(const std::optional<T>& v) {
  return v ? fmt::format("{}", *v) : std::string();
}

// nearest-rank percentile of sorted values (not empty)
inline double Percentile(const std::vector<double>& sorted, double p) {
  const auto n = sorted.size();
  auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n)));
  rank = std::clamp<std::size_t>(rank, 1, n);
  return sorted[rank - 1];
}

// median of sorted values (not empty): the mean of the middle two for an even count
inline double Median(const std::vector<double>& sorted) {
  const auto n = sorted.size();
  return n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

// median of any values; none for none
inline std::optional<double> MedianOf(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  return Median(values);
}

}  // namespace triflock::io::sweep_fields
