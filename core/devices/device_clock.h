#pragma once
// The host clock that timestamps live measurements: seconds since the Unix epoch, as CARMEN's
// ipc_timestamp. A simulator running faster than real time (its time_scale) is matched by `time_scale`:
// host time then advances that many seconds per wall second, so recorded times follow the devices'.
#include <QElapsedTimer>

namespace slamr::devices {

class DeviceClock {
 public:
  explicit DeviceClock(double time_scale = 1.0);
  double now_s() const;
  // Wall-clock seconds for `host_s` seconds of this clock (timer periods under a time scale).
  double wallSeconds(double host_s) const { return host_s / m_time_scale; }

 private:
  double m_time_scale;
  double m_origin_s;
  QElapsedTimer m_elapsed;
};

}  // namespace slamr::devices
