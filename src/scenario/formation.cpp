// swarm.formation (docs/scenario-format.md, "Swarm"): `lattice`, or a list of
// {leader, side} for UAVs 1..count-1 that must form a tree rooted at UAV 0.
#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <vector>

#include "resolve.hpp"
#include "triflock/core/formation.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::scenario::detail {

namespace {

const Path kFormation{"swarm", "formation"};

// the first fault of the tree (core::CheckFormationTree), said at the entry that has it
void CheckTree(const Document& doc, const std::vector<core::FormationLink>& links) {
  const auto count = static_cast<std::int32_t>(links.size());
  std::vector<std::int32_t> scratch(links.size());
  const core::FormationCheck check = core::CheckFormationTree(count, links.data(), scratch.data());
  const auto entry = [](std::int32_t uav) { return Item(kFormation, static_cast<std::size_t>(uav) - 1); };
  const std::int32_t uav = check.uav;
  switch (check.fault) {
    case core::FormationFault::kNone: return;
    case core::FormationFault::kNoRoot: doc.FailAt(kFormation, "is not a tree rooted at UAV 0");
    case core::FormationFault::kLeaderOutOfRange:
      doc.FailAt(Child(entry(uav), "leader"), fmt::format("UAV {} is not in the swarm (count {})", check.other, count));
    case core::FormationFault::kSelfLead:
      doc.FailAt(Child(entry(uav), "leader"), fmt::format("UAV {} cannot lead itself", uav));
    case core::FormationFault::kSideTaken: {
      const core::FormationLink link = links[static_cast<std::size_t>(uav)];
      doc.FailAt(Child(entry(uav), "side"), fmt::format("UAV {} already has a {} follower (UAV {})", link.leader,
                                                        link.side == core::Side::kLeft ? "left" : "right", check.other));
    }
    case core::FormationFault::kCycle: {
      const auto leader = [&](std::int32_t id) { return links[static_cast<std::size_t>(id)].leader; };
      std::string cycle = fmt::format("{}", uav);
      std::int32_t next = leader(uav);
      for (int shown = 0; next != uav && shown < 8; ++shown, next = leader(next)) cycle += fmt::format(" -> {}", next);
      cycle += next == uav ? fmt::format(" -> {}", uav) : " -> ...";
      doc.FailAt(Child(entry(uav), "leader"),
                 fmt::format("not a tree: the leaders of UAV {} go round in a cycle ({}) and never reach UAV 0", uav, cycle));
    }
  }
}

}  // namespace

void ResolveFormation(const Document& doc, bool lattice, sim::WorldDef& world) {
  const std::int32_t count = world.swarm.count;
  if (lattice) {
    world.swarm.formation.clear();
  } else if (world.swarm.formation.size() != static_cast<std::size_t>(count) - 1) {
    doc.FailAt(kFormation, fmt::format("lists {} entries; a swarm of {} needs {} (UAVs 1..{})",
                                       world.swarm.formation.size(), count, count - 1, count - 1));
  }
  const std::vector<core::FormationLink> links = sim::FormationLinks(world.swarm);
  CheckTree(doc, links);
  if (lattice) world.swarm.formation.assign(links.begin() + 1, links.end());
}

}  // namespace triflock::scenario::detail
