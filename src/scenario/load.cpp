// Loading scenario format 1: text checks, YAML parsing, --set overrides, the
// field lists of fields.hpp, the checks that span several keys, and the
// expansion of shapes into boxes.
#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <variant>

#include "triflock/core/formation.hpp"
#include "triflock/scenario/fields.hpp"
#include "triflock/scenario/scenario.hpp"
#include "triflock/scenario/shapes.hpp"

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

namespace {

using core::Vec3;
using fields::Fields;
using fields::kHas;

// --- key paths: components, list indices written "[i]"
using Path = std::vector<std::string>;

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

std::string Show(Vec3 p) { return fmt::format("({}, {}, {})", p.x, p.y, p.z); }
std::string ShowList(Vec3 p) { return fmt::format("[{}, {}, {}]", p.x, p.y, p.z); }

constexpr const char* kOverrideFile = "--set";

struct Location {
  std::string file;
  int line = 1;
  int column = 1;
};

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

  Location Locate(const Path& path, const YAML::Node& node, bool at_key) const {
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
      if (common == o.path.size()) {  // the value or inside it
        const YAML::Mark mark = node.Mark();
        if (mark.line < 0) return {kOverrideFile, 1, o.value_offset + 1};
        return {kOverrideFile, 1 + mark.line, (mark.line == 0 ? o.value_offset : 0) + mark.column + 1};
      }
      return {kOverrideFile, 1, o.key_columns[common - 1]};
    }
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0) return {file, 1, 1};
    return {file, mark.line + 1, mark.column + 1};
  }

  [[noreturn]] void Fail(const Path& key, const Location& where, const std::string& message) const {
    throw ScenarioError(where.file, where.line, where.column, Join(key), message);
  }

  [[noreturn]] void FailNode(const Path& path, const YAML::Node& node, const std::string& message,
                             bool at_key = false) const {
    Fail(path, Locate(path, node, at_key), message);
  }

  // The deepest node along `path` that exists, and its depth.
  std::pair<std::size_t, YAML::Node> Deepest(const Path& path) const {
    YAML::Node node;
    node.reset(root);
    std::size_t depth = 0;
    for (const std::string& component : path) {
      const YAML::Node& here = node;
      YAML::Node next;
      bool found = false;
      if (IsIndex(component)) {
        const std::size_t index = IndexOf(component);
        if (here.IsSequence() && index < here.size()) {
          next.reset(here[index]);
          found = true;
        }
      } else if (here.IsMap()) {
        for (auto entry = here.begin(); entry != here.end(); ++entry) {
          if (entry->first.IsScalar() && entry->first.Scalar() == component) {
            next.reset(entry->second);
            found = true;
            break;
          }
        }
      }
      if (!found) break;
      node.reset(next);
      ++depth;
    }
    return {depth, node};
  }

  bool Has(const Path& path) const { return Deepest(path).first == path.size(); }

  // An error about `path`, placed at the deepest node along it that exists
  // (the key itself, or the mapping that would hold a defaulted key).
  [[noreturn]] void FailAt(const Path& path, const std::string& message) const {
    auto [depth, node] = Deepest(path);
    const Path found(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(depth));
    Fail(path, Locate(found, node, false), message);
  }
};

// --- text checks before YAML sees it

// Rejects control characters and malformed UTF-8, which YAML does not allow
// and yaml-cpp reports confusingly (binary files), and flow collections nested
// deeper than kMaxNesting: yaml-cpp scans a flow collection to its end before
// it reports anything, so a file of a million `[` would cost minutes and
// gigabytes there. The nesting is counted lexically (quotes and comments
// skipped, `[` and `{` only where a node may start); block nesting is
// counted on yaml-cpp's events (EventCheck).
void CheckText(std::string_view text, const std::string& file) {
  if (text.size() > kMaxScenarioBytes) {
    throw ScenarioError(file, 1, 1, "", fmt::format("too large: a scenario is at most {} MiB", kMaxScenarioBytes >> 20));
  }
  int line = 1;
  int column = 1;
  bool indenting = true;  // still in the line's leading whitespace
  int tab_column = 0;     // column of a tab in it, or 0
  // the lexical nesting count
  int flow_depth = 0;
  char quote = 0;         // ' or " inside a quoted scalar
  bool escaped = false;   // after a backslash in a double-quoted scalar
  bool comment = false;
  bool node_start = true;   // a node may start at the next non-space character
  bool after_space = true;  // the previous character was a space or the line start
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    std::size_t length = 1;
    if (byte == '\n') {
      ++line;
      column = 1;
      indenting = true;
      tab_column = 0;
      comment = false;
      escaped = false;
      if (quote == 0) node_start = true;
      after_space = true;
      ++i;
      continue;
    }
    if (indenting) {
      if (byte == '\t' && tab_column == 0) tab_column = column;
      if (byte != ' ' && byte != '\t' && byte != '\r') {
        indenting = false;
        if (tab_column != 0 && byte != '#') {
          throw ScenarioError(file, line, tab_column, "", "a tab indents this line; YAML indents with spaces");
        }
      }
    }
    if ((byte < 0x20 && byte != '\t' && byte != '\r') || byte == 0x7f) {
      throw ScenarioError(file, line, column, "",
                          fmt::format("control character 0x{:02x}: a scenario is UTF-8 text", byte));
    }
    if (byte >= 0x80) {
      length = byte >= 0xf0 && byte <= 0xf4 ? 4 : byte >= 0xe0 ? 3 : byte >= 0xc2 && byte < 0xe0 ? 2 : 0;
      bool valid = length != 0 && i + length <= text.size();
      for (std::size_t k = 1; valid && k < length; ++k) {
        valid = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
      }
      if (!valid) {
        throw ScenarioError(file, line, column, "",
                            fmt::format("invalid UTF-8 byte 0x{:02x}: a scenario is UTF-8 text", byte));
      }
    }
    // nesting
    if (comment) {
    } else if (quote == '"') {
      if (escaped) {
        escaped = false;
      } else if (byte == '\\') {
        escaped = true;
      } else if (byte == '"') {
        quote = 0;
      }
    } else if (quote == '\'') {
      if (byte == '\'') {
        if (i + 1 < text.size() && text[i + 1] == '\'') {
          length = 2;  // '' is a quote inside the scalar
          ++column;
        } else {
          quote = 0;
        }
      }
    } else if (byte == ' ' || byte == '\t' || byte == '\r') {
      after_space = true;
      i += length;
      ++column;
      continue;
    } else if (byte == '#' && after_space) {
      comment = true;
    } else if ((byte == '[' || byte == '{') && (node_start || flow_depth > 0)) {
      if (++flow_depth > kMaxNesting) {
        throw ScenarioError(file, line, column, "",
                            fmt::format("lists and mappings nested deeper than {} levels", kMaxNesting));
      }
      node_start = true;
    } else if ((byte == ']' || byte == '}') && flow_depth > 0) {
      --flow_depth;
      node_start = false;
    } else if ((byte == '"' || byte == '\'') && node_start) {
      quote = static_cast<char>(byte);
      node_start = false;
    } else {
      // after `key:`, `- `, `? ` and, inside a flow collection, `,` a node may start
      node_start = byte == ':' || byte == '-' || byte == '?' || (byte == ',' && flow_depth > 0);
    }
    after_space = false;
    i += length;
    ++column;
  }
}

