#include "app/workstation/navigation_controller.h"

#include "app/workstation/navigation_text.h"
#include "app/workstation/navigation_worker.h"
#include "core/runtime/slam_worker.h"
#include "widgets/tag_table_model.h"

namespace slamr {

void registerNavigationMetaTypes() { qRegisterMetaType<slamr::NavigationStatus>("slamr::NavigationStatus"); }

NavigationController::NavigationController(const TagTableModel* tags, LogSink log, QObject* parent)
    : QObject(parent), m_tags(tags), m_log(std::move(log)), m_worker(std::make_unique<NavigationWorker>()) {
  registerRuntimeMetaTypes();
  registerNavigationMetaTypes();
  m_thread.setObjectName(QStringLiteral("slamr-navigation"));
  m_worker->moveToThread(&m_thread);
  connect(m_worker.get(), &NavigationWorker::velocityCommanded, this, &NavigationController::onWorkerVelocity,
          Qt::QueuedConnection);
  connect(m_worker.get(), &NavigationWorker::statusChanged, this, &NavigationController::onWorkerStatus,
          Qt::QueuedConnection);
  m_thread.start();
}

NavigationController::~NavigationController() {
  m_thread.quit();
  m_thread.wait();
  m_worker.reset();  // its thread has ended: deleting it from here is safe
}

void NavigationController::connectWorker(SlamWorker& worker) {
  connect(&worker, &SlamWorker::scanPosed, m_worker.get(), &NavigationWorker::onScan, Qt::QueuedConnection);
  connect(&worker, &SlamWorker::mapUpdated, m_worker.get(), &NavigationWorker::onMap, Qt::QueuedConnection);
}

void NavigationController::onScan(LaserScanPtr scan, ScanUpdate update) {
  QMetaObject::invokeMethod(
      m_worker.get(), [worker = m_worker.get(), scan, update] { worker->onScan(scan, update); }, Qt::QueuedConnection);
}

void NavigationController::onMap(GridSnapshotPtr map) {
  QMetaObject::invokeMethod(
      m_worker.get(), [worker = m_worker.get(), map] { worker->onMap(map); }, Qt::QueuedConnection);
}

void NavigationController::setScanClock(const ScanClock& clock) {
  QMetaObject::invokeMethod(
      m_worker.get(), [worker = m_worker.get(), clock] { worker->setScanClock(clock); }, Qt::QueuedConnection);
}

void NavigationController::waitForWorker() {
  // A scan posts its step behind whatever is queued: the second barrier comes after that step.
  for (int barrier = 0; barrier < 2; ++barrier)
    QMetaObject::invokeMethod(
        m_worker.get(), [] {}, Qt::BlockingQueuedConnection);
}

void NavigationController::goToTag(const QString& tag_id) {
  const int row = m_tags ? m_tags->rowOf(tag_id) : -1;
  if (row < 0) {
    logTo(m_log, LogLevel::Warning, tr("Go to: no tag %1 in the table").arg(tag_id).toStdString());
    return;
  }
  const TagEntry& entry = m_tags->entries()[static_cast<std::size_t>(row)];
  std::optional<std::pair<double, double>> landmark;
  if (entry.has_position) landmark = std::pair{entry.x_m, entry.y_m};
  // A tag not read yet still becomes a goal: the navigator fails it with "tag not on the map yet".
  if (start(nav::NavGoal::tag(entry.label().toStdString(), landmark)))
    logTo(m_log, LogLevel::Info, tr("Navigating to tag %1").arg(entry.label()).toStdString());
}

void NavigationController::goTo(double x_m, double y_m) {
  if (start(nav::NavGoal::point(x_m, y_m)))
    logTo(m_log, LogLevel::Info, tr("Navigating to (%1, %2) m").arg(x_m, 0, 'f', 2).arg(y_m, 0, 'f', 2).toStdString());
}

void NavigationController::explore() {
  if (start(nav::NavGoal::explore())) logTo(m_log, LogLevel::Info, tr("Exploring").toStdString());
}

bool NavigationController::start(const nav::NavGoal& goal) {
  if (m_base_ready && !m_base_ready()) {
    logTo(m_log, LogLevel::Warning, tr("Navigation needs a base: connect one or start the simulator").toStdString());
    return false;
  }
  const quint64 generation = ++m_generation;
  m_status = {};
  m_status.state = nav::NavState::Planning;
  m_status.goal = goal.kind;
  m_status.label = QString::fromStdString(goal.label);
  emit statusChanged(m_status);
  QMetaObject::invokeMethod(
      m_worker.get(), [worker = m_worker.get(), goal, generation] { worker->setGoal(goal, generation); },
      Qt::QueuedConnection);
  return true;
}

void NavigationController::cancel() {
  if (!isActive()) return;
  emit velocityCommanded(0.0, 0.0);
  halt(nav::NavState::Idle, "cancelled");
  logTo(m_log, LogLevel::Info, tr("Navigation cancelled").toStdString());
}

void NavigationController::emergencyStop() {
  emit velocityCommanded(0.0, 0.0);
  emit emergencyStopRequested();
  stopForEmergency();
}

void NavigationController::stopForEmergency() {
  if (!isActive()) return;
  emit velocityCommanded(0.0, 0.0);
  halt(nav::NavState::Failed, "emergency stop");
  logTo(m_log, LogLevel::Warning, tr("Navigation stopped: emergency stop").toStdString());
}

void NavigationController::operatorTookOver() {
  if (!isActive()) return;
  halt(nav::NavState::Idle, kOperatorTookOver);
  logTo(m_log, LogLevel::Info, tr("Navigation cancelled: the operator took over").toStdString());
}

void NavigationController::halt(nav::NavState state, const char* reason) {
  const quint64 generation = ++m_generation;
  const bool emergency = state == nav::NavState::Failed;
  QMetaObject::invokeMethod(
      m_worker.get(),
      [worker = m_worker.get(), generation, emergency] {
        if (emergency) worker->emergencyStop(generation);
        else worker->cancel(generation);
      },
      Qt::QueuedConnection);
  m_status.state = state;
  m_status.reason = reason;
  m_status.path_m.clear();
  m_status.frontiers_m.clear();
  m_status.safety_limited = false;
  emit statusChanged(m_status);
}

void NavigationController::onWorkerVelocity(quint64 generation, double linear_mps, double angular_radps) {
  if (generation != m_generation) return;  // a goal cancelled since: its commands must not move the robot
  emit velocityCommanded(linear_mps, angular_radps);
}

void NavigationController::onWorkerStatus(quint64 generation, const NavigationStatus& status) {
  if (generation != m_generation) return;
  const bool ended = m_status.active() && !status.active();
  m_status = status;
  emit statusChanged(m_status);
  if (!ended) return;
  if (status.state == nav::NavState::Reached)
    logTo(m_log, LogLevel::Info, tr("Navigation: goal reached").toStdString());
  else
    logTo(m_log, LogLevel::Warning, tr("Navigation failed: %1").arg(navigationReasonText(status.reason)).toStdString());
}

}  // namespace slamr
