#pragma once
// What a device panel shows about one device. The drivers fill it from their own statistics;
// it is a plain value so the panel does not depend on any driver.
#include <QString>
#include <QtGlobal>

namespace slamr {

enum class DeviceState { Disconnected, Connecting, Connected, Error };

struct DeviceStatus {
  DeviceState state = DeviceState::Disconnected;
  QString port;                 // the port in use, e.g. /dev/ttyACM0 or a simulator's /dev/pts/N
  int baud_rate = 0;
  double message_rate_hz = 0.0; // scans, tag reads or SIP packets per second
  quint64 messages = 0;
  quint64 checksum_errors = 0;
  quint64 dropped_bytes = 0;
  quint64 reconnects = 0;
  bool has_device_clock = false;  // stamped by the device's own clock
  double clock_offset_s = 0.0;    // host − device clock
  double jitter_rms_ms = 0.0;     // arrival jitter the device clock took out
  double jitter_max_ms = 0.0;
  QString last_error;           // empty when none
  // Link health, kept by whoever owns the driver (the drivers' state plus their frame counters).
  bool was_up = false;     // it streamed at least once since Connect
  bool lost = false;       // it was up, then the link failed; cleared when it streams again
  bool receiving = false;  // measurements arrived since the previous statistics (about a second)
  // The base only (has_base_health): the SIP's battery and stall flags.
  bool has_base_health = false;
  double battery_v = 0.0;  // 0: the robot does not report it
  bool low_battery = false;
  bool left_stall = false;
  bool right_stall = false;
};

}  // namespace slamr
