#pragma once
// What every driver reports about its link: a state (with a signal on change) and statistics.
#include <cstdint>
#include <string_view>

#include <QMetaType>

namespace slamr::devices {

enum class DeviceState {
  Disconnected,  // not started, or stopped by the user
  Connecting,    // port open (or being opened), handshake in progress
  Streaming,     // measurements flowing
  Error,         // the link failed; a retry is scheduled while the driver runs
};

std::string_view deviceStateName(DeviceState state);

struct DeviceStatistics {
  std::uint64_t frames_good = 0;    // messages decoded (scans, tag frames, SIPs, replies)
  std::uint64_t frames_bad = 0;     // messages rejected (checksum, malformed, overflow)
  std::uint64_t skipped_bytes = 0;  // bytes discarded between messages
  std::uint64_t measurements = 0;   // scans / tag reads / odometry readings emitted
  std::uint64_t reconnects = 0;     // times the link was reopened after a failure
  double rate_hz = 0.0;             // measurements per second over the last few seconds
  bool has_device_clock = false;    // measurements are stamped by the device's clock, not by arrival
  double clock_offset_s = 0.0;      // host − device clock (device_time_filter.h)
  double jitter_rms_s = 0.0;        // arrival − stamped time over the last seconds
  double jitter_max_s = 0.0;
};

}  // namespace slamr::devices

Q_DECLARE_METATYPE(slamr::devices::DeviceState)
Q_DECLARE_METATYPE(slamr::devices::DeviceStatistics)
