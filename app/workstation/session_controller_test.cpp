// Sessions end to end: a recorded session saved and reopened in a fresh controller is identical (stream,
// tags, trajectory, map, options) and its replay rebuilds the estimator; a recording process killed with
// SIGKILL is offered for recovery and comes back with its tags and all but the last moments of its stream.
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>

#include "app/workstation/recent_files.h"
#include "app/workstation/session_recorder.h"
#include "app/workstation/testing/session_test_support.h"
#include "core/io/session/session_reader.h"
#include "core/io/session/testing/session_test_util.h"
#include "core/io/session/session_writer.h"
#include "core/io/session/slam_options_text.h"
#include "core/runtime/slam_worker.h"

namespace slamr {
namespace {

using testing::SessionRig;

// Answers every question without a dialog and remembers what was asked.
struct ScriptedPrompts {
  bool recover = true;
  UnsavedChoice unsaved = UnsavedChoice::Discard;
  QString save_path;
  int recover_asked = 0;
  int unsaved_asked = 0;
  QStringList errors;

  SessionPrompts prompts() {
    SessionPrompts p;
    p.recover = [this](const QDateTime&, const QString&) { ++recover_asked; return recover; };
    p.unsaved = [this](const QString&) { ++unsaved_asked; return unsaved; };
    p.openPath = [] { return QString(); };
    p.savePath = [this](const QString&) { return save_path; };
    p.error = [this](const QString& message) { errors << message; };
    return p;
  }
};

// The newest map and trajectory the worker published.
struct WorkerView {
  explicit WorkerView(SlamWorker& worker) {
    QObject::connect(&worker, &SlamWorker::mapUpdated, &context, [this](GridSnapshotPtr m) { map = m; }, Qt::QueuedConnection);
    QObject::connect(&worker, &SlamWorker::trajectoryUpdated, &context, [this](TrajectoryPtr t) { trajectory = t; },
                     Qt::QueuedConnection);
  }
  QObject context;
  GridSnapshotPtr map;
  TrajectoryPtr trajectory;
};

// The stream fed so far has ended: everything queued and held for pairing is processed, then the published
// snapshots reach this thread.
void settle(SlamWorker& worker) {
  QMetaObject::invokeMethod(&worker, &SlamWorker::finishInput, Qt::BlockingQueuedConnection);
  QTest::qWait(300);  // queued signals and the 100 ms snapshot timer
}

// Open is asynchronous: true when the session was opened.
bool openAndWait(SessionController& sessions, const QString& path) {
  QSignalSpy finished(&sessions, &SessionController::openFinished);
  if (!sessions.open(path)) return false;
  return finished.wait(30000) && finished.at(0).at(1).toBool();
}

// Save is asynchronous too: true when the save started and then succeeded. An empty path is File ▸ Save.
bool saveAndWait(SessionController& sessions, const QString& path = {}) {
  QSignalSpy finished(&sessions, &SessionController::saveFinished);
  if (!(path.isEmpty() ? sessions.save() : sessions.saveAs(path))) return false;
  return finished.wait(30000) && finished.count() == 1 && finished.at(0).at(1).toBool();
}

bool sameGrid(const GridSnapshot& a, const GridSnapshot& b) {
  return a.width_cells == b.width_cells && a.height_cells == b.height_cells && a.resolution_m == b.resolution_m &&
         a.origin_x_m == b.origin_x_m && a.origin_y_m == b.origin_y_m && a.cells == b.cells;
}

bool sameTrajectory(const std::vector<TrajectoryPoint>& a, const std::vector<TrajectoryPoint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].time_s != b[i].time_s || !(a[i].pose == b[i].pose)) return false;
  return true;
}

// The file keeps tags by ID; the live table keeps them in the order they appeared.
std::vector<TagEntry> byId(std::vector<TagEntry> entries) {
  std::sort(entries.begin(), entries.end(), [](const TagEntry& a, const TagEntry& b) { return a.tag_id < b.tag_id; });
  return entries;
}

SlamOptions testOptions() {
  SlamOptions options;
  options.front_end.matcher.seed = 7;  // not the default: the stored options must be the session's own
  options.front_end.map.resolution_m = 0.04;
  options.front_end.map.initial_size_m = 12.0;
  return options;
}

}  // namespace

class SessionControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void savedSessionReopensIdentical() {
    QTemporaryDir dir;
    ScriptedPrompts answers;
    const std::vector<Measurement> stream = testing::roomStream(240);
    const QString saved = dir.filePath("room.slamr");
    std::vector<TagEntry> tags_before;
    GridSnapshotPtr map_before;
    TrajectoryPtr trajectory_before;
    {
      SessionRig rig(dir.filePath("live1"), answers.prompts(), testOptions());
      WorkerView view(*rig.host->worker());
      QVERIFY(rig.sessions->start());
      QVERIFY(!rig.sessions->isModified());
      QVERIFY(rig.tags->addNamedTag("TAG1", "Kitchen door"));
      for (const Measurement& m : stream) rig.feed(m);
      settle(*rig.host->worker());
      QVERIFY(rig.tags->renameTag("TAG3", "Printer, \"room 2\""));
      QVERIFY(rig.sessions->isModified());
      QVERIFY(view.map && view.trajectory && !view.trajectory->empty());
      QVERIFY(saveAndWait(*rig.sessions, saved));
      QVERIFY(!rig.sessions->isModified());
      QCOMPARE(rig.sessions->documentPath(), saved);
      QVERIFY(rig.sessions->closeSession());
      tags_before = byId(rig.tags->entries());
      map_before = view.map;
      trajectory_before = view.trajectory;
    }
    QCOMPARE(tags_before.size(), std::size_t{4});
    QVERIFY(answers.errors.isEmpty());

    // The file itself: the exact stream, and the parameters it was recorded with.
    auto data = SessionReader::open(saved.toStdString());
    QVERIFY2(data.has_value(), data ? "" : data.error().message.c_str());
    QVERIFY(data->clean_shutdown);
    QCOMPARE(data->measurements.size(), stream.size());
    for (std::size_t i = 0; i < stream.size(); ++i) QVERIFY(testing::sameMeasurement(data->measurements[i], stream[i]));

    // A fresh controller (a new start of the workstation) opens it.
    SessionRig rig(dir.filePath("live2"), answers.prompts());
    WorkerView view(*rig.host->worker());
    QVERIFY(rig.sessions->start());
    QSignalSpy restored(rig.sessions, &SessionController::restored);
    QSignalSpy rebuilt(rig.sessions, &SessionController::rebuildFinished);
    QVERIFY(openAndWait(*rig.sessions, saved));
    QCOMPARE(rig.sessions->documentPath(), saved);
    QVERIFY(!rig.sessions->isModified());
    QVERIFY(byId(rig.tags->entries()) == tags_before);
    QCOMPARE(formatSlamOptionsText(rig.sessions->sessionOptions()), formatSlamOptionsText(testOptions()));
    QCOMPARE(restored.count(), 1);
    const auto map = restored.at(0).at(0).value<GridSnapshotPtr>();
    const auto trajectory = restored.at(0).at(1).value<TrajectoryPtr>();
    QVERIFY(map && sameGrid(*map, *map_before));
    QVERIFY(trajectory && sameTrajectory(*trajectory, *trajectory_before));
    QVERIFY(rig.sessions->holdsStoredView());

    // The stored stream is replayed through the worker: the estimator comes back to the same state.
    QVERIFY(rebuilt.wait(60000));
    QCOMPARE(rebuilt.at(0).at(0).toULongLong(), quint64(stream.size()));
    QCOMPARE(rebuilt.at(0).at(1).toBool(), false);
    QTRY_VERIFY_WITH_TIMEOUT(!rig.sessions->holdsStoredView(), 20000);
    settle(*rig.host->worker());
    QVERIFY(view.map && sameGrid(*view.map, *map_before));
    QVERIFY(view.trajectory && sameTrajectory(*view.trajectory, *trajectory_before));
    QVERIFY(!rig.sessions->isModified());  // replaying is not a change
    QVERIFY(byId(rig.tags->entries()) == tags_before);