// A document yaml-cpp parsed but triflock refuses, found on its events.
struct Refused {
  YAML::Mark mark;
  std::string message;
};

// Refuses, on the parser's events and before any node is built:
//  - aliases: a few lines of anchors and aliases can stand for an
//    exponentially large tree ("billion laughs");
//  - more than one document per file;
//  - nesting deeper than kMaxNesting and more than kMaxYamlNodes nodes.
class EventCheck : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) throw Refused{mark, "a scenario is one YAML document; remove this `---`"};
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw Refused{mark, "YAML aliases (*name) are not supported; write the value out"};
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    Node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Open(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Open(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void Node(const YAML::Mark& mark) {
    if (++nodes_ > kMaxYamlNodes) {
      throw Refused{mark, fmt::format("more than {} YAML nodes; a scenario is not that large", kMaxYamlNodes)};
    }
  }
  void Open(const YAML::Mark& mark) {
    Node(mark);
    if (++depth_ > kMaxNesting) {
      throw Refused{mark, fmt::format("lists and mappings nested deeper than {} levels", kMaxNesting)};
    }
  }

  int documents_ = 0;
  int depth_ = 0;
  std::int64_t nodes_ = 0;
};

// Parses YAML text; `place` turns a 0-based mark into a location.
template <class Place>
YAML::Node ParseYaml(const std::string& text, const Path& key, const Place& place) {
  const auto error_at = [&](const YAML::Mark& mark, const std::string& message) {
    const Location where = place(mark);
    return ScenarioError(where.file, where.line, where.column, Join(key), message);
  };
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    EventCheck check;
    while (parser.HandleNextDocument(check)) {
    }
    return YAML::Load(text);
  } catch (const Refused& refused) {
    throw error_at(refused.mark, refused.message);
  } catch (const YAML::DeepRecursion& error) {
    throw error_at(error.mark, fmt::format("lists and mappings nested deeper than {} levels", kMaxNesting));
  } catch (const YAML::Exception& error) {
    throw error_at(error.mark, "invalid YAML: " + error.msg);
  }
}

// --- scalars

std::string Lower(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

std::string Kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Null: return "nothing";
    default:
      return node.Tag() == "!" ? fmt::format("the string \"{}\"", node.Scalar()) : fmt::format("'{}'", node.Scalar());
  }
}

