// Parsing by the field lists of fields.hpp (docs/scenario-format.md): each
// value's type and constraints, unknown and duplicate keys, and the obstacle
// shapes as written.
#include "parse.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "scalars.hpp"
#include "triflock/scenario/fields.hpp"
#include "triflock/scenario/scenario.hpp"

namespace triflock::scenario::detail {

namespace {

using Vec3 = core::Vec3d;  // the world in double; the core in float (core::Vec3d)
using fields::Fields;
using fields::kHas;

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

constexpr const char* kShapeNames[] = {"box", "wall", "table", "pillar", "forest"};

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
    out = NumberScalar(doc_, path, node);
    Check(path, node, out, tags...);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::int32_t& out, const Tags&... tags) {
    const std::int64_t value = IntegerScalar(doc_, path, node);
    Check(path, node, value, tags...);
    if (value < std::numeric_limits<std::int32_t>::min() || value > std::numeric_limits<std::int32_t>::max()) {
      doc_.FailNode(path, node, fmt::format("integer out of range (got {})", value));
    }
    out = static_cast<std::int32_t>(value);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::uint64_t& out, const Tags&...) {
    out = UnsignedScalar(doc_, path, node);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::optional<std::uint64_t>& out, const Tags&...) {
    out = UnsignedScalar(doc_, path, node);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::optional<double>& out, const Tags&... tags) {
    double value = 0;
    Read(path, node, value, tags...);
    out = value;
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, sim::SwarmAlgorithm& out, const Tags&...) {
    const std::string text = StringScalar(doc_, path, node);
    std::string names;
    for (int k = 0; k < sim::kSwarmAlgorithmCount; ++k) {
      if (text == sim::kSwarmAlgorithmNames[k]) {
        out = static_cast<sim::SwarmAlgorithm>(k);
        return;
      }
      names += fmt::format("{}{}", k == 0 ? "" : (k + 1 == sim::kSwarmAlgorithmCount ? " or " : ", "),
                           sim::kSwarmAlgorithmNames[k]);
    }
    doc_.FailNode(path, node, fmt::format("unknown algorithm (expected {}), got {}", names, Kind(node)));
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, bool& out, const Tags&...) {
    out = BoolScalar(doc_, path, node);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, std::string& out, const Tags&...) {
    out = StringScalar(doc_, path, node);
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, fields::FormatVersion&, const Tags&...) {
    const std::string text = StringScalar(doc_, path, node);
    if (text != kFormatVersion) {
      doc_.FailNode(path, node, fmt::format("unsupported format \"{}\"; this version reads {}", text, kFormatVersion));
    }
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, core::Side& out, const Tags&...) {
    const std::string text = StringScalar(doc_, path, node);
    if (text == "left") {
      out = core::Side::kLeft;
    } else if (text == "right") {
      out = core::Side::kRight;
    } else {
      doc_.FailNode(path, node, fmt::format("expected left or right, got {}", Kind(node)));
    }
  }

  template <class... Tags>
  void Read(const Path& path, const YAML::Node& node, sim::TrajectoryFormat& out, const Tags&...) {
    const std::string text = StringScalar(doc_, path, node);
    if (text == "csv") {
      out = sim::TrajectoryFormat::kCsv;
    } else if (text == "hdf5") {
      out = sim::TrajectoryFormat::kHdf5;
    } else if (text == "none") {
      out = sim::TrajectoryFormat::kNone;
    } else {
      doc_.FailNode(path, node, fmt::format("expected csv, hdf5 or none, got {}", Kind(node)));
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
      out[i] = NumberScalar(doc_, item, element);
      Check(item, element, out[i], tags...);
    }
  }

  template <class Tag>
  void CheckLength(const Path&, const YAML::Node&, const Tag&) {}
  void CheckLength(const Path& path, const YAML::Node& node, const fields::MaxEntries& tag) {
    if (node.size() > tag.max) {
      doc_.FailNode(path, node, fmt::format("lists {} entries; at most {} are allowed ({})", node.size(), tag.max,
                                            tag.why));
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
  void List(const Path& path, const YAML::Node& node, std::vector<T>& out, const Tags&... tags) {
    if (!node.IsSequence()) doc_.FailNode(path, node, fmt::format("expected a list, got {}", Kind(node)));
    if constexpr (kHas<fields::NonEmpty, Tags...>) {
      if (node.size() == 0) doc_.FailNode(path, node, "must list at least one entry");
    }
    (CheckLength(path, node, tags), ...);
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

}  // namespace

const char* ShapeName(const ParsedShape& shape) { return kShapeNames[shape.shape.index()]; }

void ParseWorld(const Document& doc, ParseState& state, sim::WorldDef& world) {
  Parser parser(doc, state);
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
}

}  // namespace triflock::scenario::detail
