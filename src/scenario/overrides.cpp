// --set overrides (docs/scenario-format.md, "Overrides"): "key.path=value"
// applied to the parsed tree before validation, remembered so that errors in
// what they wrote point into the override text.
#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <string_view>

#include "document.hpp"
#include "triflock/scenario/scenario.hpp"
#include "yaml_text.hpp"

namespace triflock::scenario::detail {

namespace {

[[noreturn]] void FailOverride(int column, const std::string& key, const std::string& message) {
  throw ScenarioError(kOverrideFile, 1, column, key, message);
}

// The key of an override, `key_text`: names separated by '.', list indices as [i] or .i.
Override ParseKeyPath(std::string_view key_text) {
  Override o;
  const std::size_t length = key_text.size();
  const auto all_digits = [](std::string_view part) {
    return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const auto fail = [&](std::size_t at, const char* message) {
    FailOverride(static_cast<int>(at) + 1, std::string(key_text), message);
  };
  std::size_t i = 0;
  while (true) {
    std::size_t end = i;
    while (end < length && key_text[end] != '.' && key_text[end] != '[') ++end;
    const std::string_view name = key_text.substr(i, end - i);
    if (name.empty()) fail(i, "empty key in the path");
    o.path.push_back(all_digits(name) ? fmt::format("[{}]", name) : std::string(name));
    o.key_columns.push_back(static_cast<int>(i) + 1);
    i = end;
    while (i < length && key_text[i] == '[') {
      const std::size_t close = key_text.find(']', i);
      if (close == std::string_view::npos || !all_digits(key_text.substr(i + 1, close - i - 1))) {
        fail(i, "a list index is written [N]");
      }
      o.path.push_back(fmt::format("[{}]", key_text.substr(i + 1, close - i - 1)));
      o.key_columns.push_back(static_cast<int>(i) + 1);
      i = close + 1;
    }
    if (i == length) break;
    if (key_text[i] != '.') fail(i, "expected '.' after a list index");
    ++i;
  }
  if (o.path.empty()) FailOverride(1, "", "empty key in the path");
  if (IsIndex(o.path[0])) FailOverride(1, Join(o.path), "a path starts with a key");
  return o;
}

}  // namespace

void ApplyOverride(Document& doc, const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) FailOverride(1, "", fmt::format("expected key.path=value, got \"{}\"", text));
  Override o = ParseKeyPath(std::string_view(text.data(), equals));
  o.value_offset = static_cast<int>(equals) + 1;
  const std::string key = Join(o.path);

  const std::string value_text = text.substr(equals + 1);
  const YAML::Node value = ParseYaml(value_text, o.path, kOverrideFile, o.value_offset);

  // walk the existing tree; create what is missing as mappings
  YAML::Node node;
  node.reset(doc.root);
  for (std::size_t k = 0; k < o.path.size(); ++k) {
    const std::string& component = o.path[k];
    const bool last = k + 1 == o.path.size();
    const auto prefix = [&](std::size_t n) { return Join(Path(o.path.begin(), o.path.begin() + static_cast<std::ptrdiff_t>(n))); };
    const std::string so_far = prefix(k + 1);
    if (IsIndex(component)) {
      const std::size_t index = IndexOf(component);
      if (!node.IsSequence()) FailOverride(o.key_columns[k], key, fmt::format("{} is not a list", prefix(k)));
      if (index >= node.size()) {
        FailOverride(o.key_columns[k], key, fmt::format("index {} out of range (the list has {} entries)", index, node.size()));
      }
      if (last) {
        o.first_new = k;
        node[index] = value;
        break;
      }
      YAML::Node next = node[index];
      node.reset(next);
      continue;
    }
    if (!node.IsMap()) {
      FailOverride(o.key_columns[k], key, fmt::format("{} is not a mapping", prefix(k)));
    }
    const YAML::Node& here = node;
    const std::optional<YAML::Node> existing = FindKey(here, component);
    if (last || !existing || existing->IsNull()) {
      // build the rest of the path as nested mappings around the value
      YAML::Node tree = value;
      for (std::size_t j = o.path.size() - 1; j > k; --j) {
        if (IsIndex(o.path[j])) FailOverride(o.key_columns[j], key, fmt::format("{} does not exist", so_far));
        YAML::Node wrapper(YAML::NodeType::Map);
        wrapper[o.path[j]] = tree;
        tree.reset(wrapper);
      }
      o.first_new = k;
      node[component] = tree;
      break;
    }
    if (!existing->IsMap() && !existing->IsSequence()) {
      FailOverride(o.key_columns[k + 1], key, fmt::format("{} is a value, not a mapping", so_far));
    }
    node.reset(*existing);
  }
  doc.overrides.push_back(std::move(o));
}

}  // namespace triflock::scenario::detail
