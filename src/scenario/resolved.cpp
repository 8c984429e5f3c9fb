// The resolved scenario (scenario.resolved.yaml).
#include <fmt/format.h>

#include <optional>

#include "triflock/scenario/fields.hpp"
#include "triflock/scenario/scenario.hpp"
#include "triflock/sim/baselines.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::scenario {

namespace {

using Vec3 = core::Vec3d;  // the world in double; the core in float (core::Vec3d)
using fields::Fields;
using fields::kHas;

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

// Writes one field list as YAML: sections as block mappings, values and list
// entries in flow style. Every double is printed shortest-round-trip by fmt.
class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}

  template <class T, class... Tags>
  void operator()(std::string_view key, T& value, const Tags&...) {
    if constexpr (kHas<fields::SingleWaypoint, Tags...>) {
      return;  // input only; the list it fills is written under its own key
    } else {
      if constexpr (IsOptional<T>::value) {
        if (!value) return;  // an algorithm parameter left to its scaled default (docs/baselines.md)
      }
      if constexpr (IsVector<T>::value && kHas<fields::OmitIfEmpty, Tags...>) {
        if (value.empty()) return;
      }
      if constexpr (kHas<fields::OmitIfDefault, Tags...>) {
        if (value == T{}) return;  // a run folder of the defaults keeps its bytes
      }
      if (flow_) {
        if (!first_) out_ += ", ";
        first_ = false;
        out_ += key;
        out_ += ": ";
        Inline(value);
        return;
      }
      out_.append(static_cast<std::size_t>(indent_), ' ');
      out_ += key;
      out_ += ':';
      if constexpr (fields::HasFields<T>) {
        out_ += '\n';
        indent_ += 2;
        Fields(*this, value);
        indent_ -= 2;
      } else if constexpr (IsVector<T>::value) {
        if (value.empty()) {
          out_ += " []\n";
          return;
        }
        out_ += '\n';
        for (auto& item : value) {
          out_.append(static_cast<std::size_t>(indent_) + 2, ' ');
          out_ += "- ";
          if constexpr (std::is_same_v<T, std::vector<sim::Box>>) out_ += "box: ";
          Inline(item);
          out_ += '\n';
        }
      } else {
        out_ += ' ';
        Inline(value);
        out_ += '\n';
      }
    }
  }

 private:
  void Inline(double v) { out_ += fmt::format("{}", v); }
  void Inline(bool v) { out_ += v ? "true" : "false"; }
  void Inline(const std::optional<double>& v) { Inline(*v); }
  void Inline(sim::SwarmAlgorithm algorithm) { out_ += sim::SwarmAlgorithmName(algorithm); }
  void Inline(std::int32_t v) { out_ += fmt::format("{}", v); }
  void Inline(std::uint64_t v) { out_ += fmt::format("{}", v); }
  void Inline(const fields::FormatVersion&) { out_ += kFormatVersion; }
  void Inline(core::Side side) { out_ += side == core::Side::kLeft ? "left" : "right"; }
  void Inline(sim::TrajectoryFormat format) {
    out_ += format == sim::TrajectoryFormat::kCsv ? "csv" : (format == sim::TrajectoryFormat::kHdf5 ? "hdf5" : "none");
  }
  void Inline(const Vec3& v) { out_ += fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }
  void Inline(const std::array<double, 3>& v) { out_ += fmt::format("[{}, {}, {}]", v[0], v[1], v[2]); }
  void Inline(const std::string& text) {
    // double-quoted, so any name reads back as the same string
    out_ += '"';
    for (const char c : text) {
      const auto byte = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (byte < 0x20 || byte == 0x7f) {
        out_ += fmt::format("\\x{:02x}", byte);
      } else {
        out_ += c;
      }
    }
    out_ += '"';
  }
  template <class T>
  void Inline(std::vector<T>& items) {
    out_ += '[';
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i > 0) out_ += ", ";
      Inline(items[i]);
    }
    out_ += ']';
  }
  template <class T>
  requires fields::HasFields<T>
  void Inline(T& value) {
    const bool was_flow = flow_;
    const bool was_first = first_;
    flow_ = true;
    first_ = true;
    out_ += '{';
    Fields(*this, value);
    out_ += '}';
    flow_ = was_flow;
    first_ = was_first;
  }

  std::string& out_;
  int indent_ = 0;
  bool flow_ = false;
  bool first_ = true;
};

}  // namespace

std::string ResolvedYaml(const sim::WorldDef& world) {
  std::string out = "# resolved scenario: every value used\n";
  Writer writer(out);
  const bool lattice = world.swarm.formation.empty() && world.swarm.count > 1;
  const bool baseline = world.swarm.algorithm != sim::SwarmAlgorithm::kEpbha;
  if (lattice || baseline) {
    sim::WorldDef copy = world;
    if (lattice) {
      // the lattice written out as its explicit list
      const auto links = sim::FormationLinks(copy.swarm);
      copy.swarm.formation.assign(links.begin() + 1, links.end());
    }
    // every parameter of the baseline flown, its scaled default where the scenario gave none
    if (baseline) copy.algorithms = sim::ResolvedAlgorithms(world);
    fields::Fields(writer, copy);
  } else {
    // the writer only reads; the field lists take mutable references for the parser's sake
    fields::Fields(writer, const_cast<sim::WorldDef&>(world));
  }
  return out;
}

}  // namespace triflock::scenario
