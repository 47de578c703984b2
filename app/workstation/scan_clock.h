#pragma once
// The clock the live scans are stamped on, read now: the laser's host clock (core/devices/device_clock.h, its
// time scale included), so that now − a scan's time_s is how old that scan is. Empty when no such clock is known
// (no laser connected, a replay's log times, tests): scans are then taken as of their own time.
#include <functional>

namespace slamr {

using ScanClock = std::function<double()>;  // seconds, on the clock of LaserScan::time_s; callable from any thread

}  // namespace slamr