// --- per-value constraints (a tag a type does not use is ignored)
template <class Tag, class T>
std::string Violation(const Tag&, const T&) {
  return {};
}
std::string Violation(const fields::Positive&, double v) {
  return v > 0 ? std::string() : fmt::format("must be > 0 (got {})", v);
}
std::string Violation(const fields::NonNegative&, double v) {
  return v >= 0 ? std::string() : fmt::format("must be >= 0 (got {})", v);
}
std::string Violation(const fields::AtLeast& tag, double v) {
  return v >= tag.min ? std::string() : fmt::format("must be >= {} (got {})", tag.min, v);
}
std::string Violation(const fields::Open& tag, double v) {
  return v > tag.lo && v < tag.hi ? std::string() : fmt::format("must be > {} and < {} (got {})", tag.lo, tag.hi, v);
}
std::string Violation(const fields::Closed& tag, double v) {
  return v >= tag.lo && v <= tag.hi ? std::string() : fmt::format("must be in [{}, {}] (got {})", tag.lo, tag.hi, v);
}
std::string Violation(const fields::IntIn& tag, std::int64_t v) {
  return v >= tag.lo && v <= tag.hi ? std::string()
                                    : fmt::format("must be an integer in [{}, {}] (got {})", tag.lo, tag.hi, v);
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string UnknownKey(std::string_view key, const std::vector<std::string_view>& known) {
  std::string_view best;
  std::size_t best_distance = 3;
  for (std::string_view candidate : known) {
    const std::size_t distance = EditDistance(key, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  std::string list;
  for (std::string_view candidate : known) list += (list.empty() ? "" : ", ") + std::string(candidate);
  if (!best.empty()) return fmt::format("unknown key (did you mean `{}`?)", best);
  return fmt::format("unknown key (expected one of: {})", list);
}

// --- the obstacles as written, expanded once starts and goals are known
struct ParsedShape {
  std::size_t index = 0;  // in `obstacles`
  std::variant<sim::Box, WallShape, TableShape, PillarShape, ForestShape> shape;
};
constexpr const char* kShapeNames[] = {"box", "wall", "table", "pillar", "forest"};

struct ParseState {
  std::vector<ParsedShape> shapes;
  bool lattice = true;  // swarm.formation absent or `lattice`
};

struct Entry {
  std::string name;
  YAML::Node key;
  YAML::Node value;
};

// Reads values into fields, checking each value's type and constraints.
class Parser {
 public:
  Parser(const Document& document, ParseState& state) : doc_(document), state_(state) {}

  template <class T>
  void Struct(const Path& path, const YAML::Node& node, T& out);

  template <class T, class... Tags>
  requires fields::HasFields<T>
  void Read(const Path& path, const YAML::Node& node, T& out, const Tags&...) { Struct(path, node, out); }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, double& out, const Tags&... tags) {
    out = Number(path, node);
    Check(path, node, out, tags...);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::int32_t& out, const Tags&... tags) {
    const std::int64_t value = Integer(path, node);
    Check(path, node, value, tags...);
    if (value < std::numeric_limits<std::int32_t>::min() || value > std::numeric_limits<std::int32_t>::max()) {
      doc_.FailNode(path, node, fmt::format("integer out of range (got {})", value));
    }
    out = static_cast<std::int32_t>(value);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::uint64_t& out, const Tags&...) {
    out = Unsigned(path, node);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::optional<std::uint64_t>& out, const Tags&...) {
    out = Unsigned(path, node);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, bool& out, const Tags&...) {
    const std::string text = Plain(path, node, "true or false");
    if (text == "true" || text == "True" || text == "TRUE") {
      out = true;
    } else if (text == "false" || text == "False" || text == "FALSE") {
      out = false;
    } else {
      doc_.FailNode(path, node, fmt::format("expected true or false, got {}", Kind(node)));
    }
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::string& out, const Tags&...) {
    out = String(path, node);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, fields::FormatVersion&, const Tags&...) {
    const std::string text = String(path, node);
    if (text != kFormatVersion) {
      doc_.FailNode(path, node, fmt::format("unsupported format \"{}\"; this version reads {}", text, kFormatVersion));
    }
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, core::Side& out, const Tags&...) {
    const std::string text = String(path, node);
    if (text == "left") {
      out = core::Side::kLeft;
    } else if (text == "right") {
      out = core::Side::kRight;
    } else {
      doc_.FailNode(path, node, fmt::format("expected left or right, got {}", Kind(node)));
    }
  }

  template <std::size_t N, class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::array<double, N>& out, const Tags&... tags) {
    Numbers(path, node, out, N == 2 ? "[x, y]" : "", tags...);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, Vec3& out, const Tags&... tags) {
    std::array<double, 3> xyz{};
    Numbers(path, node, xyz, "[x, y, z]", tags...);
    out = {xyz[0], xyz[1], xyz[2]};
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::vector<Vec3>& out, const Tags&... tags) {
    if constexpr (kHas<fields::SingleWaypoint, Tags...>) {
      Vec3 point;
      Read(path, node, point);
      out.assign(1, point);
    } else {
      List(path, node, out, tags...);
    }
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::vector<core::FormationLink>& out, const Tags&...) {
    if (node.IsScalar()) {
      if (node.Scalar() != "lattice") {
        doc_.FailNode(
            path, node,
            fmt::format("expected `lattice` or a list of {{leader: ID, side: left|right}}, got {}", Kind(node)));
      }
      out.clear();
      state_.lattice = true;
      return;
    }
    state_.lattice = false;
    List(path, node, out);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::vector<sim::IndividualGoal>& out, const Tags&... tags) {
    List(path, node, out, tags...);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::vector<sim::UavFailure>& out, const Tags&... tags) {
    List(path, node, out, tags...);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::vector<sim::Box>&, const Tags&...) {
    Obstacles(path, node);
  }

  const Document& doc() const { return doc_; }

 private:
  // a list of exactly N numbers; `shape` names the form in messages ("[x, y]")
  template <std::size_t N, class... Tags>
  void Numbers(const Path& path, const YAML::Node& node, std::array<double, N>& out, std::string_view shape_name,
               const Tags&... tags) {
    const std::string shape = shape_name.empty() ? std::string() : fmt::format(" {}", shape_name);
    if (!node.IsSequence()) {
      doc_.FailNode(path, node, fmt::format("expected a list of {} numbers{}, got {}", N, shape, Kind(node)));
    }
    if (node.size() != N) {
      doc_.FailNode(path, node, fmt::format("expected {} numbers{}, got {}", N, shape, node.size()));
    }
    for (std::size_t i = 0; i < N; ++i) {
      const Path item = Item(path, i);
      const YAML::Node element = node[i];
      out[i] = Number(item, element);
      Check(item, element, out[i], tags...);
    }
  }

  template <class T, class... Tags>
  void Check(const Path& path, const YAML::Node& node, [[maybe_unused]] T value, const Tags&... tags) {
    (CheckOne(path, node, value, tags), ...);
  }
  template <class T, class Tag>
  void CheckOne(const Path& path, const YAML::Node& node, T value, const Tag& tag) {
    const std::string problem = Violation(tag, value);
    if (!problem.empty()) doc_.FailNode(path, node, problem);
  }

  template <class T, class... Tags>
  void List(const Path& path, const YAML::Node& node, std::vector<T>& out, const Tags&...) {
    if (!node.IsSequence()) doc_.FailNode(path, node, fmt::format("expected a list, got {}", Kind(node)));
    if constexpr (kHas<fields::NonEmpty, Tags...>) {
      if (node.size() == 0) doc_.FailNode(path, node, "must list at least one entry");
    }
    out.clear();
    out.reserve(node.size());
    std::size_t index = 0;
    for (auto it = node.begin(); it != node.end(); ++it, ++index) {
      const Path item_path = Item(path, index);
      if (it->IsNull()) doc_.FailNode(item_path, *it, "missing value");
      T item{};
      Read(item_path, *it, item);
      out.push_back(item);
    }
  }

  // a plain (unquoted, untagged) scalar, as numbers and booleans must be
  std::string Plain(const Path& path, const YAML::Node& node, const char* expected) {
    if (!node.IsScalar() || node.Tag() == "!") {
      doc_.FailNode(path, node, fmt::format("expected {}, got {}", expected, Kind(node)));
    }
    if (node.Tag() != "?") doc_.FailNode(path, node, fmt::format("YAML tags ({}) are not supported", node.Tag()));
    return node.Scalar();
  }

  std::string String(const Path& path, const YAML::Node& node) {
    if (!node.IsScalar()) doc_.FailNode(path, node, fmt::format("expected a string, got {}", Kind(node)));
    if (node.Tag() != "?" && node.Tag() != "!") {
      doc_.FailNode(path, node, fmt::format("YAML tags ({}) are not supported", node.Tag()));
    }
    return node.Scalar();
  }

  double Number(const Path& path, const YAML::Node& node) {
    const std::string text = Plain(path, node, "a number");
    const std::string lower = Lower(text);
    if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan") {
      doc_.FailNode(path, node, fmt::format("must be a finite number (got {})", text));
    }
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    double value = 0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error == std::errc::result_out_of_range) {
      doc_.FailNode(path, node, fmt::format("number out of range (got {})", text));
    }
    if (error != std::errc() || stop != end) {
      doc_.FailNode(path, node, fmt::format("expected a number, got {}", Kind(node)));
    }
    if (!std::isfinite(value)) doc_.FailNode(path, node, fmt::format("must be a finite number (got {})", text));
    return value;
  }

  std::int64_t Integer(const Path& path, const YAML::Node& node) {
    const std::string text = Plain(path, node, "an integer");
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    std::int64_t value = 0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error == std::errc::result_out_of_range) {
      doc_.FailNode(path, node, fmt::format("integer out of range (got {})", text));
    }
    if (error != std::errc() || stop != end) {
      doc_.FailNode(path, node, fmt::format("expected an integer, got {}", Kind(node)));
    }
    return value;
  }

  std::uint64_t Unsigned(const Path& path, const YAML::Node& node) {
    const std::string text = Plain(path, node, "a non-negative integer");
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    if (begin != end && *begin == '-') {
      doc_.FailNode(path, node, fmt::format("must be a non-negative integer (got {})", text));
    }
    std::uint64_t value = 0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error == std::errc::result_out_of_range) {
      doc_.FailNode(path, node, fmt::format("integer out of range [0, 2^64) (got {})", text));
    }
    if (error != std::errc() || stop != end) {
      doc_.FailNode(path, node, fmt::format("expected a non-negative integer, got {}", Kind(node)));
    }
    return value;
  }

  void Obstacles(const Path& path, const YAML::Node& node);

  const Document& doc_;
  ParseState& state_;
};

