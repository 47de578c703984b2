#include "app/workstation/export_controller.h"

#include <QCheckBox>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QSpinBox>
#include <QThread>

#include "core/common/log_sink.h"
#include "core/runtime/slam_worker.h"
#include "widgets/tag_table_model.h"

namespace slamr {
namespace {

constexpr auto kLastDirKey = "export/last_dir";
constexpr int kProgressDelayMs = 400;  // quick exports finish before a dialog would flash

// While a menu action runs, refusals and failures also get a message box (tests call the plain API).
struct AskingScope {
  explicit AskingScope(bool& flag) : m_flag(flag) { m_flag = true; }
  ~AskingScope() { m_flag = false; }
  AskingScope(const AskingScope&) = delete;
  AskingScope& operator=(const AskingScope&) = delete;
  bool& m_flag;
};

// The map picture's options dialog; false when cancelled. The choices are remembered in settings.
bool askMapPngOptions(QWidget* parent, QSettings& settings, MapPngOptions& options) {
  QDialog dialog(parent);
  dialog.setWindowTitle(QObject::tr("Export map as PNG or SVG"));
  auto* form = new QFormLayout(&dialog);
  auto* labels = new QCheckBox(QObject::tr("With tag labels"));
  labels->setChecked(settings.value(QStringLiteral("export/png_labels"), true).toBool());
  auto* path = new QCheckBox(QObject::tr("With the trajectory"));
  path->setChecked(settings.value(QStringLiteral("export/png_trajectory"), true).toBool());
  auto* scale = new QSpinBox;
  scale->setRange(0, 16);
  scale->setSpecialValueText(QObject::tr("Automatic (for printing)"));
  scale->setSuffix(QObject::tr(" px per cell"));
  // A key of its own: the old key's default (2 px per cell) would otherwise hide the automatic size.
  scale->setValue(settings.value(QStringLiteral("export/picture_px_per_cell"), 0).toInt());
  form->addRow(labels);
  form->addRow(path);
  form->addRow(QObject::tr("Scale"), scale);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  form->addRow(buttons);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return false;
  options.with_labels = labels->isChecked();
  options.with_trajectory = path->isChecked();
  options.scale = scale->value();
  settings.setValue(QStringLiteral("export/png_labels"), options.with_labels);
  settings.setValue(QStringLiteral("export/png_trajectory"), options.with_trajectory);
  settings.setValue(QStringLiteral("export/picture_px_per_cell"), options.scale);
  return true;
}

bool isSvgPath(const QString& path) { return path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive); }

}  // namespace

ExportController::ExportController(TagTableModel& tags, QSettings& settings, QWidget* window)
    : QObject(window), m_tags(tags), m_settings(settings), m_window(window), m_sinks(diskSinkFactory()) {}

void ExportController::setWindow(QWidget* window) { m_window = window; }

ExportController::~ExportController() {
  if (m_thread) m_thread->wait();  // the work holds copies only, but its result is ours
  delete m_thread;
}

void ExportController::connectWorker(SlamWorker& worker) {
  connect(&worker, &SlamWorker::mapUpdated, this, &ExportController::setMap, Qt::QueuedConnection);
  connect(&worker, &SlamWorker::trajectoryUpdated, this, &ExportController::setTrajectory, Qt::QueuedConnection);
}

void ExportController::addMenu(QMenu& file_menu) {
  QMenu* menu = file_menu.addMenu(tr("E&xport"));
  menu->setObjectName(QStringLiteral("exportMenu"));
  menu->addAction(tr("Map as &PNG or SVG…"), this, &ExportController::exportMapPngWithDialog);
  menu->addAction(tr("Map as P&GM + YAML…"), this, &ExportController::exportMapPgmYamlWithDialog);
  menu->addAction(tr("&Trajectory…"), this, &ExportController::exportTrajectoryWithDialog);
  menu->addAction(tr("Tags as &CSV…"), this, &ExportController::exportTagsWithDialog);
}

bool ExportController::exportMapPng(const QString& path, const MapPngOptions& options) {
  if (!m_map) return refuse(tr("Export: there is no map yet"));
  const GridSnapshotPtr map = m_map;
  const TrajectoryPtr trajectory = m_trajectory ? m_trajectory : std::make_shared<std::vector<TrajectoryPoint>>();
  const std::vector<TagRecord> tags = tagRecordsOf(m_tags.entries());
  const std::string target = path.toStdString();
  const FileSinkFactory sinks = m_sinks;
  MapPngOptions drawn = options;
  drawn.legend = {tr("robot path").toStdString(), tr("RFID tag").toStdString(), tr("cell").toStdString()};
  return start(path, isSvgPath(path) ? tr("map SVG") : tr("map PNG"),
               [=] { return writeMapPng(*map, *trajectory, tags, drawn, target, sinks); });
}

bool ExportController::exportMapPgmYaml(const QString& path) {
  if (!m_map) return refuse(tr("Export: there is no map yet"));
  const GridSnapshotPtr map = m_map;
  const std::string target = path.toStdString();
  const FileSinkFactory sinks = m_sinks;
  return start(path, tr("map PGM + YAML"), [=] { return writeMapPgmYaml(*map, target, sinks); });
}

bool ExportController::exportTrajectory(const QString& path) {
  return exportTrajectory(path, trajectoryFormatOfPath(path.toStdString()));
}

bool ExportController::exportTrajectory(const QString& path, TrajectoryFormat format) {
  if (!m_trajectory || m_trajectory->empty()) return refuse(tr("Export: there is no trajectory yet"));
  const TrajectoryPtr trajectory = m_trajectory;
  const std::string target = path.toStdString();
  const FileSinkFactory sinks = m_sinks;
  return start(path, tr("trajectory"), [=] { return writeTrajectoryText(*trajectory, target, sinks, format); });
}

