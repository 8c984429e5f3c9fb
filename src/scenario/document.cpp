// Key paths, error locations and ScenarioError (docs/scenario-format.md, "Errors").
#include "document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario {

namespace {

std::string Compose(const std::string& file, int line, int column, const std::string& key, const std::string& message) {
  std::string text = file;
  if (line > 0) text += fmt::format(":{}:{}", line, column);
  text += ": ";
  if (!key.empty()) text += key + ": ";
  return text + message;
}

}  // namespace

ScenarioError::ScenarioError(std::string in_file, int in_line, int in_column, std::string in_key,
                             std::string in_message)
    : std::runtime_error(Compose(in_file, in_line, in_column, in_key, in_message)),
      file(std::move(in_file)),
      line(in_line),
      column(in_column),
      key(std::move(in_key)),
      message(std::move(in_message)) {}

namespace detail {

Path Child(const Path& path, std::string_view key) {
  Path child = path;
  child.emplace_back(key);
  return child;
}

Path Item(const Path& path, std::size_t index) {
  Path child = path;
  child.push_back(fmt::format("[{}]", index));
  return child;
}

bool IsIndex(const std::string& component) { return !component.empty() && component[0] == '['; }

std::size_t IndexOf(const std::string& component) {
  std::size_t index = 0;
  std::from_chars(component.data() + 1, component.data() + component.size() - 1, index);
  return index;
}

std::string Join(const Path& path) {
  std::string text;
  for (const std::string& component : path) {
    if (!text.empty() && !IsIndex(component)) text += '.';
    text += component;
  }
  return text;
}

std::string Show(core::Vec3d p) { return fmt::format("({}, {}, {})", p.x, p.y, p.z); }
std::string ShowList(core::Vec3d p) { return fmt::format("[{}, {}, {}]", p.x, p.y, p.z); }

std::string Kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Null: return "nothing";
    default:
      return node.Tag() == "!" ? fmt::format("the string \"{}\"", node.Scalar()) : fmt::format("'{}'", node.Scalar());
  }
}

Location Place(const std::string& file, int first_line_column, const YAML::Mark& mark) {
  if (mark.line < 0) return {file, 1, first_line_column + 1};
  return {file, 1 + mark.line, (mark.line == 0 ? first_line_column : 0) + mark.column + 1};
}

std::optional<YAML::Node> FindKey(const YAML::Node& map, std::string_view key) {
  for (auto entry = map.begin(); entry != map.end(); ++entry) {
    if (entry->first.IsScalar() && entry->first.Scalar() == key) {
      YAML::Node value;
      value.reset(entry->second);
      return value;
    }
  }
  return std::nullopt;
}

Location Document::Locate(const Path& path, const YAML::Node& node, bool at_key) const {
  // the last override that wrote this path wins: it replaced what earlier ones wrote
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    const Override& o = *it;
    if (path.size() <= o.first_new) continue;
    if (!std::equal(o.path.begin(), o.path.begin() + static_cast<std::ptrdiff_t>(o.first_new) + 1, path.begin())) {
      continue;
    }
    std::size_t common = 0;
    while (common < path.size() && common < o.path.size() && path[common] == o.path[common]) ++common;
    if (common == path.size() && (common < o.path.size() || at_key)) {
      return {kOverrideFile, 1, o.key_columns[common - 1]};
    }
    if (common == o.path.size()) return Place(kOverrideFile, o.value_offset, node.Mark());  // the value or inside it
    return {kOverrideFile, 1, o.key_columns[common - 1]};
  }
  return Place(file, 0, node.Mark());
}

void Document::Fail(const Path& key, const Location& where, const std::string& message) const {
  throw ScenarioError(where.file, where.line, where.column, Join(key), message);
}

void Document::FailNode(const Path& path, const YAML::Node& node, const std::string& message, bool at_key) const {
  Fail(path, Locate(path, node, at_key), message);
}

void Document::FailAt(const Path& path, const std::string& message) const {
  auto [depth, node] = Deepest(path);
  const Path found(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(depth));
  Fail(path, Locate(found, node, false), message);
}

std::pair<std::size_t, YAML::Node> Document::Deepest(const Path& path) const {
  YAML::Node node;
  node.reset(root);
  std::size_t depth = 0;
  for (const std::string& component : path) {
    const YAML::Node& here = node;  // const: looking a key up must not add it
    std::optional<YAML::Node> next;
    if (IsIndex(component)) {
      const std::size_t index = IndexOf(component);
      if (here.IsSequence() && index < here.size()) {
        next.emplace();
        next->reset(here[index]);
      }
    } else if (here.IsMap()) {
      next = FindKey(here, component);
    }
    if (!next) break;
    node.reset(*next);
    ++depth;
  }
  return {depth, node};
}

}  // namespace detail
}  // namespace triflock::scenario
