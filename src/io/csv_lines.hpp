// Reading the run folder's csv files (trajectory.csv, timeseries.csv): lines,
// fields and numbers, with errors naming the file and line. Internal to io.
#pragma once

#include <charconv>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace triflock::io::csv {

// Non-empty lines of a csv file (a trailing CR dropped), counted from 1.
struct Lines {
  std::filesystem::path path;
  std::ifstream in;
  std::string line;
  std::size_t line_number = 0;

  explicit Lines(std::filesystem::path p) : path(std::move(p)), in(path) {
    if (!in) throw std::runtime_error(fmt::format("{}: cannot open (is this a triflock run folder?)", path.string()));
  }
  bool Next() {
    while (std::getline(in, line)) {
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void Error(std::string_view what) const {
    throw std::runtime_error(fmt::format("{}:{}: {}", path.string(), line_number, what));
  }
};

// The comma-separated fields of `line` (views into it).
inline void Split(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

// A field as a number (spaces around it allowed); nullopt when it is not one.
inline std::optional<double> ParseNumber(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace triflock::io::csv
