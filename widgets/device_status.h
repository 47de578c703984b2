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
};

}  // namespace slamr
