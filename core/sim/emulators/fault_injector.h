#pragma once
// Damages an outgoing byte stream on purpose (tests of the drivers' resynchronisation): flips bytes at
// random and slips bursts of random garbage in front of writes. Deterministic for a fixed seed. Each
// apply() is one frame (the emulators write one reply, scan, SIP or tag frame at a time), so what it did
// to that frame is known: tests compare it with what the driver decoded.
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

#include "core/sim/emulators/frame_fate.h"
#include "core/sim/emulators/sim_device_server.h"

namespace slamr::sim {

class FaultInjector {
 public:
  FaultInjector(const FaultOptions& options, std::uint64_t seed);

  void setOptions(const FaultOptions& options) { m_options = options; }
  const FaultOptions& options() const { return m_options; }
  bool active() const { return m_options.corrupt_fraction > 0.0 || m_options.garbage_probability > 0.0; }

  // The bytes as they will go out: possibly preceded by garbage, some replaced by other values.
  std::string apply(std::string_view bytes);
  FrameFate lastFate() const { return m_last_fate; }

  std::uint64_t corruptedBytes() const { return m_corrupted; }
  std::uint64_t garbageBytes() const { return m_garbage; }

 private:
  FaultOptions m_options;
  std::mt19937_64 m_rng;
  std::uint64_t m_corrupted = 0;
  std::uint64_t m_garbage = 0;
  FrameFate m_last_fate = FrameFate::Intact;
};

}  // namespace slamr::sim
