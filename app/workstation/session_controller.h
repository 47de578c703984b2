#pragma once
// File → New / Open / Save / Save As and crash recovery. The live session is always recorded into an
// autosave file (crash-safe, see docs/session_format.md); Save and Save As copy it atomically to the
// user's file, Open copies the user's file into a new autosave file and continues it there, so the
// user's file changes only when they save. Opening shows the stored map, trajectory and tags at once and
// replays the stored measurements through the worker to rebuild the estimator, so mapping can go on (each
// continued run from where it was localised, as live: rebuild_stream.h).
// Every write to the live file (tags, map, trajectory, Save's copy) runs on the recorder's thread, in
// order with the measurements: Save returns at once and the window keeps working while the copy is made.
#include <QObject>
#include <QString>

#include <cstdint>
#include <functional>
#include <memory>

#include "app/workstation/session_prompts.h"
#include "core/common/log_sink.h"
#include "core/io/session/relocalisation_record.h"
#include "core/io/session/session_writer.h"
#include "core/runtime/runtime_types.h"
#include "core/types/slam_options.h"

class QLockFile;
class QThread;
class QTimer;

namespace slamr {

class LogReplay;
class SessionRecorder;
class SlamWorker;
class TagTableModel;
struct SessionData;

struct SessionControllerOptions {
  QString autosave_dir;             // live recordings; empty: <AppDataLocation>/sessions
  int snapshot_interval_ms = 5000;  // trajectory and map are written this often; tags on every change
  SessionWriterOptions writer;      // its commit interval is the most a crash can lose
  // How Save copies the live file to the user's (default: SessionWriter::saveAs). Runs on the
  // recorder's thread; a test holds it there to watch the window while a save is under way.
  std::function<Result<void>(SessionWriter& live, const std::string& dest_path)> save_copy;
};

class SessionController : public QObject {
  Q_OBJECT

 public:
  // `worker` must live on its own, running thread (it is reset with SlamWorker::resetAndWait).
  SessionController(SlamWorker& worker, TagTableModel& tags, SessionPrompts prompts, LogSink log,
                    SessionControllerOptions options = {}, QObject* parent = nullptr);
  ~SessionController() override;  // closes the live file; an unmodified one is removed

  // For DeviceController::setMeasurementTap: thread-safe, and keeps the recorder alive while held.
  std::function<void(const Measurement&)> measurementTap() const;

  // The options a new session records (and the worker is reset with).
  void setSlamOptions(const SlamOptions& options) { m_new_options = options; }
  const SlamOptions& sessionOptions() const { return m_session_options; }

  bool start();          // the first, empty live session; call once
  bool offerRecovery();  // a recording another run left behind: ask, then recover or discard it
  bool newSession();     // false when the user cancels or the file cannot be created
  // Reads and copies the file off the GUI thread: true when that started; openFinished() tells the outcome.
  bool open(const QString& path);
  bool openWithDialog();
  // Save and Save As start the copy on the recorder's thread and return whether it started (false when
  // another save is under way, or there is no path); saveFinished() tells the outcome.
  bool save();
  bool saveAs(const QString& path);
  bool saveAsWithDialog();
  bool isSaving() const { return m_pending_save != nullptr; }
  // Blocks until the save under way is finished and reported; its outcome (true when none is under way).
  // Only where the session is about to go anyway (quit, the unsaved-changes prompt).
  bool waitForSave();
  bool closeSession();   // on quit: asks about unsaved changes; true = close (the live file is removed)

