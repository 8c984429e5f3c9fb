// Scalars of scenario format 1 (docs/scenario-format.md, "Values").
#include "scalars.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

namespace triflock::scenario::detail {

namespace {

std::string Lower(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

// `text` (a leading '+' allowed) as a T by std::from_chars; `range` is the
// message when it does not fit, `expected` names the form otherwise.
template <class T>
T FromChars(const Document& doc, const Path& path, const YAML::Node& node, const std::string& text,
            const char* range, const char* expected) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  T value = 0;
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (error == std::errc::result_out_of_range) doc.FailNode(path, node, fmt::format("{} (got {})", range, text));
  if (error != std::errc() || stop != end) {
    doc.FailNode(path, node, fmt::format("expected {}, got {}", expected, Kind(node)));
  }
  return value;
}

}  // namespace

std::string PlainScalar(const Document& doc, const Path& path, const YAML::Node& node, const char* expected) {
  if (!node.IsScalar() || node.Tag() == "!") {
    doc.FailNode(path, node, fmt::format("expected {}, got {}", expected, Kind(node)));
  }
  if (node.Tag() != "?") doc.FailNode(path, node, fmt::format("YAML tags ({}) are not supported", node.Tag()));
  return node.Scalar();
}

std::string StringScalar(const Document& doc, const Path& path, const YAML::Node& node) {
  if (!node.IsScalar()) doc.FailNode(path, node, fmt::format("expected a string, got {}", Kind(node)));
  if (node.Tag() != "?" && node.Tag() != "!") {
    doc.FailNode(path, node, fmt::format("YAML tags ({}) are not supported", node.Tag()));
  }
  return node.Scalar();
}

double NumberScalar(const Document& doc, const Path& path, const YAML::Node& node) {
  const std::string text = PlainScalar(doc, path, node, "a number");
  const std::string lower = Lower(text);
  if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan") {
    doc.FailNode(path, node, fmt::format("must be a finite number (got {})", text));
  }
  const double value = FromChars<double>(doc, path, node, text, "number out of range", "a number");
  if (!std::isfinite(value)) doc.FailNode(path, node, fmt::format("must be a finite number (got {})", text));
  return value;
}

std::int64_t IntegerScalar(const Document& doc, const Path& path, const YAML::Node& node) {
  const std::string text = PlainScalar(doc, path, node, "an integer");
  return FromChars<std::int64_t>(doc, path, node, text, "integer out of range", "an integer");
}

std::uint64_t UnsignedScalar(const Document& doc, const Path& path, const YAML::Node& node) {
  const std::string text = PlainScalar(doc, path, node, "a non-negative integer");
  const std::size_t sign = !text.empty() && text[0] == '+' ? 1 : 0;
  if (text.size() > sign && text[sign] == '-') {
    doc.FailNode(path, node, fmt::format("must be a non-negative integer (got {})", text));
  }
  return FromChars<std::uint64_t>(doc, path, node, text, "integer out of range [0, 2^64)", "a non-negative integer");
}

bool BoolScalar(const Document& doc, const Path& path, const YAML::Node& node) {
  const std::string text = PlainScalar(doc, path, node, "true or false");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  doc.FailNode(path, node, fmt::format("expected true or false, got {}", Kind(node)));
}

}  // namespace triflock::scenario::detail
