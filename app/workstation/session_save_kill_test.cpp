// Issue 7: the workstation killed with SIGKILL *during* File ▸ Save As. A helper process (the controller
// assembled as the window assembles it, recording the synthetic room) saves once, then saves again and is
// killed at a point drawn from a seed: a fraction of the first save's round trip, from before the save starts
// to just after it ends. Whatever the moment: the saved file opens clean and intact, and is either the
// previous save byte for byte (the new one had not completed) or the new save holding everything recorded
// before it; the live recording reopens for recovery, intact, losing at most its last commit interval.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <chrono>
#include <random>
#include <thread>
#include <vector>

#include "app/workstation/testing/session_test_support.h"
#include "core/io/session/session_reader.h"
#include "core/io/session/testing/session_test_util.h"
#include "tests/support/qt_core_test_main.h"

namespace slamr {
namespace {

constexpr unsigned kSeed = 20261214;
constexpr int kRounds = 6;

// The helper's stdout, line by line, with the time each "recorded N" count was seen.
class HelperOutput {
 public:
  explicit HelperOutput(QProcess& child) : m_child(child) { m_clock.start(); }

  // Reads until a line starting with `prefix` arrives; its number, or -1 on timeout or exit.
  int waitFor(const QByteArray& prefix, int timeout_ms) {
    QElapsedTimer waited;
    waited.start();
    for (;;) {
      if (const int n = take(prefix); n >= 0) return n;
      if (waited.elapsed() > timeout_ms || m_child.state() != QProcess::Running) return -1;
      m_child.waitForReadyRead(200);
      read();
    }
  }
  // Reads until "recorded" reaches at least `count`.
  bool waitForRecorded(int count, int timeout_ms) {
    QElapsedTimer waited;
    waited.start();
    while (m_recorded < count) {
      if (waited.elapsed() > timeout_ms || m_child.state() != QProcess::Running) return false;
      m_child.waitForReadyRead(200);
      read();
    }
    return true;
  }
  void read() {
    m_buffer += m_child.readAllStandardOutput();
    for (qsizetype end; (end = m_buffer.indexOf('\n')) >= 0; m_buffer.remove(0, end + 1)) {
      const QByteArray line = m_buffer.left(end);
      if (line.startsWith("recorded ")) {
        m_recorded = line.mid(9).toInt();
        m_counts.push_back({m_clock.elapsed(), m_recorded});
      } else {
        m_lines.push_back(line);
      }
    }
  }
  // The last count reported at least `age_ms` before now (0 if none).
  int recordedAtLeastAgo(qint64 age_ms) const {
    int count = 0;
    for (const auto& [at_ms, n] : m_counts)
      if (at_ms <= m_clock.elapsed() - age_ms) count = n;
    return count;
  }
  bool sawLine(const QByteArray& prefix) const {
    return std::any_of(m_lines.begin(), m_lines.end(), [&](const QByteArray& l) { return l.startsWith(prefix); });
  }

 private:
  int take(const QByteArray& prefix) {
    for (auto it = m_lines.begin(); it != m_lines.end(); ++it) {
      if (!it->startsWith(prefix)) continue;
      const int n = it->mid(prefix.size()).trimmed().toInt();
      m_lines.erase(it);
      return n;
    }
    return -1;
  }

  QProcess& m_child;
  QElapsedTimer m_clock;
  QByteArray m_buffer;
  int m_recorded = 0;
  std::vector<std::pair<qint64, int>> m_counts;
  std::vector<QByteArray> m_lines;
};

QByteArray bytesOf(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The stored stream is the helper's stream from its first element, without a gap or a damaged row.
bool intactPrefix(const SessionData& data) {
  if (data.skipped_rows != 0) return false;
  for (std::size_t i = 0; i < data.measurements.size(); ++i)
    if (!testing::sameMeasurement(data.measurements[i], testing::roomMeasurement(static_cast<int>(i)))) return false;
  return true;
}

}  // namespace

class SessionSaveKillTest : public QObject {
  Q_OBJECT

