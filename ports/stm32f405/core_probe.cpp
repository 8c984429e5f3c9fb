// What the controller core adds to a firmware's flash (docs/firmware.md,
// "Sizes"): a firmware holding only what a flight needs of the core, its
// decision path (ControllerInit, ControllerStep) and the radio's messages
// (EncodeMessage, DecodeMessage), built twice, with TRIFLOCK_PROBE_CORE and
// without. The difference of the two images' flash is the core's code and
// constants and the library routines it pulls in. (The set-up,
// DeriveControllerParams and the formation plan, computes the parameters in
// double on the ground and is not part of it: docs/onboard.md.)
// Never run; tools/firmware.sh only sizes it.
#include <cstdint>

#include "triflock/core/controller.hpp"
#include "triflock/core/message.hpp"

// (volatile: the compiler cannot know what the calls get, so it keeps them whole)
extern "C" void* volatile triflock_probe_sink;
void* volatile triflock_probe_sink = nullptr;

int main() {
#ifdef TRIFLOCK_PROBE_CORE
  using namespace triflock::core;
  const auto& params = *static_cast<const ControllerParams*>(triflock_probe_sink);
  auto* state = static_cast<ControllerState*>(triflock_probe_sink);
  ControllerInit(params, Vec3{}, state);
  ControllerStep(params, state, *static_cast<const ControllerInput*>(triflock_probe_sink),
                 static_cast<ControllerOutput*>(triflock_probe_sink));
  Message message;
  auto* bytes = static_cast<std::uint8_t*>(triflock_probe_sink);
  if (DecodeMessage(bytes, kMessageBytes, &message)) EncodeMessage(message, bytes);
#endif
  return triflock_probe_sink != nullptr;
}