  QString documentPath() const { return m_document_path; }  // empty until saved or opened
  QString displayName() const;
  QString livePath() const;
  bool isModified() const { return m_modified; }
  // The view shows a stored map (being rebuilt, or a session without measurements): keep the worker's
  // maps and trajectories off the canvas until this is false.
  bool holdsStoredView() const { return m_holding_view; }
  // Devices are starting: true when the worker's state belongs to this session and must be kept
  // (mapping continues); stops a rebuild still running and releases the stored view.
  bool continueMapping();
  bool hasMeasurements() const;  // stored in the opened file or recorded since
  // Measurements the session holds: the opened file's and those recorded since (the next one's row index).
  std::uint64_t measurementCount() const;
  // The session came from a file with measurements (opened or recovered): a robot started now may stand anywhere
  // in its map, so it is relocalised there, the simulated one too.
  bool continuesStoredRun() const { return m_stored_measurements > 0; }
  // A continued run was localised in the map: written to the live file in order with the measurements.
  void recordRelocalisation(const RelocalisationRecord& record);
  // Another feed (a CARMEN replay) takes over the worker: stop the rebuild and release the stored view.
  void yieldWorker();
  void cancelRebuild();

 signals:
  void openStarted(const QString& path);
  void openFinished(const QString& path, bool ok);  // ok: the session is shown and being rebuilt
  void aboutToReplace();  // stop devices and replays now: the worker is about to be reset
  void cleared();         // a new, empty session
  void restored(slamr::GridSnapshotPtr map, slamr::TrajectoryPtr trajectory);  // show at once
  void rebuildProgress(double fraction);
  void rebuildFinished(quint64 measurements, bool cancelled);
  // The rebuild against what the session stored: the same (within 1 mm and 0.05° at every stored pose), and
  // the rebuilt map is shown; or not, and the stored map stays on screen until mapping goes on.
  void rebuildChecked(bool same, double max_position_m, double max_heading_rad, quint64 poses);
  void stateChanged();    // name or modified flag
  void fileUsed(const QString& path);  // opened or saved: for the recent files
  void saveStarted(const QString& path);
  void saveFinished(const QString& path, bool ok);

 private:
  struct Live;
  struct Loaded;
  struct PendingSave;
  Result<QString> newLivePath() const;
  Result<std::unique_ptr<Live>> createLive();
  Result<std::unique_ptr<Live>> liveWriter(const QString& path, bool existing);
  void install(std::unique_ptr<Live> live);
  void discardLive();
  void finishOpen(Loaded& loaded);
  void restore(SessionData data);
  void startRebuild(std::vector<Measurement> measurements, std::vector<RelocalisationRecord> records);
  void onRebuildFinished(quint64 measurements, bool cancelled);
  void releaseViewWhenIdle();
  void checkRebuild();
  bool confirmReplace();
  bool saveTo(const QString& path);
  void finishSave(const std::shared_ptr<PendingSave>& pending);
  bool refuseWhileSaving(const QString& action);
  void writeTags();
  void writeSnapshots();
  void onTagsChanged(bool user_edit);
  void setModified(bool modified);
  void resetWorker(const SlamOptions& options);
  void fail(const QString& message);
  QString autosaveDir() const;

  SlamWorker& m_worker;
  TagTableModel& m_tags;
  SessionPrompts m_prompts;
  LogSink m_log;
  SessionControllerOptions m_options;
  std::shared_ptr<SessionRecorder> m_recorder;
  std::unique_ptr<Live> m_live;
  std::unique_ptr<LogReplay> m_rebuild;
  std::unique_ptr<QThread> m_loader;  // Open's read and copy
  std::shared_ptr<PendingSave> m_pending_save;  // the save under way, if any
  std::uint64_t m_changes = 0;  // counts setModified(true): a change during a save keeps the session modified
  int m_load_generation = 0;
  QTimer* m_snapshot_timer = nullptr;
  SlamOptions m_new_options;
  SlamOptions m_session_options;
  QString m_document_path;
  GridSnapshotPtr m_map;
  TrajectoryPtr m_trajectory;
  TrajectoryPtr m_stored_trajectory;  // what the opened session stored, to check its rebuild against
  bool m_map_dirty = false;
  bool m_trajectory_dirty = false;
  bool m_modified = false;
  bool m_holding_view = false;
  bool m_rebuilding = false;
  bool m_restoring_tags = false;
  std::uint64_t m_stored_measurements = 0;  // replayed from the opened file
  int m_rebuilds_pending = 0;
};

}  // namespace slamr
