#pragma once
// What fault injection did to one outgoing frame (core/sim/emulators/fault_injector.h).
#include <cstdint>

namespace slamr::sim {

enum class FrameFate : std::uint8_t {
  Intact,        // sent unchanged, nothing in front
  AfterGarbage,  // sent unchanged, but a burst of garbage went out just before it
  Corrupted,     // at least one of its bytes was changed
};

}  // namespace slamr::sim
