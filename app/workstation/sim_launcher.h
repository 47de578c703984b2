#pragma once
// Runs `slamr sim` as a child process and reads the three pseudo-terminal paths it prints
// ("laser PATH", "rfid PATH", "base PATH"). The simulator keeps serving until stop() (SIGTERM).
#include <QObject>
#include <QProcess>
#include <QString>

#include <optional>

#include "core/common/pose2d.h"

namespace slamr {

struct SimulationRequest {
  QString world = QStringLiteral("square_8_objects");
  QString drive;       // empty: the robot waits for teleop commands
  double speed = 1.0;  // simulator time scale (`slamr sim --speed`)
  QString ground_truth_path;  // non-empty: the simulator logs its true path there (Evaluate scores the run on it)
};

struct SimulatorPorts {
  QString laser;
  QString rfid;
  QString base;
  // The simulated laser's mount on the robot ("laser_mount X Y THETA"); unset from an older simulator.
  std::optional<Pose2D> laser_mount;
  bool complete() const { return !laser.isEmpty() && !rfid.isEmpty() && !base.isEmpty(); }
};

// Reads one line of the simulator's greeting into `ports`; false when it is not one of the three.
bool parseSimulatorLine(const QString& line, SimulatorPorts& ports);

// `--simulate [WORLD]` has an optional value, which QCommandLineParser cannot express: rewrites it as
// `--simulate=WORLD`, taking the next argument only when it is one of `worlds`, else `default_world`.
QStringList normalizeSimulateArgument(QStringList args, const QStringList& worlds, const QString& default_world);

// The `slamr` binary: beside the workstation's build folder (../slamr/slamr), next to it, or in PATH.
// Empty when none is found.
QString findSlamrBinary();

class SimLauncher : public QObject {
  Q_OBJECT

 public:
  explicit SimLauncher(QObject* parent = nullptr);
  ~SimLauncher() override;  // stops the simulator

  // Starts the simulator; ready() or failed() follows. False (failed() emitted) when no binary exists.
  bool start(const SimulationRequest& request);
  void stop();  // SIGTERM, then kill after a grace period; blocks briefly
  bool isRunning() const { return m_process.state() != QProcess::NotRunning; }

 signals:
  void ready(const slamr::SimulatorPorts& ports);
  void failed(const QString& reason);
  void stopped();

 private:
  void onStdout();
  void onFinished(int exit_code, QProcess::ExitStatus status);

  QProcess m_process;
  QByteArray m_pending;
  SimulatorPorts m_ports;
  bool m_ready = false;
  bool m_stopping = false;
};

}  // namespace slamr
