// The smoke flight of smoke_checks.cpp on the host (tools/firmware.sh builds it with g++): prints
// the digest of the outputs, which must equal the one the firmware prints under qemu (the same
// sources, the same IEEE doubles, no contraction into fused multiply-adds).
#include <cstdio>

#include "smoke_checks.hpp"

int main() {
  const triflock::port::SmokeResult r = triflock::port::RunSmoke();
  std::printf("smoke:   digest of the outputs %08x\n", static_cast<unsigned>(r.digest));
  if (r.failed != nullptr) {
    std::printf("smoke: FAILED: %s (tick %d)\n", r.failed, static_cast<int>(r.failed_tick));
    return 1;
  }
  std::printf("smoke: ok\n");
  return 0;
}
