// The parsed scenario and where its errors point: key paths, the YAML tree
// with the --set overrides applied to it, and the file:line:column of any key
// (docs/scenario-format.md, "Errors"). Internal to the loader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "triflock/core/types.hpp"

namespace triflock::scenario::detail {

// --- key paths: components, list indices written "[i]"
using Path = std::vector<std::string>;

Path Child(const Path& path, std::string_view key);
Path Item(const Path& path, std::size_t index);
bool IsIndex(const std::string& component);
std::size_t IndexOf(const std::string& component);
// "swarm.formation[2].leader"
std::string Join(const Path& path);

// A point in messages: "(x, y, z)", or as a scenario writes it: "[x, y, z]".
std::string Show(core::Vec3d p);
std::string ShowList(core::Vec3d p);
// What a node is, for "expected ..., got ..." messages.
std::string Kind(const YAML::Node& node);

// The file name of errors in a --set override.
inline constexpr const char* kOverrideFile = "--set";

struct Location {
  std::string file;
  int line = 1;
  int column = 1;
};

// Where yaml-cpp's 0-based `mark` lies in `file`, when the parsed text starts
// `first_line_column` columns into the first line (an override's value after
// "key="); a node without a mark (-1) is placed at the text's start.
Location Place(const std::string& file, int first_line_column, const YAML::Mark& mark);

// The value of `key` in the mapping `map`, if it holds that key.
std::optional<YAML::Node> FindKey(const YAML::Node& map, std::string_view key);

// One --set override as applied to the tree. Nodes at `path[0..first_new]`
// and below were created or replaced by it, so errors there point into the
// override text rather than the file.
struct Override {
  Path path;
  std::vector<int> key_columns;  // 1-based column of each path component
  int value_offset = 0;          // 0-based offset of the value in the text
  std::size_t first_new = 0;
};

// The parsed tree plus what is needed to place an error.
class Document {
 public:
  std::string file;
  YAML::Node root;
  std::vector<Override> overrides;

  // Where the node at `path` is: in the file, or in the override that wrote
  // it; `at_key` places it at its key rather than its value.
  Location Locate(const Path& path, const YAML::Node& node, bool at_key) const;

  [[noreturn]] void Fail(const Path& key, const Location& where, const std::string& message) const;
  [[noreturn]] void FailNode(const Path& path, const YAML::Node& node, const std::string& message,
                             bool at_key = false) const;
  // An error about `path`, placed at the deepest node along it that exists
  // (the key itself, or the mapping that would hold a defaulted key).
  [[noreturn]] void FailAt(const Path& path, const std::string& message) const;

  // The deepest node along `path` that exists, and its depth.
  std::pair<std::size_t, YAML::Node> Deepest(const Path& path) const;
  bool Has(const Path& path) const { return Deepest(path).first == path.size(); }
};

// Applies one "key.path=value" override to doc.root (src/scenario/overrides.cpp).
void ApplyOverride(Document& doc, const std::string& text);

}  // namespace triflock::scenario::detail