// Visits one field list over a mapping's entries.
class Reader {
 public:
  Reader(Parser& parser, const Path& path, const YAML::Node& node, const std::vector<Entry>& entries)
      : parser_(parser), path_(path), node_(node), entries_(entries) {}

  template <class T, class... Tags>
  void operator()(std::string_view key, T& value, const Tags&... tags) {
    const Entry* entry = nullptr;
    for (const Entry& candidate : entries_) {
      if (candidate.name == key) entry = &candidate;
    }
    const Path child = Child(path_, key);
    const Document& doc = parser_.doc();
    if (entry == nullptr) {
      if constexpr (kHas<fields::Required, Tags...>) {
        doc.Fail(child, doc.Locate(path_, node_, false), "required key missing");
      }
      return;
    }
    if (entry->value.IsNull()) {
      doc.FailNode(child, entry->key, "missing value (leave the key out to use the default)", true);
    }
    parser_.Read(child, entry->value, value, tags...);
  }

 private:
  Parser& parser_;
  const Path& path_;
  const YAML::Node& node_;
  const std::vector<Entry>& entries_;
};

template <class T>
void Parser::Struct(const Path& path, const YAML::Node& node, T& out) {
  if (!node.IsMap()) doc_.FailNode(path, node, fmt::format("expected a mapping of keys, got {}", Kind(node)));
  fields::KeyLister lister;
  Fields(lister, out);
  std::vector<Entry> entries;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) doc_.FailNode(path, key, "a key must be a plain name");
    const std::string& name = key.Scalar();
    const Path child = Child(path, name);
    if (std::find(lister.keys.begin(), lister.keys.end(), name) == lister.keys.end()) {
      doc_.FailNode(child, key, UnknownKey(name, lister.keys), true);
    }
    for (const Entry& seen : entries) {
      if (seen.name == name) doc_.FailNode(child, key, "duplicate key", true);
    }
    entries.push_back({name, key, it->second});
  }
  Reader reader(*this, path, node, entries);
  Fields(reader, out);
}

void Parser::Obstacles(const Path& path, const YAML::Node& node) {
  if (!node.IsSequence()) {
    doc_.FailNode(path, node, fmt::format("expected a list of shapes (- box: {{...}}), got {}", Kind(node)));
  }
  std::size_t index = 0;
  for (auto it = node.begin(); it != node.end(); ++it, ++index) {
    const Path item = Item(path, index);
    const YAML::Node& shape_node = *it;
    if (!shape_node.IsMap() || shape_node.size() != 1) {
      doc_.FailNode(item, shape_node,
                    "expected one shape (box, wall, table, pillar or forest), e.g. "
                    "`- box: {min: [x, y, z], max: [x, y, z]}`");
    }
    const auto entry = shape_node.begin();
    const YAML::Node key = entry->first;
    const YAML::Node value = entry->second;
    if (!key.IsScalar()) doc_.FailNode(item, key, "a shape name must be a plain name");
    const std::string name = key.Scalar();
    const Path at = Child(item, name);
    if (std::find(std::begin(kShapeNames), std::end(kShapeNames), name) == std::end(kShapeNames)) {
      doc_.FailNode(at, key, "unknown shape (expected box, wall, table, pillar or forest)", true);
    }
    if (value.IsNull()) doc_.FailNode(at, key, "missing value", true);
    ParsedShape parsed;
    parsed.index = index;
    if (name == "box") {
      sim::Box box;
      Struct(at, value, box);
      for (int axis = 0; axis < 3; ++axis) {
        if (!(box.max[axis] > box.min[axis])) {
          doc_.FailAt(Child(at, "max"), fmt::format("must exceed min on every axis ({}: {} <= {})", "xyz"[axis],
                                                    box.max[axis], box.min[axis]));
        }
      }
      parsed.shape = box;
    } else if (name == "wall") {
      WallShape wall;
      Struct(at, value, wall);
      if (wall.from == wall.to) doc_.FailAt(Child(at, "to"), "must differ from `from`");
      if (wall.from[0] != wall.to[0] && wall.from[1] != wall.to[1]) {
        doc_.FailAt(Child(at, "to"), "a wall is axis-aligned: `from` and `to` must share x or y");
      }
      parsed.shape = wall;
    } else if (name == "table") {
      TableShape table;
      Struct(at, value, table);
      if (!(table.top < table.height)) {
        doc_.FailAt(Child(at, "top"), fmt::format("must be less than height ({})", table.height));
      }
      if (!(2 * table.leg <= std::min(table.size[0], table.size[1]))) {
        doc_.FailAt(Child(at, "leg"), fmt::format("four legs must fit the footprint: 2 * leg must be <= {}",
                                                  std::min(table.size[0], table.size[1])));
      }
      parsed.shape = table;
    } else if (name == "pillar") {
      PillarShape pillar;
      Struct(at, value, pillar);
      parsed.shape = pillar;
    } else {
      ForestShape forest;
      Struct(at, value, forest);
      for (int axis = 0; axis < 2; ++axis) {
        const double width = forest.max[axis] - forest.min[axis];
        if (!(width >= forest.size)) {
          doc_.FailAt(Child(at, "max"), fmt::format("the rectangle min..max must be at least size ({}) wide ({}: {})",
                                                    forest.size, "xy"[axis], width));
        }
      }
      parsed.shape = forest;
    }
    state_.shapes.push_back(parsed);
  }
}

// --- --set overrides

