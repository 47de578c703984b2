#pragma once
// Owns the three drivers on one device thread and forwards their states, statistics, errors and log lines
// to the thread that created the hub (the GUI, or `slamr record`) through queued signals. Commands to
// the base are queued the other way. Any device may be left out. Measurements are not forwarded: they
// come out of the drivers' own signals on the device thread, so only a listener pays for a copy to its
// thread (connect to laser()/rfid()/base() with a receiver on that thread; the SLAM worker and the
// session recorder take them there directly: core/runtime/device_feed.h).
#include <memory>
#include <optional>

#include <QObject>
#include <QThread>

#include "core/devices/hokuyo_driver.h"
#include "core/devices/id12_driver.h"
#include "core/devices/pioneer_driver.h"

namespace slamr::devices {

struct DeviceHubOptions {
  std::optional<HokuyoOptions> laser;
  std::optional<Id12Options> rfid;
  std::optional<PioneerOptions> base;
  double time_scale = 1.0;  // see DeviceClock: >1 only against a simulator running faster than real time
};

// Registers the measurement and device types for queued connections (idempotent).
void registerDeviceMetaTypes();

class DeviceHub final : public QObject {
  Q_OBJECT

 public:
  explicit DeviceHub(DeviceHubOptions options, QObject* parent = nullptr);
  ~DeviceHub() override;  // stops the devices and the thread

  // Null when that device was left out. Connect to their signals; call their slots only queued.
  HokuyoDriver* laser() const { return m_laser.get(); }
  Id12Driver* rfid() const { return m_rfid.get(); }
  PioneerDriver* base() const { return m_base.get(); }
  const DeviceClock& clock() const { return m_clock; }

 public slots:
  void start();  // starts the thread and opens every device
  // Says goodbye to every device (stops the robot) and joins the thread. Blocks until done: call it
  // from the owner's thread when finishing, not on every frame.
  void stop();
  void setVelocity(double linear_mps, double angular_radps);
  void stopRobot();
  void emergencyStop();

 signals:
  void deviceStateChanged(const QString& device, slamr::devices::DeviceState state);
  void deviceError(const QString& message);
  void statisticsUpdated(const QString& device, const slamr::devices::DeviceStatistics& statistics);
  void logMessage(const QString& message);
  // The base's battery or stall flags changed (queued from the device thread).
  void baseHealthChanged(const slamr::p2os::BaseHealth& health);

 private:
  void wire(DeviceDriver* driver);
  template <typename F>
  void onBase(F&& f);

  DeviceClock m_clock;
  QThread m_thread;
  std::unique_ptr<HokuyoDriver> m_laser;
  std::unique_ptr<Id12Driver> m_rfid;
  std::unique_ptr<PioneerDriver> m_base;
  bool m_started = false;
};

}  // namespace slamr::devices
