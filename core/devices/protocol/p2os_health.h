#pragma once
// The base's health as an operator reads it: battery voltage and which wheel stalls, from a standard SIP.
// Pure: no I/O, no Qt.
#include "core/devices/protocol/p2os.h"

namespace slamr::p2os {

// A Pioneer's 12 V lead-acid pack wants charging below about 11.5 V (the vendor's manual); the firmware
// itself shuts down near 11 V, so the warning comes while there is still time to drive home.
inline constexpr double kLowBattery_v = 11.5;

struct BaseHealth {
  double battery_v = 0.0;  // 0 when the SIP carries no reading
  bool left_stall = false;
  bool right_stall = false;
  bool low_battery = false;  // battery_v known and below the threshold

  bool stalled() const { return left_stall || right_stall; }
  bool operator==(const BaseHealth&) const = default;
};

// BATTERYX10 when the firmware sends it (16 bits: no 25.5 V ceiling), else BATTERY.
BaseHealth baseHealth(const StandardSip& sip, double low_battery_v = kLowBattery_v);

}  // namespace slamr::p2os