void ApplyOverride(Document& doc, const std::string& text) {
  auto fail = [&](int column, const std::string& key, const std::string& message) {
    throw ScenarioError(kOverrideFile, 1, column, key, message);
  };
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) fail(1, "", fmt::format("expected key.path=value, got \"{}\"", text));
  Override o;
  // the key: names separated by '.', list indices as [i] or .i
  const std::string_view key_text(text.data(), equals);
  const std::size_t length = key_text.size();
  const auto all_digits = [](std::string_view part) {
    return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  std::size_t i = 0;
  while (true) {
    std::size_t end = i;
    while (end < length && key_text[end] != '.' && key_text[end] != '[') ++end;
    const std::string_view name = key_text.substr(i, end - i);
    if (name.empty()) fail(static_cast<int>(i) + 1, std::string(key_text), "empty key in the path");
    o.path.push_back(all_digits(name) ? fmt::format("[{}]", name) : std::string(name));
    o.key_columns.push_back(static_cast<int>(i) + 1);
    i = end;
    while (i < length && key_text[i] == '[') {
      const std::size_t close = key_text.find(']', i);
      if (close == std::string_view::npos || !all_digits(key_text.substr(i + 1, close - i - 1))) {
        fail(static_cast<int>(i) + 1, std::string(key_text), "a list index is written [N]");
      }
      o.path.push_back(fmt::format("[{}]", key_text.substr(i + 1, close - i - 1)));
      o.key_columns.push_back(static_cast<int>(i) + 1);
      i = close + 1;
    }
    if (i == length) break;
    if (key_text[i] != '.') fail(static_cast<int>(i) + 1, std::string(key_text), "expected '.' after a list index");
    ++i;
  }
  if (o.path.empty()) fail(1, "", "empty key in the path");
  if (IsIndex(o.path[0])) fail(1, Join(o.path), "a path starts with a key");
  o.value_offset = static_cast<int>(equals) + 1;
  const std::string key = Join(o.path);

  const std::string value_text = text.substr(equals + 1);
  const YAML::Node value = ParseYaml(value_text, o.path, [&](const YAML::Mark& mark) {
    if (mark.line < 0) return Location{kOverrideFile, 1, o.value_offset + 1};
    return Location{kOverrideFile, 1 + mark.line, (mark.line == 0 ? o.value_offset : 0) + mark.column + 1};
  });

  // walk the existing tree; create what is missing as mappings
  YAML::Node node;
  node.reset(doc.root);
  for (std::size_t k = 0; k < o.path.size(); ++k) {
    const std::string& component = o.path[k];
    const bool last = k + 1 == o.path.size();
    const std::string so_far = Join(Path(o.path.begin(), o.path.begin() + static_cast<std::ptrdiff_t>(k) + 1));
    if (IsIndex(component)) {
      const std::size_t index = IndexOf(component);
      if (!node.IsSequence())
        fail(o.key_columns[k], key,
             fmt::format("{} is not a list",
                         Join(Path(o.path.begin(), o.path.begin() + static_cast<std::ptrdiff_t>(k)))));
      if (index >= node.size()) {
        fail(o.key_columns[k], key, fmt::format("index {} out of range (the list has {} entries)", index, node.size()));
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
      fail(o.key_columns[k], key,
           fmt::format("{} is not a mapping",
                       Join(Path(o.path.begin(), o.path.begin() + static_cast<std::ptrdiff_t>(k)))));
    }
    YAML::Node existing;
    bool found = false;
    const YAML::Node& here = node;
    for (auto entry = here.begin(); entry != here.end(); ++entry) {
      if (entry->first.IsScalar() && entry->first.Scalar() == component) {
        existing.reset(entry->second);
        found = true;
        break;
      }
    }
    if (last || !found || existing.IsNull()) {
      // build the rest of the path as nested mappings around the value
      YAML::Node tree = value;
      for (std::size_t j = o.path.size() - 1; j > k; --j) {
        if (IsIndex(o.path[j])) fail(o.key_columns[j], key, fmt::format("{} does not exist", so_far));
        YAML::Node wrapper(YAML::NodeType::Map);
        wrapper[o.path[j]] = tree;
        tree.reset(wrapper);
      }
      o.first_new = k;
      node[component] = tree;
      break;
    }
    if (!existing.IsMap() && !existing.IsSequence()) {
      fail(o.key_columns[k + 1], key, fmt::format("{} is a value, not a mapping", so_far));
    }
    node.reset(existing);
  }
  doc.overrides.push_back(std::move(o));
}

// --- starts and goals in free space

// A uniform grid over the XY footprint of a point set, so that checking N
// points against M boxes costs about N + M, not N * M.
class PointGrid {
 public:
  explicit PointGrid(const std::vector<Vec3>& points) : points_(points) {
    if (points.empty()) return;
    x0_ = x1_ = points[0].x;
    y0_ = y1_ = points[0].y;
    for (const Vec3& p : points) {
      x0_ = std::min(x0_, p.x);
      x1_ = std::max(x1_, p.x);
      y0_ = std::min(y0_, p.y);
      y1_ = std::max(y1_, p.y);
    }
    const double n = static_cast<double>(points.size());
    const double wx = x1_ - x0_;
    const double wy = y1_ - y0_;
    cell_ = std::max({std::sqrt(wx * wy / n), std::max(wx, wy) / n, 1e-9});
    nx_ = Cells(wx);
    ny_ = Cells(wy);
    start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
    for (const Vec3& p : points) ++start_[CellOf(p) + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    ids_.resize(points.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t id = 0; id < points.size(); ++id)
      ids_[fill[CellOf(points[id])]++] = static_cast<std::uint32_t>(id);
  }

  // The smallest id of a point closer than `clearance` to the box, or -1.
  std::int64_t FirstNear(const sim::Box& box, double clearance) const {
    if (points_.empty()) return -1;
    const double qx0 = box.min.x - clearance;
    const double qx1 = box.max.x + clearance;
    const double qy0 = box.min.y - clearance;
    const double qy1 = box.max.y + clearance;
    if (qx1 < x0_ || qx0 > x1_ || qy1 < y0_ || qy0 > y1_) return -1;
    const std::int64_t ix0 = Index(qx0 - x0_, nx_);
    const std::int64_t ix1 = Index(qx1 - x0_, nx_);
    const std::int64_t iy0 = Index(qy0 - y0_, ny_);
    const std::int64_t iy1 = Index(qy1 - y0_, ny_);
    std::int64_t best = -1;
    const double limit = clearance * clearance;
    for (std::int64_t iy = iy0; iy <= iy1; ++iy) {
      for (std::int64_t ix = ix0; ix <= ix1; ++ix) {
        const auto cell = static_cast<std::size_t>(iy * nx_ + ix);
        for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) {
          const std::uint32_t id = ids_[k];
          if (best >= 0 && id >= best) continue;
          if (DistanceSquared(points_[id], box) < limit) best = id;
        }
      }
    }
    return best;
  }

  static double DistanceSquared(Vec3 p, const sim::Box& box) {
    double sum = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double gap = std::max({box.min[axis] - p[axis], p[axis] - box.max[axis], 0.0});
      sum += gap * gap;
    }
    return sum;
  }

 private:
  std::int64_t Cells(double width) const {
    const double cells = width / cell_;
    if (!(cells < static_cast<double>(points_.size()))) return static_cast<std::int64_t>(points_.size()) + 1;
    return static_cast<std::int64_t>(cells) + 1;
  }
  std::int64_t Index(double offset, std::int64_t count) const {
    const double t = offset / cell_;
    if (!(t > 0)) return 0;
    if (t >= static_cast<double>(count - 1)) return count - 1;
    return static_cast<std::int64_t>(t);
  }
  std::size_t CellOf(Vec3 p) const {
    return static_cast<std::size_t>(Index(p.y - y0_, ny_) * nx_ + Index(p.x - x0_, nx_));
  }

  const std::vector<Vec3>& points_;
  double x0_ = 0, x1_ = 0, y0_ = 0, y1_ = 0;
  double cell_ = 1;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> ids_;
};

