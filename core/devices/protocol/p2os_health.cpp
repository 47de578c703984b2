#include "core/devices/protocol/p2os_health.h"

namespace slamr::p2os {

BaseHealth baseHealth(const StandardSip& sip, double low_battery_v) {
  BaseHealth health;
  health.battery_v = sip.battery_x10 != 0 ? sip.battery_x10 * 0.1 : batteryVolts(sip.battery_dv);
  health.left_stall = sip.leftStall();
  health.right_stall = sip.rightStall();
  health.low_battery = health.battery_v > 0.0 && health.battery_v < low_battery_v;
  return health;
}

}  // namespace slamr::p2os
