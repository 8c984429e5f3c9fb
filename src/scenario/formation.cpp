// swarm.formation (docs/scenario-format.md, "Swarm"): `lattice`, or a list of
// {leader, side} for UAVs 1..count-1 that must form a tree rooted at UAV 0.
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "resolve.hpp"
#include "triflock/core/formation.hpp"

namespace triflock::scenario::detail {

namespace {

const Path kFormation{"swarm", "formation"};

// each leader is in the swarm, is not its own, and has at most one follower per side
void CheckLeaders(const Document& doc, const std::vector<core::FormationLink>& links) {
  const auto count = static_cast<std::int32_t>(links.size());
  std::vector<std::int32_t> follower(2 * links.size(), -1);  // [leader * 2 + side]
  for (std::int32_t uav = 1; uav < count; ++uav) {
    const core::FormationLink link = links[static_cast<std::size_t>(uav)];
    const Path entry = Item(kFormation, static_cast<std::size_t>(uav) - 1);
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
}

// every chain of leaders must reach UAV 0: walk each chain once
void CheckRooted(const Document& doc, const std::vector<core::FormationLink>& links) {
  const auto count = static_cast<std::int32_t>(links.size());
  const auto leader = [&](std::int32_t uav) { return links[static_cast<std::size_t>(uav)].leader; };
  std::vector<std::int32_t> walk(links.size(), 0);  // 0 unseen, -1 rooted, else walk id
  walk[0] = -1;
  for (std::int32_t uav = 1; uav < count; ++uav) {
    std::int32_t at = uav;
    while (walk[static_cast<std::size_t>(at)] == 0) {
      walk[static_cast<std::size_t>(at)] = uav;
      at = leader(at);
    }
    if (walk[static_cast<std::size_t>(at)] == uav) {  // came back to this walk: a cycle through `at`
      std::string cycle = fmt::format("{}", at);
      std::int32_t next = leader(at);
      for (int shown = 0; next != at && shown < 8; ++shown, next = leader(next)) cycle += fmt::format(" -> {}", next);
      cycle += next == at ? fmt::format(" -> {}", at) : " -> ...";
      doc.FailAt(
          Child(Item(kFormation, static_cast<std::size_t>(at) - 1), "leader"),
          fmt::format("not a tree: the leaders of UAV {} go round in a cycle ({}) and never reach UAV 0", at, cycle));
    }
    for (at = uav; walk[static_cast<std::size_t>(at)] == uav; at = leader(at)) walk[static_cast<std::size_t>(at)] = -1;
  }
}

}  // namespace

void ResolveFormation(const Document& doc, bool lattice, sim::WorldDef& world) {
  const std::int32_t count = world.swarm.count;
  std::vector<core::FormationLink> links(static_cast<std::size_t>(count));
  if (lattice) {
    core::LatticeFormation(count, links.data());
    world.swarm.formation.assign(links.begin() + 1, links.end());
  } else {
    const auto& listed = world.swarm.formation;
    if (listed.size() != static_cast<std::size_t>(count) - 1) {
      doc.FailAt(kFormation, fmt::format("lists {} entries; a swarm of {} needs {} (UAVs 1..{})", listed.size(), count,
                                         count - 1, count - 1));
    }
    links[0] = {-1, core::Side::kLeft};
    std::copy(listed.begin(), listed.end(), links.begin() + 1);
    CheckLeaders(doc, links);
    CheckRooted(doc, links);
  }
  std::vector<std::int32_t> scratch(static_cast<std::size_t>(count));
  if (!core::IsFormationTree(count, links.data(), scratch.data())) doc.FailAt(kFormation, "is not a tree rooted at UAV 0");
}

}  // namespace triflock::scenario::detail