// Every start and goal, with where it came from.
struct Points {
  std::vector<Vec3> all;  // starts (UAV order), then waypoints, then individual goals
  std::size_t starts = 0;
  std::size_t waypoints = 0;
  bool starts_given = false;
  bool from_goal = false;

  Path PathOf(std::size_t id) const {
    if (id < starts) return starts_given ? Item({"swarm", "starts"}, id) : Path{"swarm", "leader_start"};
    if (id < starts + waypoints)
      return from_goal ? Path{"mission", "goal"} : Item({"mission", "waypoints"}, id - starts);
    return Child(Item({"mission", "individual"}, id - starts - waypoints), "goal");
  }
  std::string Describe(std::size_t id) const {
    if (id < starts) {
      return starts_given || id == 0 ? fmt::format("the start of UAV {}", id)
                                     : fmt::format("the start slot of UAV {} (leader_start + formation offset)", id);
    }
    if (id < starts + waypoints) return from_goal ? "the goal" : fmt::format("waypoint {}", id - starts);
    return fmt::format("individual goal {}", id - starts - waypoints);
  }
};

const char* ShapeName(const ParsedShape& shape) { return kShapeNames[shape.shape.index()]; }

constexpr std::int32_t kQuickLatticeCheck = 1'000'000;  // UAVs; smaller swarms get the per-UAV message

// The lattice of core::LatticeFormation puts UAV k of row r (row r holds r + 1
// UAVs) at leader_start + (-r cos(theta), (r - 2k) sin(theta), 0) * spacing, so
// its extent follows from the count alone.
void CheckLatticeFits(const Document& doc, const sim::WorldDef& world) {
  const std::int64_t last = world.swarm.count - 1;
  std::int64_t rows = static_cast<std::int64_t>((std::sqrt(8.0 * static_cast<double>(last) + 1) - 1) / 2);
  while (rows * (rows + 1) / 2 > last) --rows;
  while ((rows + 1) * (rows + 2) / 2 <= last) ++rows;
  const std::int64_t in_last_row = last - rows * (rows + 1) / 2;  // k of the last UAV
  const double theta = world.swarm.half_angle_deg * core::kPi / 180.0;
  const double back = static_cast<double>(rows) * std::cos(theta) * world.swarm.spacing;
  const double side = std::sin(theta) * world.swarm.spacing;
  const double left = static_cast<double>(rows) * side;
  // the rows before the last reach -(rows - 1) * side; the last reaches (rows - 2k) * side
  const double right = std::max(static_cast<double>(rows - 1), static_cast<double>(2 * in_last_row - rows)) * side;
  const Vec3 at = world.swarm.leader_start;
  const Vec3 lo{at.x - back, at.y - right, at.z};
  const Vec3 hi{at.x, at.y + left, at.z};
  constexpr double kSlack = 1e-6;  // m: within it, the exact check below decides
  const double r = world.uav.radius;
  for (int axis = 0; axis < 3; ++axis) {
    if (lo[axis] - world.arena.min[axis] < r - kSlack || world.arena.max[axis] - hi[axis] < r - kSlack) {
      doc.FailAt({"swarm", "count"},
                 fmt::format("a lattice of {} UAVs spans {} to {} from leader_start; it does not fit in the arena "
                             "(min {}, max {}) at least uav.radius ({}) from its faces",
                             world.swarm.count, Show(lo), Show(hi), ShowList(world.arena.min),
                             ShowList(world.arena.max), r));
    }
  }
}

