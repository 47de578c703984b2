#include "core/devices/device_hub.h"

namespace slamr::devices {
namespace {

QString qs(const std::string& text) { return QString::fromStdString(text); }

// "laser: URG-04LX(Hokuyo Automatic Co.,Ltd.), firmware 3.3.00, 682 steps, 20-5600 mm" once the PP reply is in.
QString describeLaser(const scip2::VersionInfo& version, const scip2::SensorParameters& p) {
  QString text = QStringLiteral("laser: %1").arg(qs(p.model));
  if (!version.firmware.empty()) text += QStringLiteral(", firmware %1").arg(qs(version.firmware));
  return text + QStringLiteral(", %1 steps, %2-%3 mm").arg(p.amax - p.amin + 1).arg(p.dmin_mm).arg(p.dmax_mm);
}

// "base: Pioneer P3AT-SH "SimP3AT"" once the SYNC2 echo is in.
QString describeBase(const p2os::RobotIdentity& identity) {
  return QStringLiteral("base: %1 %2 \"%3\"").arg(qs(identity.robot_class), qs(identity.subclass), qs(identity.name));
}

}  // namespace

void registerDeviceMetaTypes() {
  static const bool once = [] {
    qRegisterMetaType<slamr::LaserScan>("slamr::LaserScan");
    qRegisterMetaType<slamr::OdometryReading>("slamr::OdometryReading");
    qRegisterMetaType<slamr::TagRead>("slamr::TagRead");
    qRegisterMetaType<slamr::devices::DeviceState>("slamr::devices::DeviceState");
    qRegisterMetaType<slamr::devices::DeviceStatistics>("slamr::devices::DeviceStatistics");
    qRegisterMetaType<slamr::scip2::SensorParameters>("slamr::scip2::SensorParameters");
    qRegisterMetaType<slamr::p2os::RobotIdentity>("slamr::p2os::RobotIdentity");
    qRegisterMetaType<slamr::p2os::BaseHealth>("slamr::p2os::BaseHealth");
    return true;
  }();
  (void)once;
}

DeviceHub::DeviceHub(DeviceHubOptions options, QObject* parent)
    : QObject(parent), m_clock(options.time_scale) {
  registerDeviceMetaTypes();
  m_thread.setObjectName(QStringLiteral("slamr-devices"));
  if (options.laser) {
    m_laser = std::make_unique<HokuyoDriver>(*options.laser);
    // On the device thread, where version() is safe to read; the text reaches the log like the driver's own.
    HokuyoDriver* laser = m_laser.get();
    connect(laser, &HokuyoDriver::parametersRead, laser, [laser](const scip2::SensorParameters& parameters) {
      emit laser->logMessage(describeLaser(laser->version(), parameters));
    });
    wire(m_laser.get());
  }
  if (options.rfid) {
    m_rfid = std::make_unique<Id12Driver>(*options.rfid);
    wire(m_rfid.get());
  }
  if (options.base) {
    m_base = std::make_unique<PioneerDriver>(*options.base);
    PioneerDriver* base = m_base.get();
    connect(base, &PioneerDriver::identified, base,
            [base](const p2os::RobotIdentity& identity) { emit base->logMessage(describeBase(identity)); });
    connect(base, &PioneerDriver::healthChanged, this, &DeviceHub::baseHealthChanged, Qt::QueuedConnection);
    wire(m_base.get());
  }
}

DeviceHub::~DeviceHub() { stop(); }

void DeviceHub::wire(DeviceDriver* driver) {
  driver->setClock(m_clock);
  driver->moveToThread(&m_thread);
  const QString name = driver->deviceName();
  connect(driver, &DeviceDriver::stateChanged, this,
          [this, name](DeviceState state) { emit deviceStateChanged(name, state); }, Qt::QueuedConnection);
  connect(driver, &DeviceDriver::statisticsUpdated, this,
          [this, name](const DeviceStatistics& s) { emit statisticsUpdated(name, s); }, Qt::QueuedConnection);
  connect(driver, &DeviceDriver::errorOccurred, this, &DeviceHub::deviceError, Qt::QueuedConnection);
  connect(driver, &DeviceDriver::logMessage, this, &DeviceHub::logMessage, Qt::QueuedConnection);
}

void DeviceHub::start() {
  if (m_started) return;
  m_started = true;
  m_thread.start();
  for (DeviceDriver* d : {static_cast<DeviceDriver*>(m_laser.get()), static_cast<DeviceDriver*>(m_rfid.get()),
                          static_cast<DeviceDriver*>(m_base.get())}) {
    if (d) QMetaObject::invokeMethod(d, &DeviceDriver::connectDevice, Qt::QueuedConnection);
  }
}

void DeviceHub::stop() {
  if (!m_started) return;
  m_started = false;
  for (DeviceDriver* d : {static_cast<DeviceDriver*>(m_laser.get()), static_cast<DeviceDriver*>(m_rfid.get()),
                          static_cast<DeviceDriver*>(m_base.get())}) {
    if (d) QMetaObject::invokeMethod(d, &DeviceDriver::disconnectDevice, Qt::BlockingQueuedConnection);
  }
  m_thread.quit();
  m_thread.wait();
}

template <typename F>
void DeviceHub::onBase(F&& f) {
  if (m_base) QMetaObject::invokeMethod(m_base.get(), std::forward<F>(f), Qt::QueuedConnection);
}

void DeviceHub::setVelocity(double linear_mps, double angular_radps) {
  onBase([base = m_base.get(), linear_mps, angular_radps] { base->setVelocity(linear_mps, angular_radps); });
}

void DeviceHub::stopRobot() {
  onBase([base = m_base.get()] { base->stop(); });
}

void DeviceHub::emergencyStop() {
  onBase([base = m_base.get()] { base->emergencyStop(); });
}

}  // namespace slamr::devices
