#include "app/workstation/evaluate_controller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QThread>

#include <cmath>

#include "app/workstation/closure_result_dialog.h"
#include "app/workstation/closure_text.h"

namespace slamr {
namespace {

constexpr double kLoadShare = 0.1;  // of the progress bar: reading the log or simulating the run
constexpr int kProgressSteps = 1000;
constexpr int kProgressDelayMs = 300;

}  // namespace

Result<ClosureReport> runClosureReport(const ClosureSource& source, const SlamOptions& options, const LogSink& log,
                                       const ProgressFn& progress) {
  if (!reportProgress(progress, 0.0)) return makeError("the cycle-closure test was cancelled");
  auto input = loadClosureInput(source, log);
  if (!input) return std::unexpected(input.error());
  const auto scaled = [&](double f) { return reportProgress(progress, kLoadShare + (1.0 - kLoadShare) * f); };
  auto result = cli::runClosure(*input, options, scaled);
  if (!result) return std::unexpected(result.error());
  if (!std::isfinite(result->closure_error_m)) return makeError("the cycle-closure error is not finite");
  auto png = cli::plotClosurePng(*result, closurePlotOptions(*result, QString::fromStdString(source.title())));
  if (!png) return std::unexpected(png.error());
  ClosureReport report;
  report.title = QString::fromStdString(source.title());
  if (!report.plot.loadFromData(reinterpret_cast<const uchar*>(png->data()), static_cast<int>(png->size()), "PNG"))
    return makeError("the cycle-closure plot could not be decoded");
  report.summary = closureSummary(*result);
  report.readings = result->readings;
  report.closure_error_m = result->closure_error_m;
  if (result->forward_ate) {
    report.forward_ate_rms_m = result->forward_ate->rms_m;
    report.forward_heading_max_rad = result->forward_ate->heading_max_rad;
    report.final_heading_error_rad = result->forward_ate->final_heading_error_rad;
  }
  return report;
}

EvaluateController::EvaluateController(OptionsFn options, LogSink log, QWidget* window)
    : QObject(window), m_options(std::move(options)), m_log(std::move(log)), m_window(window) {}

void EvaluateController::setWindow(QWidget* window) { m_window = window; }

EvaluateController::~EvaluateController() {
  m_cancel = true;
  if (m_thread) m_thread->wait();
  delete m_thread;
}

void EvaluateController::addMenu(QMenuBar& menu_bar) {
  QMenu* menu = menu_bar.addMenu(tr("E&valuate"));
  menu->setObjectName(QStringLiteral("evaluateMenu"));
  QAction* closure = menu->addAction(tr("&Cycle-closure test…"), this, &EvaluateController::runWithDialog);
  closure->setObjectName(QStringLiteral("cycleClosureAction"));
  closure->setToolTip(tr("Replay the current run forward, then reversed, and compare where they end"));
}

ClosureResultDialog* EvaluateController::resultDialog() const { return m_dialog; }

bool EvaluateController::run() {
  if (m_thread) {
    emit message(int(LogLevel::Warning), tr("Cycle-closure test: one is already running"));
    return false;
  }
  if (!m_source.isSet()) {
    emit message(int(LogLevel::Warning), tr("Cycle-closure test: no measurement source (replay a log, open a "
                                            "session or simulate with a drive script first)"));
    return false;
  }
  m_cancel = false;
  m_result = std::make_shared<Result<ClosureReport>>(makeError("not run"));
  auto result = m_result;
  const ClosureSource source = m_source;
  const SlamOptions options = m_options ? m_options() : SlamOptions{};
  const LogSink log = m_log;
  // The worker reports through queued calls and reads the cancel flag; the destructor joins it first.
  const ProgressFn progress = [this](double f) {
    QMetaObject::invokeMethod(this, [this, f] { emit progressChanged(f); }, Qt::QueuedConnection);
    return !m_cancel.load();
  };
  m_thread = QThread::create([=] { *result = runClosureReport(source, options, log, progress); });
  connect(m_thread, &QThread::finished, this, &EvaluateController::onThreadFinished, Qt::QueuedConnection);
  const QString title = QString::fromStdString(source.title());
  emit message(int(LogLevel::Info), tr("Cycle-closure test on %1: forward, then reversed replay…").arg(title));
  showProgress();
  m_thread->start();
  return true;
}

void EvaluateController::showProgress() {
  if (!m_window) return;
  m_progress = new QProgressDialog(tr("Cycle-closure test: forward, then reversed replay…"), tr("Cancel"), 0,
                                   kProgressSteps, m_window);
  m_progress->setWindowTitle(tr("Evaluate"));
  m_progress->setWindowModality(Qt::WindowModal);
  m_progress->setMinimumDuration(kProgressDelayMs);
  m_progress->setAutoClose(false);
  m_progress->setAutoReset(false);
  connect(m_progress, &QProgressDialog::canceled, this, &EvaluateController::cancel);
  connect(this, &EvaluateController::progressChanged, m_progress, [progress = m_progress](double f) {
    if (progress) progress->setValue(qRound(f * kProgressSteps));
  });
}

void EvaluateController::onThreadFinished() {
  m_thread->deleteLater();
  m_thread = nullptr;
  // A modal QProgressDialog::setValue processes events, so this may run inside it: never delete it here.
  if (m_progress) {
    m_progress->hide();
    m_progress->deleteLater();
    m_progress = nullptr;
  }
  const bool show = m_show_result;
  m_show_result = false;
  const Result<ClosureReport> result = std::move(*m_result);
  m_result.reset();
  if (!result) {
    const QString error = QString::fromStdString(result.error().message);
    emit message(int(m_cancel ? LogLevel::Info : LogLevel::Error), tr("Cycle-closure test: %1").arg(error));
    if (show && m_window && !m_cancel)
      QMessageBox::warning(m_window, tr("Cycle-closure test"), tr("The test failed:\n%1").arg(error));
    emit finished(false, error);
    return;
  }
  m_report = *result;
  emit message(int(LogLevel::Info), tr("Cycle-closure test on %1: %2 mm over %3 readings")
                                        .arg(m_report->title)
                                        .arg(1000.0 * m_report->closure_error_m, 0, 'f', 2)
                                        .arg(m_report->readings));
  if (show && m_window) {
    if (!m_dialog) m_dialog = new ClosureResultDialog(m_window);
    m_dialog->showReport(*m_report);
  }
  emit finished(true, {});
}

void EvaluateController::runWithDialog() {
  if (!m_source.isSet()) {
    const QString path = QFileDialog::getOpenFileName(
        m_window, tr("Cycle-closure test: choose the measurements"), {},
        tr("CARMEN logs and sessions (*.clf *.log *.carmen *.slamr);;All files (*)"));
    if (path.isEmpty()) return;
    const std::string file = path.toStdString();
    m_source = QFileInfo(path).suffix() == QLatin1String("slamr") ? ClosureSource::session(file)
                                                                   : ClosureSource::carmenLog(file);
  }
  if (run()) m_show_result = true;
  else if (m_window) QMessageBox::information(m_window, tr("Cycle-closure test"), tr("A test is already running."));
}

}  // namespace slamr