// Cross-key checks, the formation, starts and goals, and the obstacles.
void Resolve(const Document& doc, const ParseState& state, sim::WorldDef& world) {
  // arena
  for (int axis = 0; axis < 3; ++axis) {
    if (!(world.arena.max[axis] > world.arena.min[axis])) {
      doc.FailAt({"arena", "max"}, fmt::format("must exceed arena.min on every axis ({}: {} <= {})", "xyz"[axis],
                                               world.arena.max[axis], world.arena.min[axis]));
    }
  }
  // steps
  const double steps = world.sim.max_time / world.sim.dt;
  if (!(steps <= fields::kMaxSteps)) {
    const bool blame_time = doc.Has({"sim", "max_time"}) || !doc.Has({"sim", "dt"});
    doc.FailAt(blame_time ? Path{"sim", "max_time"} : Path{"sim", "dt"},
               fmt::format("max_time / dt = {:.4g} steps; at most {:.0e} are allowed", steps, fields::kMaxSteps));
  }
  // Definition 3: followers' sensors must not see each other in formation
  if (!(world.swarm.spacing > world.sensors.range)) {
    if (doc.Has({"swarm", "spacing"}) || !doc.Has({"sensors", "range"})) {
      doc.FailAt({"swarm", "spacing"}, fmt::format("must exceed sensors.range ({})", world.sensors.range));
    }
    doc.FailAt({"sensors", "range"}, fmt::format("must be less than swarm.spacing ({})", world.swarm.spacing));
  }
  // a goal off the lattice is reached within accuracy only if accuracy >= step / 2
  if (!(world.planner.accuracy >= world.planner.step / 2)) {
    if (doc.Has({"planner", "accuracy"}) || !doc.Has({"planner", "step"})) {
      doc.FailAt({"planner", "accuracy"},
                 fmt::format("must be at least planner.step / 2 ({}) so that a goal off the lattice is reachable",
                             world.planner.step / 2));
    }
    doc.FailAt({"planner", "step"},
               fmt::format("must be at most 2 * planner.accuracy ({}) so that a goal off the lattice is reachable",
                           2 * world.planner.accuracy));
  }
  // mission: goal or waypoints
  const bool has_goal = doc.Has({"mission", "goal"});
  const bool has_waypoints = doc.Has({"mission", "waypoints"});
  if (has_goal && has_waypoints) doc.FailAt({"mission", "waypoints"}, "give either goal or waypoints, not both");
  if (!has_goal && !has_waypoints) doc.FailAt({"mission"}, "needs `goal` or `waypoints`");

  // a huge lattice that cannot fit in the arena fails here, from its extent,
  // before millions of slots are computed one by one (an absurd count)
  const std::int32_t count = world.swarm.count;
  if (state.lattice && world.swarm.starts.empty() && count > kQuickLatticeCheck) {
    CheckLatticeFits(doc, world);
  }

  // formation
  std::vector<core::FormationLink> links(static_cast<std::size_t>(count));
  if (state.lattice) {
    core::LatticeFormation(count, links.data());
    world.swarm.formation.assign(links.begin() + 1, links.end());
  } else {
    const Path formation{"swarm", "formation"};
    auto& listed = world.swarm.formation;
    if (listed.size() != static_cast<std::size_t>(count) - 1) {
      doc.FailAt(formation, fmt::format("lists {} entries; a swarm of {} needs {} (UAVs 1..{})", listed.size(), count,
                                        count - 1, count - 1));
    }
    links[0] = {-1, core::Side::kLeft};
    std::copy(listed.begin(), listed.end(), links.begin() + 1);
    std::vector<std::int32_t> follower(2 * static_cast<std::size_t>(count), -1);  // [leader * 2 + side]
    for (std::int32_t uav = 1; uav < count; ++uav) {
      const core::FormationLink link = links[static_cast<std::size_t>(uav)];
      const Path entry = Item(formation, static_cast<std::size_t>(uav) - 1);
      if (link.leader >= count) {
        doc.FailAt(Child(entry, "leader"), fmt::format("UAV {} is not in the swarm (count {})", link.leader, count));
      }
      if (link.leader == uav) doc.FailAt(Child(entry, "leader"), fmt::format("UAV {} cannot lead itself", uav));
      std::int32_t& taken = follower[static_cast<std::size_t>(link.leader) * 2 + static_cast<std::size_t>(link.side)];
      if (taken >= 0) {
        doc.FailAt(Child(entry, "side"), fmt::format("UAV {} already has a {} follower (UAV {})", link.leader,
                                                     link.side == core::Side::kLeft ? "left" : "right", taken));
      }
      taken = uav;
    }
    // every chain of leaders must reach UAV 0: walk each chain once
    std::vector<std::int32_t> walk(static_cast<std::size_t>(count), 0);  // 0 unseen, -1 rooted, else walk id
    walk[0] = -1;
    for (std::int32_t uav = 1; uav < count; ++uav) {
      std::int32_t at = uav;
      while (walk[static_cast<std::size_t>(at)] == 0) {
        walk[static_cast<std::size_t>(at)] = uav;
        at = links[static_cast<std::size_t>(at)].leader;
      }
      if (walk[static_cast<std::size_t>(at)] == uav) {  // came back to this walk: a cycle through `at`
        std::string cycle = fmt::format("{}", at);
        std::int32_t next = links[static_cast<std::size_t>(at)].leader;
        for (int shown = 0; next != at && shown < 8; ++shown, next = links[static_cast<std::size_t>(next)].leader) {
          cycle += fmt::format(" -> {}", next);
        }
        cycle += next == at ? fmt::format(" -> {}", at) : " -> ...";
        doc.FailAt(
            Child(Item(formation, static_cast<std::size_t>(at) - 1), "leader"),
            fmt::format("not a tree: the leaders of UAV {} go round in a cycle ({}) and never reach UAV 0", at, cycle));
      }
      for (at = uav; walk[static_cast<std::size_t>(at)] == uav; at = links[static_cast<std::size_t>(at)].leader) {
        walk[static_cast<std::size_t>(at)] = -1;
      }
    }
  }
  {
    std::vector<std::int32_t> scratch(static_cast<std::size_t>(count));
    if (!core::IsFormationTree(count, links.data(), scratch.data())) {
      doc.FailAt({"swarm", "formation"}, "is not a tree rooted at UAV 0");
    }
  }
  // starts
  if (!world.swarm.starts.empty() && world.swarm.starts.size() != static_cast<std::size_t>(count)) {
    doc.FailAt({"swarm", "starts"},
               fmt::format("lists {} positions; swarm.count is {}", world.swarm.starts.size(), count));
  }
  // individual goals
  {
    std::unordered_map<std::int32_t, std::size_t> seen;
    for (std::size_t j = 0; j < world.mission.individual.size(); ++j) {
      const std::int32_t uav = world.mission.individual[j].uav;
      const Path entry = Item({"mission", "individual"}, j);
      if (uav >= count)
        doc.FailAt(Child(entry, "uav"), fmt::format("UAV {} is not in the swarm (count {})", uav, count));
      const auto [it, fresh] = seen.emplace(uav, j);
      if (!fresh) {
        doc.FailAt(Child(entry, "uav"),
                   fmt::format("UAV {} already has an individual goal (mission.individual[{}])", uav, it->second));
      }
    }
  }
  // UAV failures: each UAV of the swarm fails at most once
  {
    std::unordered_map<std::int32_t, std::size_t> seen;
    for (std::size_t j = 0; j < world.faults.uav_failures.size(); ++j) {
      const std::int32_t uav = world.faults.uav_failures[j].uav;
      const Path entry = Item({"faults", "uav_failures"}, j);
      if (uav >= count)
        doc.FailAt(Child(entry, "uav"), fmt::format("UAV {} is not in the swarm (count {})", uav, count));
      const auto [it, fresh] = seen.emplace(uav, j);
      if (!fresh) {
        doc.FailAt(Child(entry, "uav"),
                   fmt::format("UAV {} already fails at t = {} s (faults.uav_failures[{}])", uav,
                               world.faults.uav_failures[it->second].at, it->second));
      }
    }
  }

  // starts and goals: inside the arena with a radius of clearance
  Points points;
  points.all = StartPositions(world);
  points.starts = points.all.size();
  points.starts_given = !world.swarm.starts.empty();
  points.from_goal = has_goal;
  points.waypoints = world.mission.waypoints.size();
  points.all.insert(points.all.end(), world.mission.waypoints.begin(), world.mission.waypoints.end());
  for (const sim::IndividualGoal& goal : world.mission.individual) points.all.push_back(goal.goal);
  const double radius = world.uav.radius;
  for (std::size_t id = 0; id < points.all.size(); ++id) {
    const Vec3 p = points.all[id];
    for (int axis = 0; axis < 3; ++axis) {
      if (!(p[axis] - world.arena.min[axis] >= radius && world.arena.max[axis] - p[axis] >= radius)) {
        doc.FailAt(
            points.PathOf(id),
            fmt::format("{} {} must lie inside the arena (min {}, max {}), at least uav.radius ({}) from "
                        "its faces",
                        points.Describe(id), Show(p), ShowList(world.arena.min), ShowList(world.arena.max), radius));
      }
    }
  }

  // obstacles: shapes to boxes; starts and goals clear of every box
  const PointGrid grid(points.all);
  const double floor_z = world.arena.min.z;
  world.obstacles.clear();
  // far from the origin a shape's size can round away (a pillar at 1e20 m):
  // every box must keep an extent on every axis
  const auto check_extent = [&](const ParsedShape& parsed, const sim::Box& box) {
    for (int axis = 0; axis < 3; ++axis) {
      if (!(box.max[axis] > box.min[axis])) {
        doc.FailAt(Child(Item({"obstacles"}, parsed.index), ShapeName(parsed)),
                   fmt::format("a box of this {} has no extent on {} ({} to {}): its coordinates are too large for "
                               "its size",
                               ShapeName(parsed), "xyz"[axis], Show(box.min), Show(box.max)));
      }
    }
  };
  for (const ParsedShape& parsed : state.shapes) {
    std::vector<sim::Box> boxes;
    if (const auto* box = std::get_if<sim::Box>(&parsed.shape)) {
      boxes.push_back(*box);
    } else if (const auto* wall = std::get_if<WallShape>(&parsed.shape)) {
      boxes.push_back(WallBox(*wall, floor_z));
    } else if (const auto* table = std::get_if<TableShape>(&parsed.shape)) {
      const auto parts = TableBoxes(*table, floor_z);
      boxes.assign(parts.begin(), parts.end());
    } else if (const auto* pillar = std::get_if<PillarShape>(&parsed.shape)) {
      boxes.push_back(PillarBox(*pillar, floor_z));
    } else {
      const auto& forest = std::get<ForestShape>(parsed.shape);
      const std::uint64_t seed = forest.seed ? *forest.seed : DefaultForestSeed(world.seed, parsed.index);
      // a pillar that would touch a start or goal is left out, so that a
      // forest can be drawn over the flight zone
      for (const sim::Box& candidate : ForestCandidates(forest, seed, floor_z)) {
        check_extent(parsed, candidate);
        if (grid.FirstNear(candidate, radius) < 0) world.obstacles.push_back(candidate);
      }
      continue;
    }
    for (const sim::Box& box : boxes) {
      check_extent(parsed, box);
      const std::int64_t id = grid.FirstNear(box, radius);
      if (id >= 0) {
        const auto point = static_cast<std::size_t>(id);
        doc.FailAt(
            points.PathOf(point),
            fmt::format("{} {} lies inside obstacles[{}] ({}) or within uav.radius ({}) of it", points.Describe(point),
                        Show(points.all[point]), parsed.index, ShapeName(parsed), radius));
      }
      world.obstacles.push_back(box);
    }
  }
}

}  // namespace