    // Mapping continues: new measurements join the same session, and Save writes them to the user's file.
    QVERIFY(rig.sessions->continueMapping());
    const std::vector<Measurement> more = testing::roomStream(300);
    for (std::size_t i = stream.size(); i < more.size(); ++i) rig.feed(more[i]);
    QTRY_VERIFY(rig.sessions->isModified());
    QVERIFY(saveAndWait(*rig.sessions));
    auto grown = SessionReader::open(saved.toStdString());
    QVERIFY(grown.has_value());
    QCOMPARE(grown->measurements.size(), more.size());
    QVERIFY(testing::sameMeasurement(grown->measurements.back(), more.back()));
  }

  // Save runs on the recorder's thread: the copy below waits until the GUI thread has delivered an event
  // posted after Save returned, which it could not do if Save blocked it (the copy then fails and says so).
  // Measurements recorded meanwhile go into the live file after the copy: none lost, none in two places.
  // A session whose stored map and trajectory its measurements do not give back (written by another version of the
  // estimator, say): the operator is told by how much, and the saved map stays on screen, never silently replaced.
  void aRebuildThatDiffersKeepsTheSavedMapAndSaysSo() {
    QTemporaryDir dir;
    ScriptedPrompts answers;
    const std::vector<Measurement> stream = testing::roomStream(120);
    const QString path = dir.filePath("other.slamr");
    std::vector<TimedPose> stored;
    for (const Measurement& m : stream)
      if (const auto* scan = std::get_if<LaserScan>(&m)) stored.push_back({scan->time_s, {0.25, -0.1, 0.2}});
    {
      auto writer = SessionWriter::create(path.toStdString());
      QVERIFY(writer.has_value());
      for (const Measurement& m : stream) QVERIFY((*writer)->append(m).has_value());
      QVERIFY((*writer)->setTrajectory(stored).has_value());
      QVERIFY((*writer)->setOptions(testOptions()).has_value());
      QVERIFY((*writer)->close().has_value());
    }
    SessionRig rig(dir.filePath("live"), answers.prompts());
    QVERIFY(rig.sessions->start());
    QSignalSpy checked(rig.sessions, &SessionController::rebuildChecked);
    QVERIFY(openAndWait(*rig.sessions, path));
    QVERIFY(checked.wait(60000));
    QCOMPARE(checked.at(0).at(0).toBool(), false);
    QVERIFY(checked.at(0).at(1).toDouble() > 0.1);  // metres: the stored poses were 0.27 m off
    QVERIFY(checked.at(0).at(3).toULongLong() == stored.size());
    QTest::qWait(300);
    QVERIFY(rig.sessions->holdsStoredView());
    // Mapping on takes over from the rebuilt estimate, and the view with it.
    QVERIFY(rig.sessions->continueMapping());
    QVERIFY(!rig.sessions->holdsStoredView());
  }

  // The same session reopened: the rebuild agrees, and says so.
  void aRebuildThatAgreesIsShownAndSaysSo() {
    QTemporaryDir dir;
    ScriptedPrompts answers;
    const std::vector<Measurement> stream = testing::roomStream(120);
    const QString saved = dir.filePath("same.slamr");
    {
      SessionRig rig(dir.filePath("live1"), answers.prompts(), testOptions());
      QVERIFY(rig.sessions->start());
      for (const Measurement& m : stream) rig.feed(m);
      settle(*rig.host->worker());
      QVERIFY(saveAndWait(*rig.sessions, saved));
      QVERIFY(rig.sessions->closeSession());
    }
    SessionRig rig(dir.filePath("live2"), answers.prompts());
    QVERIFY(rig.sessions->start());
    QSignalSpy checked(rig.sessions, &SessionController::rebuildChecked);
    QVERIFY(openAndWait(*rig.sessions, saved));
    QVERIFY(checked.wait(60000));
    QVERIFY2(checked.at(0).at(0).toBool(), qPrintable(QString::number(checked.at(0).at(1).toDouble())));
    const auto scans = std::count_if(stream.begin(), stream.end(),
                                     [](const Measurement& m) { return std::holds_alternative<LaserScan>(m); });
    QCOMPARE(checked.at(0).at(3).toULongLong(), static_cast<qulonglong>(scans));  // every pose compared
    QTRY_VERIFY_WITH_TIMEOUT(!rig.sessions->holdsStoredView(), 10000);
  }

  void saveRunsOffTheGuiThreadWhileRecordingGoesOn() {
    QTemporaryDir dir;
    ScriptedPrompts answers;
    std::mutex mutex;
    std::condition_variable released;
    bool gui_delivered = false;
    Qt::HANDLE copy_thread = nullptr;
    auto held_copy = [&](SessionWriter& live, const std::string& dest) -> Result<void> {
      copy_thread = QThread::currentThreadId();
      std::unique_lock lock(mutex);
      if (!released.wait_for(lock, std::chrono::seconds(60), [&] { return gui_delivered; }))
        return makeError("the GUI thread delivered no event while the session was being saved");
      lock.unlock();
      return live.saveAs(dest);
    };
    SessionRig rig(dir.filePath("live"), answers.prompts(), {}, held_copy);
    QVERIFY(rig.sessions->start());
    const std::vector<Measurement> stream = testing::roomStream(300);
    for (int i = 0; i < 200; ++i) rig.feed(stream[i]);
    QVERIFY(rig.tags->addNamedTag("TAG1", "Kitchen door"));
    QSignalSpy finished(rig.sessions, &SessionController::saveFinished);
    QSignalSpy started(rig.sessions, &SessionController::saveStarted);
    const QString saved = dir.filePath("held.slamr"), second = dir.filePath("second.slamr");
    QVERIFY(rig.sessions->saveAs(saved));
    QCOMPARE(started.count(), 1);
    QVERIFY(rig.sessions->isSaving());
    QVERIFY(!rig.sessions->saveAs(second));  // one save at a time
    QVERIFY(!rig.sessions->newSession());    // nor is the session replaced under it
    QCOMPARE(answers.errors.size(), 1);
    for (int i = 200; i < 300; ++i) rig.feed(stream[i]);  // recording goes on
    bool saving_when_delivered = false;
    QMetaObject::invokeMethod(
        rig.sessions,
        [&] {
          saving_when_delivered = rig.sessions->isSaving();
          std::lock_guard lock(mutex);
          gui_delivered = true;
          released.notify_all();
        },
        Qt::QueuedConnection);
    QVERIFY(finished.wait(60000));
    QVERIFY(saving_when_delivered);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toString(), saved);
    QVERIFY(finished.at(0).at(1).toBool());
    QVERIFY(copy_thread != nullptr && copy_thread != QThread::currentThreadId());
    QVERIFY(!rig.sessions->isSaving());
    QCOMPARE(rig.sessions->documentPath(), saved);
    QVERIFY(!QFile::exists(second));
    QVERIFY(rig.sessions->isModified());  // the last 100 measurements are not in the file yet

    // The copy holds exactly what was recorded before Save, and the tag table.
    auto data = SessionReader::open(saved.toStdString());
    QVERIFY2(data.has_value(), data ? "" : data.error().message.c_str());
    QVERIFY(data->clean_shutdown);
    QCOMPARE(data->measurements.size(), std::size_t{200});
    for (std::size_t i = 0; i < 200; ++i) QVERIFY(testing::sameMeasurement(data->measurements[i], stream[i]));
    QCOMPARE(data->tags.size(), std::size_t{1});
    QCOMPARE(data->tags[0].name, std::string("Kitchen door"));

    // Saved again, the file holds every measurement once, in order.
    QVERIFY(saveAndWait(*rig.sessions));
    QVERIFY(!rig.sessions->isModified());
    auto all = SessionReader::open(saved.toStdString());
    QVERIFY(all.has_value());
    QCOMPARE(all->measurements.size(), stream.size());
    for (std::size_t i = 0; i < stream.size(); ++i) QVERIFY(testing::sameMeasurement(all->measurements[i], stream[i]));
    QVERIFY(rig.sessions->closeSession());
  }

  // A failed copy leaves the session unsaved and says why; the window's next save works.
  void failedSaveIsReportedAndLeavesTheSessionModified() {
    QTemporaryDir dir;
    ScriptedPrompts answers;
    SessionRig rig(dir.filePath("live"), answers.prompts());
    QVERIFY(rig.sessions->start());
    QVERIFY(rig.tags->addNamedTag("TAG1", "Kitchen door"));
    QVERIFY(!saveAndWait(*rig.sessions, dir.filePath("no/such/folder/x.slamr")));
    QVERIFY(!rig.sessions->isSaving());
    QVERIFY(rig.sessions->isModified());
    QVERIFY(rig.sessions->documentPath().isEmpty());
    QCOMPARE(answers.errors.size(), 1);
    QVERIFY2(answers.errors[0].contains("x.slamr"), qPrintable(answers.errors[0]));
    QVERIFY(saveAndWait(*rig.sessions, dir.filePath("x.slamr")));
    QVERIFY(!rig.sessions->isModified());
  }

  void killedRecordingIsRecovered() {
    QTemporaryDir dir;
    const QString live_dir = dir.filePath("live");
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("QT_QPA_PLATFORM", "offscreen");
    child.setProcessEnvironment(environment);
    child.start(QStringLiteral(SLAMR_SESSION_HELPER), {live_dir});
    QVERIFY2(child.waitForStarted(10000), qPrintable(child.errorString()));
    int recorded = 0;
    QByteArray output;
    auto readCount = [&] {
      output += child.readAllStandardOutput();
      qsizetype end = output.lastIndexOf('\n');
      if (end < 0) return;
      const qsizetype begin = output.lastIndexOf('\n', end - 1) + 1;
      const QByteArray line = output.mid(begin, end - begin);
      if (line.startsWith("recorded ")) recorded = line.mid(9).toInt();
    };
    while (recorded < 600 && child.state() == QProcess::Running) {
      child.waitForReadyRead(10000);
      readCount();
    }
    QVERIFY2(recorded >= 600, "the helper did not record");
    const int recorded_well_before_kill = recorded;
    // Three commit intervals (1 s each) of slack: everything counted so far must survive the kill.
    QTest::qWait(3000);
    readCount();
    child.kill();  // SIGKILL
    QVERIFY(child.waitForFinished(10000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    const QStringList left = QDir(live_dir).entryList({QStringLiteral("recording-*.slamr")}, QDir::Files);
    QCOMPARE(left.size(), 1);
    const QString left_path = QDir(live_dir).filePath(left.front());
    auto flagged = needsRecovery(left_path.toStdString());
    QVERIFY(flagged.has_value() && *flagged);

    ScriptedPrompts answers;
    SessionRig rig(live_dir, answers.prompts());
    QVERIFY(rig.sessions->start());
    QSignalSpy rebuilt(rig.sessions, &SessionController::rebuildFinished);
    QVERIFY(rig.sessions->offerRecovery());
    QCOMPARE(answers.recover_asked, 1);
    QCOMPARE(rig.sessions->livePath(), QFileInfo(left_path).absoluteFilePath());
    QVERIFY(rig.sessions->isModified());  // recovered work is not in a user's file yet
    QCOMPARE(rig.tags->rowOf("TAG1") >= 0 ? rig.tags->entries()[rig.tags->rowOf("TAG1")].name : QString(),
             QStringLiteral("Kitchen door"));
    QCOMPARE(rig.tags->entries()[rig.tags->rowOf("TAG2")].name, QStringLiteral("Fire extinguisher, 2nd floor"));
    QVERIFY(rebuilt.wait(60000));
    const quint64 replayed = rebuilt.at(0).at(0).toULongLong();
    QVERIFY2(replayed >= quint64(recorded_well_before_kill),
             qPrintable(QStringLiteral("%1 recovered, %2 recorded 3 s before the kill").arg(replayed).arg(recorded_well_before_kill)));
    QVERIFY(replayed <= quint64(recorded + 4 * 20));
    // What the kill cost, for BENCHMARKS.md §8 (the 3 s bound above is slack for a loaded machine, not the aim).
    const double per_s = (recorded - recorded_well_before_kill) / 3.0;
    const double lost = std::max(0.0, double(recorded) - double(replayed));
    qInfo("SIGKILL: %llu of at least %d recorded measurements recovered; lost %.0f, %.2f s at %.0f per s",
          static_cast<unsigned long long>(replayed), recorded, lost, per_s > 0 ? lost / per_s : 0.0, per_s);

    // Saved, it is a clean file holding the same intact stream.
    const QString saved = dir.filePath("recovered.slamr");
    QVERIFY(saveAndWait(*rig.sessions, saved));
    auto data = SessionReader::open(saved.toStdString());
    QVERIFY(data.has_value());
    QVERIFY(!*needsRecovery(saved.toStdString()));
    QCOMPARE(data->measurements.size(), std::size_t(replayed));
    for (std::size_t i = 0; i < data->measurements.size(); ++i)
      QVERIFY(testing::sameMeasurement(data->measurements[i], testing::roomMeasurement(int(i))));

    // Closed on quit, the recording leaves nothing behind.
    QVERIFY(rig.sessions->closeSession());
    QVERIFY(QDir(live_dir).entryList({QStringLiteral("recording-*.slamr")}, QDir::Files).isEmpty());
  }

  void anotherWorkstationsRecordingIsNotOffered() {
    QTemporaryDir dir;
    ScriptedPrompts answers;
    SessionRig recording(dir.filePath("live"), answers.prompts());
    QVERIFY(recording.sessions->start());
    // Recording for an hour already: its lock is old, but its owner is alive.
    QFile lock(recording.sessions->livePath() + ".lock");
    QVERIFY(lock.open(QIODevice::ReadWrite));
    QVERIFY(lock.setFileTime(QDateTime::currentDateTime().addSecs(-3600), QFileDevice::FileModificationTime));
    lock.close();
    SessionRig other(dir.filePath("live"), answers.prompts());
    QVERIFY(other.sessions->start());
    QVERIFY(!other.sessions->offerRecovery());
    QCOMPARE(answers.recover_asked, 0);
    QVERIFY(QFile::exists(recording.sessions->livePath()));
  }

  void emptyLeftoverIsRemovedWithoutAsking() {
    QTemporaryDir dir;
    const QString live_dir = dir.filePath("live");
    QVERIFY(QDir().mkpath(live_dir));
    const QString leftover = QDir(live_dir).filePath("recording-20260101-000000-000-1.slamr");
    {
      // A snapshot of a recording that was opened and never written to: the file and its WAL, copied while open.
      const QString open_one = dir.filePath("open.slamr");
      auto writer = SessionWriter::create(open_one.toStdString());
      QVERIFY(writer.has_value() && (*writer)->flush());
      QVERIFY(QFile::copy(open_one, leftover));
      QVERIFY(QFile::copy(open_one + "-wal", leftover + "-wal"));
    }
    QVERIFY(*needsRecovery(leftover.toStdString()));
    ScriptedPrompts answers;
    SessionRig rig(live_dir, answers.prompts());
    QVERIFY(rig.sessions->start());
    QVERIFY(!rig.sessions->offerRecovery());
    QCOMPARE(answers.recover_asked, 0);
    QVERIFY(!QFile::exists(leftover));
  }

  void unsavedChangesAreAskedAbout() {
    QTemporaryDir dir;
    ScriptedPrompts answers;
    SessionRig rig(dir.filePath("live"), answers.prompts());
    QVERIFY(rig.sessions->start());
    QVERIFY(rig.sessions->newSession());  // nothing to lose: no question
    QCOMPARE(answers.unsaved_asked, 0);
    QVERIFY(rig.tags->addNamedTag("TAG9", "Lab"));
    QVERIFY(rig.sessions->isModified());
    const QString live = rig.sessions->livePath();

    answers.unsaved = UnsavedChoice::Cancel;
    QVERIFY(!rig.sessions->newSession());
    QVERIFY(!rig.sessions->closeSession());
    QCOMPARE(rig.tags->rowCount(), 1);
    QCOMPARE(rig.sessions->livePath(), live);

    answers.unsaved = UnsavedChoice::Save;
    answers.save_path = dir.filePath("lab.slamr");
    QVERIFY(rig.sessions->newSession());  // saved through Save As, then replaced
    QCOMPARE(answers.unsaved_asked, 3);
    QCOMPARE(rig.tags->rowCount(), 0);
    QVERIFY(!QFile::exists(live));
    auto data = SessionReader::open(answers.save_path.toStdString());
    QVERIFY(data.has_value());
    QCOMPARE(data->tags.size(), std::size_t{1});
    QCOMPARE(data->tags[0].name, std::string("Lab"));

    answers.unsaved = UnsavedChoice::Discard;
    QVERIFY(rig.tags->addNamedTag("TAG8", "Hall"));
    QVERIFY(openAndWait(*rig.sessions, answers.save_path));
    QCOMPARE(rig.tags->rowCount(), 1);
    QCOMPARE(rig.tags->entries()[0].name, QStringLiteral("Lab"));
  }

  void refusedFileChangesNothing() {
    QTemporaryDir dir;
    ScriptedPrompts answers;
    SessionRig rig(dir.filePath("live"), answers.prompts());
    QVERIFY(rig.sessions->start());
    QVERIFY(rig.tags->addNamedTag("TAG9", "Lab"));
    const QString live = rig.sessions->livePath();
    QFile junk(dir.filePath("junk.slamr"));
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write("not a session at all, not even SQLite");
    junk.close();
    QVERIFY(!openAndWait(*rig.sessions, junk.fileName()));
    QVERIFY(!openAndWait(*rig.sessions, dir.filePath("missing.slamr")));
    QCOMPARE(QDir(dir.filePath("live")).entryList({"*.slamr"}, QDir::Files).size(), 1);  // no copy left behind
    QCOMPARE(answers.errors.size(), 2);
    QVERIFY2(answers.errors[0].contains("junk.slamr"), qPrintable(answers.errors[0]));
    QCOMPARE(rig.sessions->livePath(), live);
    QCOMPARE(rig.tags->rowCount(), 1);
    QVERIFY(rig.sessions->isModified());
    QVERIFY(rig.sessions->documentPath().isEmpty());
  }

  void recorderPutsEachMeasurementInExactlyOneFile() {
    QTemporaryDir dir;
    SessionRecorder recorder;
    const std::string first = dir.filePath("a.slamr").toStdString(), second = dir.filePath("b.slamr").toStdString();
    recorder.record(testing::roomMeasurement(0));  // no file yet: not recorded
    QVERIFY(!recorder.setWriter(std::shared_ptr<SessionWriter>(std::move(*SessionWriter::create(first)))));
    for (int i = 1; i <= 150; ++i) recorder.record(testing::roomMeasurement(i));
    auto previous = recorder.setWriter(std::shared_ptr<SessionWriter>(std::move(*SessionWriter::create(second))));
    QVERIFY(previous && previous->close());
    for (int i = 151; i <= 200; ++i) recorder.record(testing::roomMeasurement(i));
    QCOMPARE(recorder.recorded(), std::uint64_t{50});
    auto last = recorder.setWriter(nullptr);
    QVERIFY(last && last->close());
    auto a = SessionReader::open(first);
    auto b = SessionReader::open(second);
    QVERIFY(a && b);
    QCOMPARE(a->measurements.size(), std::size_t{150});
    QCOMPARE(b->measurements.size(), std::size_t{50});
    QVERIFY(testing::sameMeasurement(a->measurements.front(), testing::roomMeasurement(1)));
    QVERIFY(testing::sameMeasurement(b->measurements.front(), testing::roomMeasurement(151)));
    QVERIFY(testing::sameMeasurement(b->measurements.back(), testing::roomMeasurement(200)));
  }

  void recentFilesAreBoundedAndPruned() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    RecentFiles recent(settings);
    QStringList made;
    for (int i = 0; i < 10; ++i) {
      made << dir.filePath(QStringLiteral("s%1.slamr").arg(i));
      QFile file(made.back());
      QVERIFY(file.open(QIODevice::WriteOnly));
      recent.add(made.back());
    }
    recent.add(made[3]);  // again: moves to the front, no duplicate
    QStringList files = recent.files();
    QCOMPARE(files.size(), RecentFiles::kMaxEntries);
    QCOMPARE(files.front(), made[3]);
    QCOMPARE(files.count(made[3]), 1);
    QVERIFY(!files.contains(made[0]));
    QFile::remove(made[9]);
    files = recent.files();
    QVERIFY(!files.contains(made[9]));
    QCOMPARE(files.size(), RecentFiles::kMaxEntries - 1);
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::SessionControllerTest)
#include "session_controller_test.moc"
