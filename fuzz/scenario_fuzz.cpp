// libFuzzer target over the scenario loader (tools/fuzz-smoke.sh runs it).
//
// Any input either loads or throws scenario::ScenarioError; another exception,
// a crash, a sanitizer report, a leak or a hang is a finding. A scenario that
// loads must also write a resolved scenario that loads back and writes the
// same bytes again (the round trip of docs/scenario-format.md).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "triflock/scenario/scenario.hpp"

namespace {

[[noreturn]] void Finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scenario_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace scenario = triflock::scenario;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  triflock::sim::WorldDef world;
  try {
    world = scenario::LoadScenarioText(text, "fuzz.yaml");
  } catch (const scenario::ScenarioError& error) {
    if (error.line < 1 || error.column < 1) Finding("an error without a position", error.what());
    return 0;
  }
  // a huge world (a lattice of millions) is valid, but its round trip is for the tests, not for every input
  if (world.swarm.count > 20000 || world.obstacles.size() > 20000) return 0;
  const std::string resolved = scenario::ResolvedYaml(world);
  try {
    const triflock::sim::WorldDef again = scenario::LoadScenarioText(resolved, "resolved.yaml");
    if (scenario::ResolvedYaml(again) != resolved) Finding("the resolved scenario is not a fixed point", resolved);
  } catch (const scenario::ScenarioError& error) {
    Finding("the resolved scenario does not load back", std::string(error.what()) + "\n" + resolved);
  }
  return 0;
}