sim::WorldDef LoadScenarioText(std::string_view text, std::string_view file_name, const LoadOptions& options) {
  Document doc;
  doc.file = std::string(file_name);
  CheckText(text, doc.file);
  doc.root = ParseYaml(std::string(text), {}, [&](const YAML::Mark& mark) {
    if (mark.line < 0) return Location{doc.file, 1, 1};
    return Location{doc.file, mark.line + 1, mark.column + 1};
  });
  if (doc.root.IsNull() || !doc.root.IsDefined()) {
    throw ScenarioError(doc.file, 1, 1, "", "empty scenario: it needs at least format, arena, swarm and mission");
  }
  if (!doc.root.IsMap()) {
    doc.FailNode({}, doc.root,
                 fmt::format("a scenario is a mapping of keys (format: triflock/1, ...), not {}", Kind(doc.root)));
  }
  for (const std::string& text_override : options.overrides) ApplyOverride(doc, text_override);

  ParseState state;
  Parser parser(doc, state);
  sim::WorldDef world;
  world.name = std::filesystem::path(std::string(file_name)).stem().string();
  // the format first: a file of another version fails on that, not on its keys
  {
    const Path key{"format"};
    const YAML::Node& root = doc.root;
    auto entry = std::find_if(root.begin(), root.end(), [](const auto& pair) {
      return pair.first.IsScalar() && pair.first.Scalar() == "format";
    });
    if (entry == root.end()) doc.Fail(key, doc.Locate({}, root, false), "required key missing (format: triflock/1)");
    if (entry->second.IsNull()) doc.FailNode(key, entry->first, "missing value (format: triflock/1)", true);
    fields::FormatVersion format;
    parser.Read(key, entry->second, format);
  }
  parser.Struct({}, doc.root, world);
  if (options.seed) world.seed = *options.seed;
  Resolve(doc, state, world);
  return world;
}

sim::WorldDef LoadScenarioFile(const std::filesystem::path& path, const LoadOptions& options) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw ScenarioError(path.string(), 0, 0, "", "cannot read the file: it is a directory");
  }
  // an oversized file is refused unread; one that does not say its size
  // (a pipe, /dev/zero) is read only up to the limit
  const auto size = std::filesystem::is_regular_file(path, error) ? std::filesystem::file_size(path, error) : 0;
  if (!error && size > kMaxScenarioBytes) {
    throw ScenarioError(path.string(), 1, 1, "",
                        fmt::format("the file is {} bytes; a scenario is at most {} MiB", size, kMaxScenarioBytes >> 20));
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    throw ScenarioError(path.string(), 0, 0, "", fmt::format("cannot read the file: {}", std::strerror(errno)));
  }
  std::string content;
  content.reserve(static_cast<std::size_t>(std::min<std::uintmax_t>(size, kMaxScenarioBytes)) + 1);
  std::vector<char> chunk(std::size_t{1} << 16);
  while (stream && content.size() <= kMaxScenarioBytes) {
    stream.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    content.append(chunk.data(), static_cast<std::size_t>(stream.gcount()));
  }
  if (stream.bad()) throw ScenarioError(path.string(), 0, 0, "", "cannot read the file");
  return LoadScenarioText(content, path.string(), options);
}

}  // namespace triflock::scenario
