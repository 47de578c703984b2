#pragma once
// What port detection found on one port, as the Devices panel lists it. A plain value, so the widgets
// need not know the probe (core/devices/port_detector.h fills it, through the workstation).
#include <QString>
#include <QtGlobal>

namespace slamr {

enum class DetectedKind {
  Laser,         // a URG answered VV
  Base,          // a Pioneer answered the SYNC handshake, or streams SIPs
  Rfid,          // an ID-12 sent a tag frame
  Silent,        // opened, not one byte: maybe the ID-12 with no tag in range
  Unrecognised,  // it sent bytes, none of them a known answer
  Unavailable,   // could not be opened (missing, busy, no permission)
  InUse,         // one of our devices is connected to it: not probed
};

struct DetectedPort {
  QString port;
  DetectedKind kind = DetectedKind::Silent;
  QString model;      // "URG-04LX", "P3-AT"
  QString serial;     // the URG's serial number
  QString detail;     // the reader's tag, the reason it could not be opened, the device using it
  int baud_rate = 0;  // the rate it answered at
  quint64 bytes_heard = 0;
  // Silent only: no reader was found elsewhere, so this may be it (once the reader is known, silence is just that).
  bool maybe_reader = true;
};

}  // namespace slamr
