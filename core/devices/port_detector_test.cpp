// Port detection against the simulator's device server: its three ptys (through its symlinks) handed over
// in a shuffled order, with a pty that only sends noise, a pty that stays silent and a path that does not
// exist. Each simulated device must be found on its own port and nothing on the others.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <random>

#include "core/devices/port_detector.h"
#include "core/sim/emulators/pty_port.h"
#include "core/sim/emulators/sim_device_server.h"
#include "core/sim/world_catalog.h"
#include "tests/support/qt_core_test_main.h"

using namespace slamr;
using namespace slamr::devices;

namespace {

QString qs(const std::filesystem::path& path) { return QString::fromStdString(path.string()); }

const PortReport* reportFor(const QList<PortReport>& reports, const QString& port) {
  for (const PortReport& report : reports)
    if (report.port == port) return &report;
  return nullptr;
}

// A pty whose "device" sends random bytes every 10 ms, as a wrong-speed or broken device does.
class NoisyPty {
 public:
  NoisyPty() : m_pty(*sim::PtyPort::open()), m_rng(11) {
    QObject::connect(&m_timer, &QTimer::timeout, [this] {
      std::uniform_int_distribution<int> byte(0, 255);
      std::string noise(48, '\0');
      for (char& c : noise) c = static_cast<char>(byte(m_rng));
      m_pty.write(noise);
      m_pty.readAvailable();  // the probes' bytes go nowhere
    });
    m_timer.start(10);
  }
  QString path() const { return QString::fromStdString(m_pty.slavePath()); }

 private:
  sim::PtyPort m_pty;
  std::mt19937 m_rng;
  QTimer m_timer;
};

}  // namespace

class PortDetectorTest : public QObject {
  Q_OBJECT

 private slots:
  void findsEachSimulatedDeviceOnItsPort() {
    QTemporaryDir dir;
    auto world = sim::loadWorldByName("square_8_objects");
    QVERIFY(world.has_value());
    sim::SimServerOptions options;
    options.symlink_dir = dir.path().toStdString();
    auto server = sim::SimDeviceServer::start(*world, options);
    QVERIFY2(server.has_value(), server ? "" : server.error().message.c_str());
    const QString laser = qs((*server)->symlinkPath(sim::SimDevice::Laser));
    const QString rfid = qs((*server)->symlinkPath(sim::SimDevice::Rfid));
    const QString base = qs((*server)->symlinkPath(sim::SimDevice::Base));
    NoisyPty noisy;
    auto silent = sim::PtyPort::open();
    QVERIFY(silent.has_value());
    const QString silent_path = QString::fromStdString(silent->slavePath());
    const QString missing = dir.filePath(QStringLiteral("no-such-port"));
    QStringList ports{laser, rfid, base, noisy.path(), silent_path, missing};
    std::mt19937 rng(5);
    std::shuffle(ports.begin(), ports.end(), rng);
    QVERIFY(ports.indexOf(laser) != 0 || ports.indexOf(base) != 2);  // really shuffled

    PortDetector detector;
    QSignalSpy probed(&detector, &PortDetector::portProbed);
    QSignalSpy finished(&detector, &PortDetector::finished);
    QVERIFY(detector.detect(ports));
    QVERIFY(detector.isRunning());
    QVERIFY(!detector.detect(ports));  // one detection at a time
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
    QCOMPARE(probed.count(), ports.size());
    const auto reports = finished.at(0).at(0).value<QList<PortReport>>();
    QCOMPARE(reports.size(), ports.size());
    for (qsizetype i = 0; i < ports.size(); ++i) QCOMPARE(reports[i].port, ports[i]);  // in the order asked

    const PortReport* l = reportFor(reports, laser);
    QCOMPARE(l->verdict, probe::Verdict::Identified);
    QCOMPARE(l->identification->kind, probe::DeviceKind::Laser);
    QCOMPARE(l->identification->model, std::string("URG-04LX"));
    QCOMPARE(l->identification->serial, std::string("SIM00001"));

    const PortReport* b = reportFor(reports, base);
    QCOMPARE(b->verdict, probe::Verdict::Identified);
    QCOMPARE(b->identification->kind, probe::DeviceKind::Base);
    QCOMPARE(b->identification->model, std::string("P3-AT"));

    // The robot starts away from every tag: the reader says nothing, which is all a reader can do.
    const PortReport* r = reportFor(reports, rfid);
    QVERIFY(r->opened);
    QCOMPARE(r->verdict, probe::Verdict::Silent);

    const PortReport* n = reportFor(reports, noisy.path());
    QVERIFY(n->opened);
    QCOMPARE(n->verdict, probe::Verdict::Unrecognised);
    QVERIFY(n->bytes_heard > 0);
    QCOMPARE(reportFor(reports, silent_path)->verdict, probe::Verdict::Silent);

    const PortReport* m = reportFor(reports, missing);
    QVERIFY(!m->opened);
    QVERIFY(!m->error.isEmpty());
    QVERIFY(!m->identification);

    // The drivers still connect afterwards: the probe left the devices usable.
    QVERIFY(detector.detect({base}));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 20000);
    QCOMPARE(finished.at(1).at(0).value<QList<PortReport>>().at(0).identification->kind, probe::DeviceKind::Base);
  }

  // Closing the window mid-detection: the destructor cancels and joins, and no probe keeps a port open.
  void cancelsOnDestruction() {
    auto silent = sim::PtyPort::open();
    QVERIFY(silent.has_value());
    {
      PortDetector detector;
      QVERIFY(detector.detect({QString::fromStdString(silent->slavePath())}));
      QTRY_VERIFY_WITH_TIMEOUT(silent->clientConnected(), 5000);  // the probe is listening
    }
    QVERIFY(!silent->clientConnected());
    // It was cancelled while listening, before the laser step: no VV ever reached the port.
    QVERIFY(silent->readAvailable().find("VV") == std::string::npos);
  }
};

SLAMR_CORE_TEST_MAIN(PortDetectorTest)
#include "port_detector_test.moc"
