#include "app/workstation/session_controller.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLockFile>
#include <QStandardPaths>
#include <QThread>
#include <QPointer>
#include <QTimer>

#include <algorithm>
#include <optional>

#include "app/workstation/export_jobs.h"
#include "app/workstation/rebuild_stream.h"
#include "app/workstation/session_recorder.h"
#include "core/io/session/session_reader.h"
#include "core/io/session/session_save_as.h"
#include "core/runtime/log_replay.h"
#include "core/eval/trajectory_compare.h"
#include "core/runtime/slam_worker.h"
#include "widgets/tag_table_model.h"

namespace slamr {
namespace {

// The user's file a live recording belongs to, so a recovered recording keeps its name.
constexpr char kDocumentParam[] = "session.document_path";
const QString kLivePattern = QStringLiteral("recording-*.slamr");

std::string utf8(const QString& s) { return s.toStdString(); }

std::vector<TagRecord> tagRecords(const std::vector<TagEntry>& entries) {
  std::vector<TagRecord> records;
  records.reserve(entries.size());
  for (const TagEntry& e : entries) {
    records.push_back({utf8(e.tag_id), utf8(e.name), e.has_position, e.x_m, e.y_m, e.reads, e.last_seen_s, e.moves});
  }
  return records;
}

std::vector<TagEntry> tagEntries(const std::vector<TagRecord>& records) {
  std::vector<TagEntry> entries;
  entries.reserve(records.size());
  for (const TagRecord& r : records) {
    entries.push_back({QString::fromStdString(r.tag_id), QString::fromStdString(r.name), r.has_position, r.x_m, r.y_m,
                       r.reads, r.last_seen_s, r.moves});
  }
  return entries;
}

TrajectoryPtr trajectoryPoints(const std::vector<TimedPose>& poses) {
  auto points = std::make_shared<std::vector<TrajectoryPoint>>();
  points->reserve(poses.size());
  for (const TimedPose& p : poses) points->push_back({p.time_s, p.pose});
  return points;
}

// SQLite's WAL files go with the database.
void removeSessionFiles(const QString& path) {
  for (const QString& suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")}) QFile::remove(path + suffix);
}

std::string paramValue(const KeyValues& params, const char* key) {
  for (const auto& [k, v] : params)
    if (k == key) return v;
  return {};
}

}  // namespace

// The autosave file being recorded into, and the lock that tells other instances it is in use.
struct SessionController::Live {
  QString path;
  std::shared_ptr<SessionWriter> writer;
  std::unique_ptr<QLockFile> lock;
};

SessionController::SessionController(SlamWorker& worker, TagTableModel& tags, SessionPrompts prompts, LogSink log,
                                     SessionControllerOptions options, QObject* parent)
    : QObject(parent),
      m_worker(worker),
      m_tags(tags),
      m_prompts(std::move(prompts)),
      m_log(std::move(log)),
      m_options(std::move(options)),
      m_rebuild(std::make_unique<LogReplay>(worker, ReplayOptions{})) {
  // The first measurement after a save arrives on a device thread: the modified flag is set on ours.
  m_recorder = std::make_shared<SessionRecorder>(m_log, [this] {
    QMetaObject::invokeMethod(this, [this] { setModified(true); }, Qt::QueuedConnection);
  });
  m_snapshot_timer = new QTimer(this);
  connect(m_snapshot_timer, &QTimer::timeout, this, &SessionController::writeSnapshots);
  m_snapshot_timer->start(m_options.snapshot_interval_ms);
  constexpr auto queued = Qt::QueuedConnection;
  connect(&worker, &SlamWorker::mapUpdated, this, [this](GridSnapshotPtr map) {
    m_map = std::move(map);
    m_map_dirty = true;
  }, queued);
  connect(&worker, &SlamWorker::trajectoryUpdated, this, [this](TrajectoryPtr trajectory) {
    m_trajectory = std::move(trajectory);
    m_trajectory_dirty = true;
  }, queued);
  connect(m_tags.undoStack(), &QUndoStack::indexChanged, this, [this] { onTagsChanged(true); });
  connect(&m_tags, &QAbstractItemModel::dataChanged, this, [this] { onTagsChanged(false); });
  connect(&m_tags, &QAbstractItemModel::rowsInserted, this, [this] { onTagsChanged(false); });
  connect(&m_tags, &QAbstractItemModel::rowsRemoved, this, [this] { onTagsChanged(false); });
  connect(m_rebuild.get(), &LogReplay::progressChanged, this, &SessionController::rebuildProgress);
  connect(m_rebuild.get(), &LogReplay::finished, this, &SessionController::onRebuildFinished);
}

SessionController::~SessionController() {
  if (m_loader) m_loader->wait();
  m_rebuild.reset();  // joins the rebuild thread
  if (!m_live) return;
  if (m_modified) writeSnapshots();
  m_recorder->setWriter(nullptr);  // also waits for the posted writes and a save under way
  (void)m_live->writer->close();
  // Unsaved work stays on disk (closed cleanly); the next start offers it like a crashed recording.
  if (!m_modified) removeSessionFiles(m_live->path);
}

std::function<void(const Measurement&)> SessionController::measurementTap() const {
  return [recorder = m_recorder](const Measurement& m) { recorder->record(m); };
}

QString SessionController::autosaveDir() const {
  if (!m_options.autosave_dir.isEmpty()) return m_options.autosave_dir;
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/sessions");
}

QString SessionController::livePath() const { return m_live ? m_live->path : QString(); }

QString SessionController::displayName() const {
  return m_document_path.isEmpty() ? tr("Untitled") : QFileInfo(m_document_path).fileName();
}

Result<QString> SessionController::newLivePath() const {
  const QString dir = autosaveDir();
  if (!QDir().mkpath(dir)) return std::unexpected(Error{utf8(tr("cannot create the folder %1").arg(dir))});
  const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"));
  return QStringLiteral("%1/recording-%2-%3.slamr").arg(dir, stamp).arg(QCoreApplication::applicationPid());
}

Result<std::unique_ptr<SessionController::Live>> SessionController::createLive() {
  auto path = newLivePath();
  if (!path) return std::unexpected(path.error());
  return liveWriter(*path, false);
}

// Locked first, so another instance looking for leftovers never takes the file for an abandoned one.
Result<std::unique_ptr<SessionController::Live>> SessionController::liveWriter(const QString& path, bool existing) {
  auto live = std::make_unique<Live>();
  live->lock = std::make_unique<QLockFile>(path + QStringLiteral(".lock"));
  live->lock->setStaleLockTime(0);
  if (!live->lock->tryLock(0)) return std::unexpected(Error{utf8(tr("%1 is in use by another workstation").arg(path))});
  auto writer = existing ? SessionWriter::openExisting(utf8(path), m_options.writer)
                         : SessionWriter::create(utf8(path), m_options.writer);
  if (!writer) return std::unexpected(writer.error());
  live->path = path;
  live->writer = std::move(*writer);
  return live;
}

// Makes `live` the file recorded into; the previous live file is closed and removed.
void SessionController::install(std::unique_ptr<Live> live) {
  discardLive();
  m_recorder->setWriter(live->writer);
  m_live = std::move(live);
}

void SessionController::discardLive() {
  if (!m_live) return;
  m_recorder->setWriter(nullptr);
  if (auto closed = m_live->writer->close(); !closed) logTo(m_log, LogLevel::Warning, closed.error().message);
  m_live->writer.reset();
  removeSessionFiles(m_live->path);
  m_live.reset();  // unlocks
}

bool SessionController::start() {
  auto live = createLive();
  if (!live) {
    fail(tr("Cannot record the session: %1").arg(QString::fromStdString(live.error().message)));
    return false;
  }
  install(std::move(*live));
  m_session_options = m_new_options;
  (void)m_live->writer->setOptions(m_session_options);
  emit stateChanged();
  return true;
}

bool SessionController::offerRecovery() {
  if (isSaving()) return false;  // offered at start-up, before any save; never over one
  QFileInfoList leftovers;
  for (const QFileInfo& info : QDir(autosaveDir()).entryInfoList({kLivePattern}, QDir::Files, QDir::Time)) {
    if (info.absoluteFilePath() == QFileInfo(livePath()).absoluteFilePath()) continue;
    QLockFile lock(info.absoluteFilePath() + QStringLiteral(".lock"));
    lock.setStaleLockTime(0);  // only a dead owner makes a lock stale, however long a recording runs
    if (!lock.tryLock(0)) continue;  // another workstation is recording into it
    lock.unlock();
    leftovers.append(info);
  }
  if (leftovers.isEmpty()) return false;
  const QString path = leftovers.front().absoluteFilePath();  // the newest; older ones are offered next time
  auto data = SessionReader::open(utf8(path), m_log);
  if (!data) {
    logTo(m_log, LogLevel::Warning, data.error().message);
    return false;
  }
  if (data->measurements.empty() && data->tags.empty()) {  // nothing was recorded: nothing to offer
    removeSessionFiles(path);
    QFile::remove(path + QStringLiteral(".lock"));
    return offerRecovery();
  }
  const QString document = QString::fromStdString(paramValue(data->params, kDocumentParam));
  const QString name = document.isEmpty() ? tr("Untitled") : QFileInfo(document).fileName();
  // The last commit went to the WAL beside the file (when there is one): that is when recording stopped.
  QDateTime stopped_at = leftovers.front().lastModified();
  if (const QFileInfo wal(path + QStringLiteral("-wal")); wal.exists()) stopped_at = std::max(stopped_at, wal.lastModified());
  if (!m_prompts.recover || !m_prompts.recover(stopped_at, name)) {
    removeSessionFiles(path);
    QFile::remove(path + QStringLiteral(".lock"));
    logTo(m_log, LogLevel::Info, utf8(tr("Discarded the unclosed recording %1").arg(path)));
    return false;
  }
  auto live = liveWriter(path, true);
  if (!live) {
    fail(tr("Cannot recover %1: %2").arg(path, QString::fromStdString(live.error().message)));
    return false;
  }
  emit aboutToReplace();
  cancelRebuild();
  install(std::move(*live));
  m_document_path = document;
  logTo(m_log, LogLevel::Info,
        utf8(tr("Recovered %1 measurement(s) and %2 tag(s) from %3")
                 .arg(data->measurements.size()).arg(data->tags.size()).arg(path)));
  restore(std::move(*data));
  setModified(true);  // recovered work is not in the user's file yet
  return true;
}

bool SessionController::newSession() {
  if (refuseWhileSaving(tr("start a new session"))) return false;
  if (!confirmReplace()) return false;
  auto live = createLive();
  if (!live) {
    fail(tr("Cannot start a new session: %1").arg(QString::fromStdString(live.error().message)));
    return false;
  }
  emit aboutToReplace();
  cancelRebuild();
  install(std::move(*live));
  m_document_path.clear();
  m_session_options = m_new_options;
  (void)m_live->writer->setOptions(m_session_options);
  m_stored_measurements = 0;
  m_holding_view = false;
  m_restoring_tags = true;
  m_tags.resetEntries({});
  m_restoring_tags = false;
  resetWorker(m_session_options);
  m_map.reset();
  m_trajectory.reset();
  m_map_dirty = m_trajectory_dirty = false;
  m_modified = false;
  emit cleared();
  emit stateChanged();
  return true;
}

// The slow part of Open, done off the GUI thread: read the file and copy it to be the new live recording.
struct SessionController::Loaded {
  QString path;
  QString live_path;
  int generation = 0;
  Result<SessionData> data = makeError({});
  Result<void> copied = makeError({});
};

bool SessionController::open(const QString& path) {
  if (m_loader && m_loader->isRunning()) return false;
  if (refuseWhileSaving(tr("open %1").arg(path))) return false;
  if (!confirmReplace()) return false;
  auto live_path = newLivePath();
  if (!live_path) {
    fail(tr("Cannot open the session %1: %2").arg(path, QString::fromStdString(live_path.error().message)));
    return false;
  }
  auto loaded = std::make_shared<Loaded>();
  loaded->path = path;
  loaded->live_path = *live_path;
  loaded->generation = ++m_load_generation;
  m_loader.reset(QThread::create([loaded, log = m_log] {
    loaded->data = SessionReader::open(utf8(loaded->path), log);
    // Recording goes on in a copy: the user's file changes only when they save.
    if (loaded->data) loaded->copied = saveSessionAs(utf8(loaded->path), utf8(loaded->live_path));
  }));
  connect(m_loader.get(), &QThread::finished, this, [this, loaded] { finishOpen(*loaded); });
  emit openStarted(path);
  m_loader->start();
  return true;
}

void SessionController::finishOpen(Loaded& loaded) {
  const QString& path = loaded.path;
  if (loaded.generation != m_load_generation) {  // the session was closed meanwhile
    removeSessionFiles(loaded.live_path);
    return;
  }
  Result<std::unique_ptr<Live>> live = makeError({});
  if (!loaded.data) live = std::unexpected(loaded.data.error());
  else if (!loaded.copied) live = std::unexpected(loaded.copied.error());
  else live = liveWriter(loaded.live_path, true);
  if (!live) {
    removeSessionFiles(loaded.live_path);
    fail(tr("Cannot open the session: %1").arg(QString::fromStdString(live.error().message)));
    emit openFinished(path, false);
    return;
  }
  SessionData& data = *loaded.data;
  emit aboutToReplace();
  cancelRebuild();
  install(std::move(*live));
  m_document_path = QFileInfo(path).absoluteFilePath();
  (void)m_live->writer->setParam(kDocumentParam, utf8(m_document_path));
  logTo(m_log, LogLevel::Info,
        utf8(tr("Opened %1: %2 measurement(s), %3 tag(s)").arg(path).arg(data.measurements.size()).arg(data.tags.size())));
  restore(std::move(data));
  m_modified = false;
  m_recorder->markSaved();
  emit stateChanged();
  emit fileUsed(m_document_path);
  emit openFinished(path, true);
}

bool SessionController::openWithDialog() {
  const QString path = m_prompts.openPath ? m_prompts.openPath() : QString();
  return !path.isEmpty() && open(path);
}

// Shows the stored view at once, then rebuilds the estimator from the stored measurements.
void SessionController::restore(SessionData data) {
  m_restoring_tags = true;
  m_tags.resetEntries(tagEntries(data.tags));
  m_restoring_tags = false;
  m_session_options = data.options;
  resetWorker(m_session_options);
  GridSnapshotPtr map = data.map ? std::make_shared<const GridSnapshot>(std::move(*data.map)) : nullptr;
  TrajectoryPtr trajectory = trajectoryPoints(data.trajectory);
  m_stored_trajectory = trajectory;
  m_map.reset();
  m_trajectory.reset();
  m_map_dirty = m_trajectory_dirty = false;
  m_stored_measurements = data.measurements.size();
  m_holding_view = map != nullptr || !data.trajectory.empty() || !data.measurements.empty();
  emit restored(map, trajectory);
  if (!data.measurements.empty()) startRebuild(std::move(data.measurements), std::move(data.relocalisations));
}

// The stored runs in the order the live session mapped them: each continued run from where it was localised
// (rebuild_stream.h). The hand-over blocks the replay thread, never this one.
void SessionController::startRebuild(std::vector<Measurement> measurements, std::vector<RelocalisationRecord> records) {
  SlamWorker* worker = &m_worker;
  auto stream =
      std::make_shared<RebuildStream>(std::move(measurements), std::move(records), [worker](const Pose2D& start_map) {
        return worker->continueAtAndWait(start_map);
      });
  MeasurementSource source;
  source.next = [stream] { return stream->next(); };
  source.fraction = [stream] { return stream->fraction(); };
  m_rebuilding = true;
  ++m_rebuilds_pending;
  m_rebuild->start(std::move(source));
}

void SessionController::onRebuildFinished(quint64 measurements, bool cancelled) {
  if (--m_rebuilds_pending > 0) return;  // a cancelled rebuild's late report
  m_rebuilding = false;
  emit rebuildFinished(measurements, cancelled);
  if (!cancelled) releaseViewWhenIdle();
}

// The replay has handed everything over; the worker may still be working through its queue.
void SessionController::releaseViewWhenIdle() {
  if (m_rebuilding || !m_holding_view) return;
  if (m_worker.stats().queued > 0) {
    QTimer::singleShot(50, this, &SessionController::releaseViewWhenIdle);
    return;
  }
  // The rebuilt state is published, then checked against the stored one before it may replace it on screen:
  // posted in that order to this thread, so checkRebuild() sees the final trajectory.
  QPointer<SessionController> self(this);
  SlamWorker* worker = &m_worker;
  QMetaObject::invokeMethod(worker, [worker, self] {
    worker->finishInput();
    if (self) QMetaObject::invokeMethod(self.data(), &SessionController::checkRebuild, Qt::QueuedConnection);
  }, Qt::QueuedConnection);
}

void SessionController::checkRebuild() {
  if (!m_holding_view) return;  // mapping went on meanwhile: the live view already took over
  const auto pairs = [](const TrajectoryPtr& t) {
    std::vector<std::pair<double, Pose2D>> out;
    if (t) for (const TrajectoryPoint& p : *t) out.emplace_back(p.time_s, p.pose);
    return out;
  };
  const TrajectoryDifference d = compareByTime(pairs(m_stored_trajectory), pairs(m_trajectory));
  // A session that stored no trajectory has nothing to disagree with.
  const bool same = !m_stored_trajectory || m_stored_trajectory->empty() ||
                    d.within(kSameRunPosition_m, kSameRunHeading_rad);
  emit rebuildChecked(same, d.max_position_m, d.max_heading_rad, d.matched);
  if (!same) return;  // the stored map stays until the devices continue (yieldWorker)
  m_holding_view = false;
  QMetaObject::invokeMethod(&m_worker, &SlamWorker::flush, Qt::QueuedConnection);  // now the view takes it
}

void SessionController::cancelRebuild() {
  if (!m_rebuild->isRunning()) return;
  m_rebuild->cancel();
  m_rebuild->wait();  // the replay thread notices within one step and never waits on this thread
  m_rebuilding = false;
}

bool SessionController::continueMapping() {
  if (m_rebuilding) {
    logTo(m_log, LogLevel::Warning, utf8(tr("Devices started before the session was rebuilt: mapping goes on from "
                                             "the part replayed so far")));
  }
  yieldWorker();
  return hasMeasurements();
}

bool SessionController::hasMeasurements() const { return m_stored_measurements > 0 || m_recorder->recorded() > 0; }

std::uint64_t SessionController::measurementCount() const { return m_stored_measurements + m_recorder->recorded(); }

void SessionController::recordRelocalisation(const RelocalisationRecord& record) {
  if (!m_live) return;
  m_recorder->post([writer = m_live->writer, record, log = m_log] {
    if (auto written = writer->addRelocalisation(record); !written) {
      logTo(log, LogLevel::Error, "session: " + written.error().message);
    }
  });
  setModified(true);
}

void SessionController::yieldWorker() {
  cancelRebuild();
  m_holding_view = false;
}

bool SessionController::confirmReplace() {
  if (!m_modified || !m_prompts.unsaved) return true;
  switch (m_prompts.unsaved(displayName())) {
    case UnsavedChoice::Save: return save() && waitForSave();
    case UnsavedChoice::Discard: return true;
    case UnsavedChoice::Cancel: return false;
  }
  return false;
}

bool SessionController::save() {
  if (m_document_path.isEmpty()) return saveAsWithDialog();
  return saveTo(m_document_path);
}

bool SessionController::saveAs(const QString& path) { return !path.isEmpty() && saveTo(QFileInfo(path).absoluteFilePath()); }

bool SessionController::saveAsWithDialog() {
  const QString suggested = m_document_path.isEmpty() ? tr("session.slamr") : QFileInfo(m_document_path).fileName();
  const QString path = m_prompts.savePath ? m_prompts.savePath(suggested) : QString();
  return saveAs(path);
}

// What a save under way writes and, once the recorder's thread has made the copy, its outcome.
struct SessionController::PendingSave {
  QString path;
  std::uint64_t changes_at_start = 0;
  std::optional<Result<void>> result;  // set on the recorder's thread; read after drain() or its report
};

bool SessionController::saveTo(const QString& path) {
  if (!m_live) return false;
  if (isSaving()) {
    logTo(m_log, LogLevel::Warning,
          utf8(tr("A save to %1 is under way: %2 is not saved now").arg(m_pending_save->path, path)));
    return false;
  }
  auto pending = std::make_shared<PendingSave>();
  pending->path = path;
  pending->changes_at_start = m_changes;
  m_pending_save = pending;
  writeTags();
  writeSnapshots();
  // The copy holds every measurement recorded before this point; later ones make the session modified again.
  m_recorder->markSaved();
  auto copy = m_options.save_copy ? m_options.save_copy
                                  : [](SessionWriter& live, const std::string& dest) { return live.saveAs(dest); };
  m_recorder->post([this, pending, copy, writer = m_live->writer, dest = utf8(path)] {
    Result<void> result = writer->setParam(kDocumentParam, dest);
    if (result) result = copy(*writer, dest);
    pending->result = std::move(result);
    QMetaObject::invokeMethod(this, [this, pending] { finishSave(pending); }, Qt::QueuedConnection);
  });
  logTo(m_log, LogLevel::Info, utf8(tr("Saving the session to %1…").arg(path)));
  emit saveStarted(path);
  return true;
}

// On the GUI thread, once: from the recorder's report, or from waitForSave() (the report then finds it done).
void SessionController::finishSave(const std::shared_ptr<PendingSave>& pending) {
  if (m_pending_save != pending || !pending->result) return;
  m_pending_save.reset();
  if (!*pending->result) {
    m_modified = true;  // not in the user's file
    fail(tr("Cannot save the session: %1").arg(QString::fromStdString(pending->result->error().message)));
    emit stateChanged();
    emit saveFinished(pending->path, false);
    return;
  }
  m_document_path = pending->path;
  // Changed while the copy was made (an edit, or a measurement whose report is still queued): still unsaved.
  m_modified = m_changes != pending->changes_at_start || m_recorder->hasNewSinceSave();
  logTo(m_log, LogLevel::Info, utf8(tr("Session saved to %1").arg(pending->path)));
  emit stateChanged();
  emit fileUsed(pending->path);
  emit saveFinished(pending->path, true);
}

bool SessionController::waitForSave() {
  if (!m_pending_save) return true;
  const std::shared_ptr<PendingSave> pending = m_pending_save;
  m_recorder->drain();  // the copy is made on the recorder's thread
  finishSave(pending);
  return pending->result && *pending->result;
}

bool SessionController::refuseWhileSaving(const QString& action) {
  if (!isSaving()) return false;
  fail(tr("Cannot %1 while the session is being saved to %2: try again when the save has finished")
           .arg(action, m_pending_save->path));
  return true;
}

bool SessionController::closeSession() {
  waitForSave();  // quitting: the save under way finishes first (its outcome is reported as usual)
  if (!confirmReplace()) return false;
  if (m_loader) m_loader->wait();
  ++m_load_generation;  // an Open still to be finished is dropped
  cancelRebuild();
  discardLive();
  m_modified = false;
  return true;
}

void SessionController::onTagsChanged(bool user_edit) {
  if (m_restoring_tags || !m_live) return;
  writeTags();
  // Only the user's edits count: merged positions follow from measurements, which count themselves
  // (and those replayed from the file are not a change at all).
  if (user_edit) setModified(true);
}

// Posted to the recorder's thread: the GUI thread only copies the table (the SQLite writes of a map and
// a trajectory took up to 13 ms of the GUI thread every 5 s, bench/gui_stall).
void SessionController::writeTags() {
  if (!m_live) return;
  m_recorder->post([writer = m_live->writer, tags = tagRecords(m_tags.entries()), log = m_log] {
    if (auto written = writer->setTags(tags); !written) logTo(log, LogLevel::Error, "session: " + written.error().message);
  });
}

// The stored map and trajectory stay until the rebuilt ones replace them.
void SessionController::writeSnapshots() {
  if (!m_live || m_holding_view) return;
  GridSnapshotPtr map = m_map_dirty ? m_map : nullptr;
  TrajectoryPtr trajectory = m_trajectory_dirty ? m_trajectory : nullptr;
  m_map_dirty = m_trajectory_dirty = false;
  if (!map && !trajectory) return;
  m_recorder->post([writer = m_live->writer, map, trajectory, log = m_log] {
    if (map)
      if (auto written = writer->setMap(*map); !written) logTo(log, LogLevel::Error, written.error().message);
    if (trajectory)
      if (auto written = writer->setTrajectory(timedPosesOf(*trajectory)); !written)
        logTo(log, LogLevel::Error, written.error().message);
  });
}

void SessionController::setModified(bool modified) {
  if (modified) ++m_changes;
  if (m_modified == modified) return;
  m_modified = modified;
  emit stateChanged();
}

void SessionController::resetWorker(const SlamOptions& options) { m_worker.resetAndWait(options); }

void SessionController::fail(const QString& message) {
  logTo(m_log, LogLevel::Error, utf8(message));
  if (m_prompts.error) m_prompts.error(message);
}

}  // namespace slamr
