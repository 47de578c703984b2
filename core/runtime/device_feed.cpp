#include "core/runtime/device_feed.h"

#include "core/devices/device_hub.h"
#include "core/runtime/slam_worker.h"

namespace slamr {

void feedWorkerFromHub(devices::DeviceHub& hub, SlamWorker& worker, const MeasurementTap& tap) {
  constexpr auto direct = Qt::DirectConnection;  // runs on the device thread: both ends are thread-safe
  SlamWorker* w = &worker;
  if (auto* laser = hub.laser()) {
    QObject::connect(laser, &devices::HokuyoDriver::scanReceived, laser, [tap, w](const LaserScan& scan) {
      if (tap) tap(scan);
      w->submit(scan);
    }, direct);
  }
  if (auto* rfid = hub.rfid()) {
    QObject::connect(rfid, &devices::Id12Driver::tagRead, rfid, [tap, w](const TagRead& read) {
      if (tap) tap(read);
      w->submit(read);
    }, direct);
  }
  if (auto* base = hub.base()) {
    QObject::connect(base, &devices::PioneerDriver::odometryReceived, base, [tap, w](const OdometryReading& o) {
      if (tap) tap(o);
      w->submit(o);
    }, direct);
  }
}

}  // namespace slamr
