#pragma once
// File ▸ Export: keeps the latest map and trajectory the SLAM worker published (queued signals) and writes
// them, or the tag table, on a worker thread. Files appear atomically (the core writers go through
// AtomicFileSink), so a failed export never leaves a half-written file under the chosen name.
#include <QObject>
#include <QPointer>
#include <QString>

#include <functional>
#include <memory>

#include "app/workstation/export_jobs.h"
#include "core/common/result.h"
#include "core/io/file_sink.h"
#include "core/runtime/runtime_types.h"

class QMenu;
class QProgressDialog;
class QSettings;
class QThread;
class QWidget;

namespace slamr {

class SlamWorker;
class TagTableModel;

class ExportController : public QObject {
  Q_OBJECT

 public:
  // window parents the dialogs; settings remembers the last export folder.
  ExportController(TagTableModel& tags, QSettings& settings, QWidget* window);
  ~ExportController() override;  // waits for a running export

  void connectWorker(SlamWorker& worker);  // queued: the worker lives on its own thread
  void setWindow(QWidget* window);         // parents the dialogs from now on (null: none)
  void addMenu(QMenu& file_menu);          // an "Export" submenu

  // Without dialogs (tests, scripts): start writing and return true, or false (with a message) when there is
  // nothing to export or an export is still running. exportFinished tells how it ended.
  bool exportMapPng(const QString& path, const MapPngOptions& options);  // SVG when path ends in .svg
  bool exportMapPgmYaml(const QString& path);  // and the .yaml beside it
  bool exportTrajectory(const QString& path);  // TUM for a .tum path, ours otherwise
  bool exportTrajectory(const QString& path, TrajectoryFormat format);
  bool exportTags(const QString& path);
  bool hasMap() const { return m_map != nullptr; }

  // Where files are written; the disk by default (tests may inject memory).
  void setSinkFactory(FileSinkFactory sinks) { m_sinks = std::move(sinks); }

 public slots:
  void setMap(slamr::GridSnapshotPtr map) { m_map = std::move(map); }
  void setTrajectory(slamr::TrajectoryPtr trajectory) { m_trajectory = std::move(trajectory); }
  void exportMapPngWithDialog();
  void exportMapPgmYamlWithDialog();
  void exportTrajectoryWithDialog();
  void exportTagsWithDialog();

 signals:
  void exportFinished(const QString& path, bool ok, const QString& error);
  void message(int level, const QString& text);  // level is a slamr::LogLevel

 private:
  using Work = std::function<Result<void>()>;
  bool start(const QString& path, const QString& what, Work work);
  void onThreadFinished();
  bool refuse(const QString& text);
  QString askPath(const QString& title, const QString& file_name, const QString& filter,
                  QString* selected_filter = nullptr);

  TagTableModel& m_tags;
  QSettings& m_settings;
  QPointer<QWidget> m_window;
  FileSinkFactory m_sinks;
  GridSnapshotPtr m_map;
  TrajectoryPtr m_trajectory;

  // The running export (one at a time).
  QThread* m_thread = nullptr;
  std::shared_ptr<Result<void>> m_result;
  QString m_path;
  QString m_what;
  bool m_job_interactive = false;  // started from a dialog: errors also get a message box
  bool m_asked = false;            // the current call comes from a menu dialog
  QPointer<QProgressDialog> m_progress;
};

}  // namespace slamr
