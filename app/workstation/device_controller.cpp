#include "app/workstation/device_controller.h"

#include "core/devices/device_hub.h"
#include "core/runtime/device_feed.h"
#include "core/runtime/slam_worker.h"
#include "widgets/device_panel.h"
#include "widgets/teleop_pad.h"

namespace slamr {

DeviceState panelState(devices::DeviceState state) {
  switch (state) {
    case devices::DeviceState::Disconnected: return DeviceState::Disconnected;
    case devices::DeviceState::Connecting: return DeviceState::Connecting;
    case devices::DeviceState::Streaming: return DeviceState::Connected;
    case devices::DeviceState::Error: return DeviceState::Error;
  }
  return DeviceState::Error;
}

DeviceStatus panelStatus(const devices::DeviceStatistics& statistics, DeviceStatus status) {
  status.receiving = statistics.measurements > status.messages;
  status.message_rate_hz = statistics.rate_hz;
  status.messages = statistics.measurements;
  status.checksum_errors = statistics.frames_bad;
  status.dropped_bytes = statistics.skipped_bytes;
  status.reconnects = statistics.reconnects;
  status.has_device_clock = statistics.has_device_clock;
  status.clock_offset_s = statistics.clock_offset_s;
  status.jitter_rms_ms = statistics.jitter_rms_s * 1e3;
  status.jitter_max_ms = statistics.jitter_max_s * 1e3;
  return status;
}

DeviceStatus withDriverState(DeviceStatus status, devices::DeviceState state) {
  status.state = panelState(state);
  if (state == devices::DeviceState::Streaming) {
    status.last_error.clear();
    status.was_up = true;
    status.lost = false;
  } else {
    status.receiving = false;  // nothing flows until it streams again
    if (state == devices::DeviceState::Error && status.was_up) status.lost = true;
  }
  return status;
}

DeviceController::DeviceController(SlamWorker& worker, LogSink log, QObject* parent)
    : QObject(parent), m_worker(worker), m_log(std::move(log)) {
  devices::registerDeviceMetaTypes();
  connect(&m_sim, &SimLauncher::ready, this, &DeviceController::onSimulatorReady);
  connect(&m_sim, &SimLauncher::failed, this, [this](const QString& reason) {
    logTo(m_log, LogLevel::Error, tr("Simulator: %1").arg(reason).toStdString());
  });
  connect(&m_sim, &SimLauncher::stopped, this, [this] {
    logTo(m_log, LogLevel::Info, tr("Simulator stopped").toStdString());
    emit simulationStopped();
  });
}

DeviceController::~DeviceController() {
  for (auto& hub : m_hubs) hub.reset();  // the base gets its stop before the simulator goes
  m_sim.stop();
}

void DeviceController::addPanel(DevicePanel& panel, DeviceRole role) {
  m_panels[index(role)] = &panel;
  connect(&panel, &DevicePanel::connectRequested, this,
          [this, role](const QString&, const QString& port, int baud) { connectDevice(role, port, baud); });
  connect(&panel, &DevicePanel::disconnectRequested, this, [this, role](const QString&) { disconnectDevice(role); });
}

void DeviceController::attachTeleop(TeleopPad& pad) {
  connect(&pad, &TeleopPad::velocityCommanded, this, &DeviceController::setVelocity);
  connect(&pad, &TeleopPad::emergencyStopRequested, this, &DeviceController::emergencyStop);
  connect(this, &DeviceController::measuredVelocity, &pad, &TeleopPad::setMeasuredVelocity);
}

bool DeviceController::isConnected(DeviceRole role) const { return m_hubs[index(role)] != nullptr; }

bool DeviceController::anyConnected() const {
  for (const auto& hub : m_hubs)
    if (hub) return true;
  return false;
}

ScanClock DeviceController::laserClock() const {
  const auto& hub = m_hubs[index(DeviceRole::Laser)];
  if (!hub) return {};
  return [clock = hub->clock()] { return clock.now_s(); };
}

void DeviceController::connectDevice(DeviceRole role, const QString& port, int baud_rate, double time_scale) {
  connectDevice(role, port, baud_rate, time_scale, m_laser_mount);
}

void DeviceController::connectDevice(DeviceRole role, const QString& port, int baud_rate, double time_scale,
                                     const Pose2D& laser_mount) {
  disconnectDevice(role);
  if (!anyConnected() && !m_connecting_simulator) emit sessionStarting(tr("live from %1").arg(port));
  devices::DeviceHubOptions options;
  options.time_scale = time_scale;
  // Each device keeps its own retry and silence defaults; only the port and the rate are chosen.
  const auto with_link = [&](auto device_options) {
    device_options.link.port = port;
    device_options.link.baud_rate = baud_rate;
    return device_options;
  };
  switch (role) {
    case DeviceRole::Laser: {
      devices::HokuyoOptions laser;
      laser.laser_offset = laser_mount;  // the scans' origin on the robot: turns move it by the lever arm
      options.laser = with_link(laser);
      break;
    }
    case DeviceRole::Rfid: options.rfid = with_link(devices::Id12Options{}); break;
    case DeviceRole::Base: options.base = with_link(devices::PioneerOptions{}); break;
  }
  auto hub = std::make_unique<devices::DeviceHub>(options);
  wireHub(role, *hub);
  DeviceStatus status;
  status.state = DeviceState::Connecting;
  status.port = port;
  status.baud_rate = baud_rate;
  setStatus(role, status);
  hub->start();
  m_hubs[index(role)] = std::move(hub);
  if (role == DeviceRole::Laser) emit laserClockChanged(laserClock());
  logTo(m_log, LogLevel::Info, tr("Connecting to %1").arg(port).toStdString());
}

void DeviceController::wireHub(DeviceRole role, devices::DeviceHub& hub) {
  feedWorkerFromHub(hub, m_worker, m_tap);
  // Only the base's velocity comes to this thread (for the teleop pad); scans and tag reads stay on the device thread.
  if (devices::PioneerDriver* base = hub.base()) {
    connect(
        base, &devices::PioneerDriver::odometryReceived, this,
        [this](const OdometryReading& reading) {
          emit measuredVelocity(reading.linear_velocity_mps, reading.angular_velocity_radps);
        },
        Qt::QueuedConnection);
  }
  connect(&hub, &devices::DeviceHub::deviceStateChanged, this,
          [this, role](const QString&, devices::DeviceState state) {
            setStatus(role, withDriverState(m_status[index(role)], state));
          });
  connect(&hub, &devices::DeviceHub::baseHealthChanged, this, [this, role](const p2os::BaseHealth& health) {
    DeviceStatus status = m_status[index(role)];
    logHealthChange(status, health);
    status.has_base_health = true;
    status.battery_v = health.battery_v;
    status.low_battery = health.low_battery;
    status.left_stall = health.left_stall;
    status.right_stall = health.right_stall;
    setStatus(role, status);
  });
  connect(&hub, &devices::DeviceHub::statisticsUpdated, this,
          [this, role](const QString&, const devices::DeviceStatistics& statistics) {
            setStatus(role, panelStatus(statistics, m_status[index(role)]));
          });
  connect(&hub, &devices::DeviceHub::deviceError, this, [this, role](const QString& message) {
    DeviceStatus status = m_status[index(role)];
    status.last_error = message;
    setStatus(role, status);
    logTo(m_log, LogLevel::Warning, message.toStdString());
  });
  connect(&hub, &devices::DeviceHub::logMessage, this,
          [this](const QString& message) { logTo(m_log, LogLevel::Info, message.toStdString()); });
}

// Warnings go to the log once, when they start; the panel shows them while they last.
void DeviceController::logHealthChange(const DeviceStatus& before, const p2os::BaseHealth& health) {
  if (health.low_battery && !before.low_battery)
    logTo(m_log, LogLevel::Warning,
          tr("base: battery low (%1 V): charge it soon").arg(health.battery_v, 0, 'f', 1).toStdString());
  if (health.left_stall && !before.left_stall)
    logTo(m_log, LogLevel::Warning, tr("base: left wheel stalled").toStdString());
  if (health.right_stall && !before.right_stall)
    logTo(m_log, LogLevel::Warning, tr("base: right wheel stalled").toStdString());
}

void DeviceController::disconnectDevice(DeviceRole role) {
  auto& hub = m_hubs[index(role)];
  if (!hub) return;
  hub->stop();  // says goodbye (the base stops) and joins the device thread
  hub.reset();
  if (role == DeviceRole::Laser) emit laserClockChanged({});
  // The last device gone ends the live input: the scans the runner still holds for their odometry are mapped.
  if (!anyConnected()) QMetaObject::invokeMethod(&m_worker, &SlamWorker::finishInput, Qt::QueuedConnection);
  DeviceStatus status;
  status.port = m_status[index(role)].port;
  setStatus(role, status);
}

void DeviceController::disconnectAll() {
  for (DeviceRole role : {DeviceRole::Laser, DeviceRole::Rfid, DeviceRole::Base}) disconnectDevice(role);
  stopSimulation();
}

void DeviceController::startSimulation(const SimulationRequest& request) {
  disconnectAll();
  m_sim_request = request;
  logTo(m_log, LogLevel::Info,
        tr("Starting the simulator: world %1%2 at %3× speed")
            .arg(request.world, request.drive.isEmpty() ? QString() : tr(", drive %1").arg(request.drive))
            .arg(request.speed)
            .toStdString());
  m_sim.start(request);
}

void DeviceController::stopSimulation() {
  if (!m_sim.isRunning()) return;
  for (DeviceRole role : {DeviceRole::Laser, DeviceRole::Rfid, DeviceRole::Base}) disconnectDevice(role);
  m_sim.stop();
}

QStringList DeviceController::simulatorPorts() const {
  if (!m_sim.isRunning() || !m_sim_ports.complete()) return {};
  return {m_sim_ports.laser, m_sim_ports.rfid, m_sim_ports.base};
}

void DeviceController::suggestPort(DeviceRole role, const QString& port, int baud_rate) {
  DevicePanel* panel = m_panels[index(role)];
  if (!panel || isConnected(role)) return;
  panel->setPort(port);
  if (baud_rate > 0) panel->setBaudRate(baud_rate);
}

void DeviceController::onSimulatorReady(const SimulatorPorts& ports) {
  m_sim_ports = ports;
  emit sessionStarting(tr("simulating %1").arg(m_sim_request.world));
  const double scale = m_sim_request.speed;
  m_connecting_simulator = true;
  connectDevice(DeviceRole::Laser, ports.laser, 115200, scale, ports.laser_mount.value_or(m_laser_mount));
  connectDevice(DeviceRole::Rfid, ports.rfid, 9600, scale);
  connectDevice(DeviceRole::Base, ports.base, 9600, scale);
  m_connecting_simulator = false;
  emit simulationStarted(m_sim_request.world);
}

void DeviceController::setStatus(DeviceRole role, const DeviceStatus& status) {
  m_status[index(role)] = status;
  if (DevicePanel* panel = m_panels[index(role)]) {
    if (panel->port() != status.port && !status.port.isEmpty()) panel->setPort(status.port);
    panel->setStatus(status);
  }
  emit statusChanged(role, status);
}

void DeviceController::setVelocity(double linear_mps, double angular_radps) {
  if (auto& hub = m_hubs[index(DeviceRole::Base)]) hub->setVelocity(linear_mps, angular_radps);
}

void DeviceController::emergencyStop() {
  if (auto& hub = m_hubs[index(DeviceRole::Base)]) {
    hub->emergencyStop();
    logTo(m_log, LogLevel::Warning, tr("Emergency stop sent to the base").toStdString());
  } else {
    logTo(m_log, LogLevel::Warning, tr("Emergency stop: no base connected").toStdString());
  }
}

}  // namespace slamr
