#include "app/workstation/sim_launcher.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QStandardPaths>

#ifdef Q_OS_LINUX
#include <csignal>
#include <sys/prctl.h>
#endif

namespace slamr {

bool parseSimulatorLine(const QString& line, SimulatorPorts& ports) {
  const QString trimmed = line.trimmed();
  const qsizetype space = trimmed.indexOf(QLatin1Char(' '));
  if (space <= 0) return false;
  const QString key = trimmed.left(space);
  const QString path = trimmed.mid(space + 1).trimmed();
  if (path.isEmpty()) return false;
  if (key == QLatin1String("laser_mount")) {
    const QStringList v = path.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    bool ok[3] = {false, false, false};
    if (v.size() != 3) return false;
    const Pose2D mount{v[0].toDouble(&ok[0]), v[1].toDouble(&ok[1]), v[2].toDouble(&ok[2])};
    if (!ok[0] || !ok[1] || !ok[2]) return false;
    ports.laser_mount = mount;
    return true;
  }
  if (key == QLatin1String("laser")) ports.laser = path;
  else if (key == QLatin1String("rfid")) ports.rfid = path;
  else if (key == QLatin1String("base")) ports.base = path;
  else return false;
  return true;
}

QStringList normalizeSimulateArgument(QStringList args, const QStringList& worlds, const QString& default_world) {
  for (qsizetype i = 1; i < args.size(); ++i) {
    if (args[i] != QLatin1String("--simulate") && args[i] != QLatin1String("-simulate")) continue;
    if (i + 1 < args.size() && worlds.contains(args[i + 1])) {
      args[i] = QStringLiteral("--simulate=") + args[i + 1];
      args.removeAt(i + 1);
    } else {
      args[i] = QStringLiteral("--simulate=") + default_world;
    }
  }
  return args;
}

QString findSlamrBinary() {
  const QString dir = QCoreApplication::applicationDirPath();
  for (const QString& candidate : {dir + QStringLiteral("/../slamr/slamr"), dir + QStringLiteral("/slamr")}) {
    const QFileInfo info(candidate);
    if (info.isFile() && info.isExecutable()) return info.canonicalFilePath();
  }
  return QStandardPaths::findExecutable(QStringLiteral("slamr"));
}

SimLauncher::SimLauncher(QObject* parent) : QObject(parent) {
  connect(&m_process, &QProcess::readyReadStandardOutput, this, &SimLauncher::onStdout);
  connect(&m_process, &QProcess::finished, this, &SimLauncher::onFinished);
  connect(&m_process, &QProcess::errorOccurred, this, [this](QProcess::ProcessError error) {
    if (error == QProcess::FailedToStart) emit failed(tr("cannot start %1: %2").arg(m_process.program(), m_process.errorString()));
  });
}

SimLauncher::~SimLauncher() {
  m_process.disconnect(this);
  stop();
}

bool SimLauncher::start(const SimulationRequest& request) {
  stop();
  const QString binary = findSlamrBinary();
  if (binary.isEmpty()) {
    emit failed(tr("the slamr binary was found neither beside the workstation nor in PATH"));
    return false;
  }
  QStringList args{QStringLiteral("sim"), QStringLiteral("--world"), request.world, QStringLiteral("--speed"),
                   QString::number(request.speed)};
  if (!request.drive.isEmpty()) args << QStringLiteral("--drive") << request.drive;
  if (!request.ground_truth_path.isEmpty()) args << QStringLiteral("--ground-truth") << request.ground_truth_path;
  m_pending.clear();
  m_ports = {};
  m_ready = false;
  m_stopping = false;
  m_process.setProcessChannelMode(QProcess::SeparateChannels);
#ifdef Q_OS_LINUX
  // A workstation killed without its destructor (SIGKILL, a crash) must not leave the simulator behind.
  m_process.setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGTERM); });
#endif
  m_process.start(binary, args);
  return true;
}

void SimLauncher::stop() {
  if (m_process.state() == QProcess::NotRunning) return;
  m_stopping = true;
  m_process.terminate();  // SIGTERM: the simulator closes its ptys and exits
  if (!m_process.waitForFinished(3000)) {
    m_process.kill();
    m_process.waitForFinished(1000);
  }
}

void SimLauncher::onStdout() {
  m_pending += m_process.readAllStandardOutput();
  qsizetype newline = 0;
  while ((newline = m_pending.indexOf('\n')) >= 0) {
    const QString line = QString::fromUtf8(m_pending.left(newline));
    m_pending.remove(0, newline + 1);
    if (!m_ready) parseSimulatorLine(line, m_ports);
  }
  if (!m_ready && m_ports.complete()) {
    m_ready = true;
    emit ready(m_ports);
  }
}

void SimLauncher::onFinished(int exit_code, QProcess::ExitStatus status) {
  if (!m_ready && !m_stopping) {
    const QString err = QString::fromUtf8(m_process.readAllStandardError()).trimmed();
    emit failed(tr("the simulator exited (code %1) before it was ready: %2").arg(exit_code).arg(err));
  } else if (!m_stopping && status == QProcess::CrashExit) {
    emit failed(tr("the simulator crashed"));
  }
  m_ready = false;
  emit stopped();
}

}  // namespace slamr
