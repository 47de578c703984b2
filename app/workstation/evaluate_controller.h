#pragma once
// Evaluate ▸ Cycle-closure test: replays the current run's measurement source forward, then reversed, on a
// worker thread (cancellable, with progress) and shows the forward/backward plot and the numbers.
#include <QObject>
#include <QPointer>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "app/workstation/closure_report.h"
#include "app/workstation/closure_source.h"
#include "core/common/log_sink.h"
#include "core/common/result.h"
#include "core/types/slam_options.h"

class QMenuBar;
class QProgressDialog;
class QThread;
class QWidget;

namespace slamr {

class ClosureResultDialog;

// The whole job (load, both replays, plot), Qt Gui only for the image: callable from any thread.
Result<ClosureReport> runClosureReport(const ClosureSource& source, const SlamOptions& options, const LogSink& log,
                                       const ProgressFn& progress);

class EvaluateController : public QObject {
  Q_OBJECT

 public:
  using OptionsFn = std::function<SlamOptions()>;  // the estimator options at the time the test starts

  EvaluateController(OptionsFn options, LogSink log, QWidget* window);
  ~EvaluateController() override;  // cancels a running test and waits for it

  void addMenu(QMenuBar& menu_bar);  // an "Evaluate" menu
  void setWindow(QWidget* window);   // parents the dialogs from now on (null: none)
  void setSource(ClosureSource source) { m_source = std::move(source); }
  const ClosureSource& source() const { return m_source; }

  // Starts the test on the current source; false (with a message) when there is none or one is running.
  bool run();
  void cancel() { m_cancel = true; }
  bool isRunning() const { return m_thread != nullptr; }
  const std::optional<ClosureReport>& lastReport() const { return m_report; }
  ClosureResultDialog* resultDialog() const;  // the last one shown, or null

 public slots:
  // Asks for a CARMEN log or session when the run has no source; shows progress, then the result dialog.
  void runWithDialog();

 signals:
  void progressChanged(double fraction);
  void finished(bool ok, const QString& error);
  void message(int level, const QString& text);  // level is a slamr::LogLevel

 private:
  void onThreadFinished();
  void showProgress();

  OptionsFn m_options;
  LogSink m_log;
  QPointer<QWidget> m_window;
  ClosureSource m_source;
  std::optional<ClosureReport> m_report;
  QPointer<ClosureResultDialog> m_dialog;

  QThread* m_thread = nullptr;
  std::shared_ptr<Result<ClosureReport>> m_result;
  std::atomic<bool> m_cancel{false};
  bool m_show_result = false;  // started from the menu: show the dialog / a message box
  QPointer<QProgressDialog> m_progress;
};

}  // namespace slamr