 private slots:
  void killedDuringSaveAsLosesNeitherFile() {
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> fraction(0.0, 1.3);
    int kept_previous = 0, completed = 0, interrupted_copies = 0;
    for (int round = 0; round < kRounds; ++round) {
      const double kill_fraction = fraction(rng);
      QTemporaryDir dir;
      QVERIFY(dir.isValid());
      const QString live_dir = dir.filePath("live");
      const QString dest = dir.filePath("saved.slamr");
      QProcess child;
      child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
      QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
      environment.insert("QT_QPA_PLATFORM", "offscreen");
      child.setProcessEnvironment(environment);
      child.start(QStringLiteral(SLAMR_SESSION_HELPER), {live_dir, dest});
      QVERIFY2(child.waitForStarted(10000), qPrintable(child.errorString()));
      HelperOutput out(child);

      // The previous file: a completed save of a few hundred measurements.
      QVERIFY2(out.waitForRecorded(300, 60000), "the helper did not record");
      QElapsedTimer round_trip;
      round_trip.start();
      child.write("save\n");
      child.waitForBytesWritten(5000);  // no event loop runs while this test sleeps
      const int first_saving = out.waitFor("saving ", 30000);
      const int first_saved = out.waitFor("saved ", 30000);
      QVERIFY2(first_saving >= 300 && first_saved == first_saving, "the first save did not complete");
      const qint64 save_ms = std::max<qint64>(1, round_trip.elapsed());
      const QByteArray previous = bytesOf(dest);
      QVERIFY2(!previous.isEmpty(), qPrintable(dest + QStringLiteral(": ") + QDir(dir.path()).entryList().join(' ')));

      // More recorded, then the second save and the kill somewhere around it.
      QVERIFY(out.waitForRecorded(first_saved + 300, 60000));
      child.write("save\n");
      child.waitForBytesWritten(5000);  // no event loop runs while this test sleeps
      std::this_thread::sleep_for(std::chrono::microseconds(static_cast<qint64>(kill_fraction * 1000.0 * save_ms)));
      child.kill();  // SIGKILL
      QVERIFY(child.waitForFinished(10000));
      QCOMPARE(child.exitStatus(), QProcess::CrashExit);
      out.read();
      const int second_saving = out.waitFor("saving ", 0);  // -1: killed before the command was read
      const bool reported_saved = out.sawLine("saved ");
      const int committed_long_ago = std::max(first_saved, out.recordedAtLeastAgo(2500));

      // The user's file: never damaged; the old one unless the new one is complete.
      auto saved = SessionReader::open(dest.toStdString());
      QVERIFY2(saved.has_value(), saved ? "" : saved.error().message.c_str());
      QVERIFY(saved->clean_shutdown);
      QVERIFY(!*needsRecovery(dest.toStdString()));
      QVERIFY2(intactPrefix(*saved), "the saved stream is damaged");
      const bool is_previous = bytesOf(dest) == previous;
      if (is_previous) {
        QVERIFY2(!reported_saved, "the save reported completion but the file is the old one");
        QVERIFY(saved->measurements.size() >= std::size_t(first_saved));
        ++kept_previous;
      } else {
        QVERIFY2(second_saving > first_saved, "the file changed without a second save");
        QVERIFY(saved->measurements.size() >= std::size_t(second_saving));
        ++completed;
      }
      const QStringList leftovers = QDir(dir.path()).entryList({QStringLiteral("saved.slamr.saving-*")}, QDir::Files);
      interrupted_copies += leftovers.isEmpty() ? 0 : 1;

      // The live recording: offered for recovery, intact, at most the last commit interval lost (2.5 s of
      // slack for a loaded machine).
      const QStringList left = QDir(live_dir).entryList({QStringLiteral("recording-*.slamr")}, QDir::Files);
      QCOMPARE(left.size(), 1);
      const std::string live = QDir(live_dir).filePath(left.front()).toStdString();
      QVERIFY(*needsRecovery(live));
      auto recorded = SessionReader::open(live);
      QVERIFY2(recorded.has_value(), recorded ? "" : recorded.error().message.c_str());
      QVERIFY2(intactPrefix(*recorded), "the live recording is damaged");
      QVERIFY2(recorded->measurements.size() >= std::size_t(committed_long_ago),
               qPrintable(QStringLiteral("round %1: %2 recovered, %3 committed before")
                              .arg(round).arg(recorded->measurements.size()).arg(committed_long_ago)));
      QVERIFY(recorded->measurements.size() >= saved->measurements.size());
    }
    qInfo("%d kills: %d kept the previous file (%d of them in the middle of the copy), %d after the save completed",
          kRounds, kept_previous, interrupted_copies, completed);
  }
};

}  // namespace slamr

SLAMR_CORE_TEST_MAIN(slamr::SessionSaveKillTest)
#include "session_save_kill_test.moc"
