// Loading scenario format 1 (docs/scenario-format.md): the file, then the
// text checks and YAML parsing (yaml_text.cpp), the --set overrides
// (overrides.cpp), the field lists (parse.cpp), and the checks that span
// several keys: here those between settings, the formation (formation.cpp),
// and starts, goals and obstacles (placement.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <unordered_map>
#include <vector>

#include "document.hpp"
#include "parse.hpp"
#include "resolve.hpp"
#include "triflock/scenario/fields.hpp"
#include "triflock/scenario/scenario.hpp"
#include "yaml_text.hpp"

namespace triflock::scenario {

using namespace detail;

namespace {

// A rule between keys `a` and `b` is broken: the error names `a` if the file
// (or a --set) gives it or does not give `b`, else `b`.
[[noreturn]] void Blame(const Document& doc, const Path& a, const std::string& about_a, const Path& b,
                        const std::string& about_b) {
  if (doc.Has(a) || !doc.Has(b)) doc.FailAt(a, about_a);
  doc.FailAt(b, about_b);
}

// The rules between settings: arena, steps, sensors against spacing, planner.
void CheckSettings(const Document& doc, const sim::WorldDef& world) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!(world.arena.max[axis] > world.arena.min[axis])) {
      doc.FailAt({"arena", "max"}, fmt::format("must exceed arena.min on every axis ({}: {} <= {})", "xyz"[axis],
                                               world.arena.max[axis], world.arena.min[axis]));
    }
  }
  const double steps = world.sim.max_time / world.sim.dt;
  if (!(steps <= fields::kMaxSteps)) {
    const std::string message =
        fmt::format("max_time / dt = {:.4g} steps; at most {:.0e} are allowed", steps, fields::kMaxSteps);
    Blame(doc, {"sim", "max_time"}, message, {"sim", "dt"}, message);
  }
  // Definition 3: followers' sensors must not see each other in formation
  if (!(world.swarm.spacing > world.sensors.range)) {
    Blame(doc, {"swarm", "spacing"}, fmt::format("must exceed sensors.range ({})", world.sensors.range),
          {"sensors", "range"}, fmt::format("must be less than swarm.spacing ({})", world.swarm.spacing));
  }
  // a goal off the lattice is reached within accuracy only if accuracy >= step / 2
  if (!(world.planner.accuracy >= world.planner.step / 2)) {
    Blame(doc, {"planner", "accuracy"},
          fmt::format("must be at least planner.step / 2 ({}) so that a goal off the lattice is reachable",
                      world.planner.step / 2),
          {"planner", "step"},
          fmt::format("must be at most 2 * planner.accuracy ({}) so that a goal off the lattice is reachable",
                      2 * world.planner.accuracy));
  }
}

// Each entry of `entries` (at `path`) names a UAV of the swarm, and no UAV
// twice; `again(first)` says what the first entry of a repeated UAV gave it.
template <class Entry, class Again>
void CheckUavEntries(const Document& doc, const std::vector<Entry>& entries, const Path& path, std::int32_t count,
                     const Again& again) {
  std::unordered_map<std::int32_t, std::size_t> seen;
  for (std::size_t j = 0; j < entries.size(); ++j) {
    const std::int32_t uav = entries[j].uav;
    const Path entry = Child(Item(path, j), "uav");
    if (uav >= count) doc.FailAt(entry, fmt::format("UAV {} is not in the swarm (count {})", uav, count));
    const auto [it, fresh] = seen.emplace(uav, j);
    if (!fresh) doc.FailAt(entry, fmt::format("UAV {} {}", uav, again(it->second)));
  }
}

// Cross-key checks, the formation, starts and goals, and the obstacles.
void Resolve(const Document& doc, const ParseState& state, sim::WorldDef& world) {
  CheckSettings(doc, world);
  // mission: goal or waypoints
  const bool has_goal = doc.Has({"mission", "goal"});
  const bool has_waypoints = doc.Has({"mission", "waypoints"});
  if (has_goal && has_waypoints) doc.FailAt({"mission", "waypoints"}, "give either goal or waypoints, not both");
  if (!has_goal && !has_waypoints) doc.FailAt({"mission"}, "needs `goal` or `waypoints`");

  // a huge lattice that cannot fit in the arena fails here, from its extent,
  // before millions of slots are computed one by one (an absurd count)
  const std::int32_t count = world.swarm.count;
  if (state.lattice && world.swarm.starts.empty() && count > kQuickLatticeCheck) CheckLatticeFits(doc, world);

  ResolveFormation(doc, state.lattice, world);
  if (!world.swarm.starts.empty() && world.swarm.starts.size() != static_cast<std::size_t>(count)) {
    doc.FailAt({"swarm", "starts"},
               fmt::format("lists {} positions; swarm.count is {}", world.swarm.starts.size(), count));
  }
  CheckUavEntries(doc, world.mission.individual, {"mission", "individual"}, count, [](std::size_t first) {
    return fmt::format("already has an individual goal (mission.individual[{}])", first);
  });
  // each UAV of the swarm fails at most once
  const auto& failures = world.faults.uav_failures;
  CheckUavEntries(doc, failures, {"faults", "uav_failures"}, count, [&](std::size_t first) {
    return fmt::format("already fails at t = {} s (faults.uav_failures[{}])", failures[first].at, first);
  });
  PlaceStartsAndObstacles(doc, state, has_goal, world);
}

}  // namespace

sim::WorldDef LoadScenarioText(std::string_view text, std::string_view file_name, const LoadOptions& options) {
  Document doc;
  doc.file = std::string(file_name);
  CheckText(text, doc.file);
  doc.root = ParseYaml(std::string(text), {}, doc.file, 0);
  if (doc.root.IsNull() || !doc.root.IsDefined()) {
    throw ScenarioError(doc.file, 1, 1, "", "empty scenario: it needs at least format, arena, swarm and mission");
  }
  if (!doc.root.IsMap()) {
    doc.FailNode({}, doc.root,
                 fmt::format("a scenario is a mapping of keys (format: triflock/1, ...), not {}", Kind(doc.root)));
  }
  for (const std::string& text_override : options.overrides) ApplyOverride(doc, text_override);

  ParseState state;
  sim::WorldDef world;
  world.name = std::filesystem::path(std::string(file_name)).stem().string();
  ParseWorld(doc, state, world);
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