bool ExportController::exportTags(const QString& path) {
  const std::vector<TagRecord> tags = tagRecordsOf(m_tags.entries());
  const std::string target = path.toStdString();
  const FileSinkFactory sinks = m_sinks;
  return start(path, tr("tag table"), [=] { return writeTagTable(tags, target, sinks); });
}

bool ExportController::refuse(const QString& text) {
  emit message(int(LogLevel::Warning), text);
  if (m_asked && m_window) QMessageBox::information(m_window, tr("Export"), text);
  return false;
}

bool ExportController::start(const QString& path, const QString& what, Work work) {
  if (m_thread) return refuse(tr("Export: another export is still being written"));
  m_path = path;
  m_what = what;
  m_job_interactive = m_asked;
  m_result = std::make_shared<Result<void>>();
  auto result = m_result;
  m_thread = QThread::create([result, work = std::move(work)] { *result = work(); });
  connect(m_thread, &QThread::finished, this, &ExportController::onThreadFinished, Qt::QueuedConnection);
  if (m_window) {
    // The core writers cannot report a fraction: a busy indicator that appears only for long exports.
    m_progress = new QProgressDialog(tr("Writing %1 to %2…").arg(what, QFileInfo(path).fileName()), QString(), 0, 0,
                                     m_window);
    m_progress->setWindowTitle(tr("Export"));
    m_progress->setWindowModality(Qt::WindowModal);
    m_progress->setMinimumDuration(kProgressDelayMs);
  }
  m_thread->start();
  return true;
}

void ExportController::onThreadFinished() {
  m_thread->deleteLater();
  m_thread = nullptr;
  if (m_progress) {  // deferred, in case this runs inside one of the dialog's own event calls
    m_progress->hide();
    m_progress->deleteLater();
    m_progress = nullptr;
  }
  const bool interactive = m_job_interactive;
  const Result<void> result = *m_result;
  m_result.reset();
  if (result) {
    emit message(int(LogLevel::Info), tr("Exported %1 to %2").arg(m_what, m_path));
    emit exportFinished(m_path, true, {});
    return;
  }
  const QString error = QString::fromStdString(result.error().message);
  emit message(int(LogLevel::Error), tr("Export of %1 failed: %2").arg(m_what, error));
  if (interactive && m_window) {
    QMessageBox::warning(m_window, tr("Export failed"), tr("Could not export the %1:\n%2").arg(m_what, error));
  }
  emit exportFinished(m_path, false, error);
}

QString ExportController::askPath(const QString& title, const QString& file_name, const QString& filter,
                                  QString* selected_filter) {
  const QString dir = m_settings.value(QLatin1String(kLastDirKey), QDir::homePath()).toString();
  const QString path =
      QFileDialog::getSaveFileName(m_window, title, QDir(dir).filePath(file_name), filter, selected_filter);
  if (!path.isEmpty()) m_settings.setValue(QLatin1String(kLastDirKey), QFileInfo(path).absolutePath());
  return path;
}

void ExportController::exportMapPngWithDialog() {
  const AskingScope asking(m_asked);
  if (!m_map) return void(refuse(tr("Export: there is no map yet")));
  MapPngOptions options;
  if (!askMapPngOptions(m_window, m_settings, options)) return;
  const QString png_filter = tr("PNG images (*.png)"), svg_filter = tr("SVG drawings (*.svg)");
  QString filter = png_filter;
  QString path = askPath(tr("Export map as PNG or SVG"), QStringLiteral("map.png"),
                         png_filter + QStringLiteral(";;") + svg_filter, &filter);
  if (path.isEmpty()) return;
  // A name typed without an extension gets the one of the chosen filter.
  if (QFileInfo(path).suffix().isEmpty())
    path += filter == svg_filter ? QStringLiteral(".svg") : QStringLiteral(".png");
  options.title = tr("SLAM-R map, %1").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")))
                      .toStdString();
  exportMapPng(path, options);
}

void ExportController::exportMapPgmYamlWithDialog() {
  const AskingScope asking(m_asked);
  if (!m_map) return void(refuse(tr("Export: there is no map yet")));
  const QString path = askPath(tr("Export map as PGM + YAML"), QStringLiteral("map.pgm"), tr("PGM images (*.pgm)"));
  if (!path.isEmpty()) exportMapPgmYaml(path);
}

void ExportController::exportTrajectoryWithDialog() {
  const AskingScope asking(m_asked);
  if (!m_trajectory || m_trajectory->empty()) return void(refuse(tr("Export: there is no trajectory yet")));
  // Ours keeps the scan timestamps for `slamr eval`; TUM (t x y z qx qy qz qw) is what evo and similar tools read.
  const QString ours = tr("SLAM-R trajectories (*.txt)");
  const QString tum = tr("TUM trajectories, for evo (*.tum)");
  QString chosen = ours;
  const QString path = askPath(tr("Export trajectory"), QStringLiteral("trajectory.txt"),
                               ours + QStringLiteral(";;") + tum + QStringLiteral(";;") + tr("All files (*)"), &chosen);
  if (path.isEmpty()) return;
  const bool as_tum = chosen == tum || path.endsWith(QStringLiteral(".tum"));
  exportTrajectory(path, as_tum ? TrajectoryFormat::Tum : TrajectoryFormat::Slamr);
}

void ExportController::exportTagsWithDialog() {
  const AskingScope asking(m_asked);
  const QString path = askPath(tr("Export tags as CSV"), QStringLiteral("tags.csv"), tr("Tag tables (*.csv)"));
  if (!path.isEmpty()) exportTags(path);
}

}  // namespace slamr
