#pragma once
// Drives the robot live: one DeviceHub per device (so connecting the laser does not restart the base),
// measurements straight from the device thread into the SLAM worker's queue, device states and
// statistics back to the panels, teleop commands to the base. Also runs the built-in simulator
// (`slamr sim`) and connects all three devices to it.
#include <QObject>
#include <QPointer>

#include <array>
#include <functional>
#include <memory>

#include "app/workstation/scan_clock.h"
#include "app/workstation/sim_launcher.h"
#include "core/common/log_sink.h"
#include "core/devices/device_types.h"
#include "core/runtime/device_feed.h"
#include "core/types/measurements.h"
#include "widgets/device_status.h"

namespace slamr {

namespace devices {
class DeviceHub;
}
namespace p2os {
struct BaseHealth;
}
class DevicePanel;
class SlamWorker;
class TeleopPad;

enum class DeviceRole { Laser, Rfid, Base };
inline constexpr int kDeviceRoleCount = 3;

// The panel's view of a driver's state and statistics.
DeviceState panelState(devices::DeviceState state);
// Also whether measurements arrived since the previous statistics (the counter moved).
DeviceStatus panelStatus(const devices::DeviceStatistics& statistics, DeviceStatus status);
// A driver state change: the panel state, and whether the link is up, or lost after it was up.
DeviceStatus withDriverState(DeviceStatus status, devices::DeviceState state);

// Sees every measurement a device delivers, on the device's thread, before SLAM queues it.

class DeviceController : public QObject {
  Q_OBJECT

 public:
  DeviceController(SlamWorker& worker, LogSink log, QObject* parent = nullptr);
  ~DeviceController() override;  // stops the devices, then the simulator

  void addPanel(DevicePanel& panel, DeviceRole role);
  void attachTeleop(TeleopPad& pad);
  // The session recorder: set before connecting; it must be thread-safe and outlive the devices.
  void setMeasurementTap(MeasurementTap tap) { m_tap = std::move(tap); }

  // Connects one device (replacing its previous link); time_scale as DeviceHubOptions::time_scale.
  void connectDevice(DeviceRole role, const QString& port, int baud_rate, double time_scale = 1.0);
  void connectDevice(DeviceRole role, const QString& port, int baud_rate, double time_scale, const Pose2D& laser_mount);
  // Where the laser sits on a base connected by hand (the simulator says where its own laser is).
  void setLaserMount(const Pose2D& mount) { m_laser_mount = mount; }
  const Pose2D& laserMount() const { return m_laser_mount; }
  void disconnectDevice(DeviceRole role);
  void disconnectAll();  // and stops the simulator

  // Starts `slamr sim` and connects every device to it once it prints its ports.
  void startSimulation(const SimulationRequest& request);
  void stopSimulation();
  bool isSimulating() const { return m_sim.isRunning(); }
  bool isConnected(DeviceRole role) const;
  // The connected laser's host clock, which stamps its scans (a copy: readable from any thread, whatever becomes
  // of the link); empty while no laser is connected.
  ScanClock laserClock() const;
  DeviceStatus status(DeviceRole role) const { return m_status[index(role)]; }
  // The simulator's three ptys while it runs (empty otherwise): port detection probes them too.
  QStringList simulatorPorts() const;
  // A detected port for a device that is not connected: shown in its panel, with the rate it answered at
  // (0 keeps the panel's rate).
  void suggestPort(DeviceRole role, const QString& port, int baud_rate);

 public slots:
  void setVelocity(double linear_mps, double angular_radps);
  void emergencyStop();

 signals:
  // Emitted (direct) before the first device of a new session starts: reset the map now.
  void sessionStarting(const QString& description);
  void simulationStarted(const QString& world);
  void simulationStopped();
  void statusChanged(slamr::DeviceRole role, const slamr::DeviceStatus& status);
  void measuredVelocity(double linear_mps, double angular_radps);
  // A laser was connected (its clock) or disconnected (empty): the scans from now on are stamped on this clock.
  void laserClockChanged(const slamr::ScanClock& clock);

 private:
  static int index(DeviceRole role) { return static_cast<int>(role); }
  bool anyConnected() const;
  void wireHub(DeviceRole role, devices::DeviceHub& hub);
  void setStatus(DeviceRole role, const DeviceStatus& status);
  void onSimulatorReady(const SimulatorPorts& ports);
  void logHealthChange(const DeviceStatus& before, const p2os::BaseHealth& health);

  SlamWorker& m_worker;
  MeasurementTap m_tap;
  // A URG on a Pioneer 3-AT's top plate, 16 cm ahead of the centre of rotation (as the simulator mounts it).
  Pose2D m_laser_mount{0.16, 0.0, 0.0};
  LogSink m_log;
  SimLauncher m_sim;
  SimulationRequest m_sim_request;
  SimulatorPorts m_sim_ports;
  std::array<std::unique_ptr<devices::DeviceHub>, kDeviceRoleCount> m_hubs;
  std::array<DeviceStatus, kDeviceRoleCount> m_status;
  std::array<QPointer<DevicePanel>, kDeviceRoleCount> m_panels;
  bool m_connecting_simulator = false;  // one session reset for the three simulated devices
};

}  // namespace slamr
