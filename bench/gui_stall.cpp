// gui_stall: the real workstation window during live mapping at sensor rate, watched from inside.
// Starts `slamr sim` with a drive script through MainWindow::startSimulation (the real drivers on
// pseudo-terminals, the real SLAM worker), waits until the laser streams, then records for --seconds
// how long each GUI-thread dispatch takes and how late a 2 ms heartbeat timer fires, each split into
// the time the thread waited for a CPU and the rest, plus what the kernel says the thread is doing
// whenever a heartbeat is 20 ms late (see gui_thread_probe.h, stall_watchdog.h).
//   gui_stall [--world W] [--drive D | --explore] [--seconds S] [--speed X] [--warmup S]
// --explore: no drive script; once the laser streams the window's Explore drives the robot (the navigator's
// planning and path drawing on the GUI side, as an operator's click runs them), and the recording starts.
// Run under xvfb-run (a real X server and window) or QT_QPA_PLATFORM=offscreen. Never a ctest:
// timings belong in BENCHMARKS.md (bench/gui.sh runs it).
#include <QCommandLineParser>
#include <QDir>
#include <QGuiApplication>
#include <QLabel>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QAbstractButton>
#include <QMessageBox>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <string>

#include "app/workstation/device_controller.h"
#include "app/workstation/main_window.h"
#include "app/workstation/navigation_controller.h"
#include "app/workstation/workstation_app.h"
#include "bench/gui_thread_probe.h"
#include "bench/sample_stats.h"
#include "core/runtime/runtime_types.h"
#include "widgets/map_canvas.h"

namespace {

using slamr::bench::ProbeApplication;
constexpr double kStall_ms = 20.0;
constexpr int kHeartbeat_ms = 2;

struct Options {
  QString world = QStringLiteral("square_8_objects");
  QString drive = QStringLiteral("square_8_objects");
  double seconds = 60.0;
  double speed = 1.0;
  double warmup_s = 2.0;
  bool explore = false;
};

Options parseOptions(const QCoreApplication& app) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("GUI-thread stalls of slamr-workstation during live simulated mapping"));
  parser.addHelpOption();
  const QCommandLineOption world(QStringLiteral("world"), QStringLiteral("shipped world"), QStringLiteral("name"),
                                 QStringLiteral("square_8_objects"));
  const QCommandLineOption drive(QStringLiteral("drive"), QStringLiteral("drive script"), QStringLiteral("name"));
  const QCommandLineOption seconds(QStringLiteral("seconds"), QStringLiteral("recording time"), QStringLiteral("s"),
                                   QStringLiteral("60"));
  const QCommandLineOption speed(QStringLiteral("speed"), QStringLiteral("simulator speed"), QStringLiteral("x"),
                                 QStringLiteral("1"));
  const QCommandLineOption warmup(QStringLiteral("warmup"), QStringLiteral("seconds after the laser streams before recording"),
                                  QStringLiteral("s"), QStringLiteral("2"));
  const QCommandLineOption explore(QStringLiteral("explore"),
                                   QStringLiteral("navigate (Explore) instead of following a drive script"));
  parser.addOptions({world, drive, seconds, speed, warmup, explore});
  parser.process(app);
  Options options;
  options.world = parser.value(world);
  options.explore = parser.isSet(explore);
  options.drive = options.explore ? QString() : parser.isSet(drive) ? parser.value(drive) : options.world;
  options.seconds = std::max(1.0, parser.value(seconds).toDouble());
  options.speed = std::max(0.1, parser.value(speed).toDouble());
  options.warmup_s = std::max(0.0, parser.value(warmup).toDouble());
  return options;
}

QString statusText(const QMainWindow& window, const QString& prefix) {
  for (const QLabel* label : window.statusBar()->findChildren<QLabel*>())
    if (label->text().startsWith(prefix)) return label->text();
  return {};
}

void printStalls(const char* title, std::vector<ProbeApplication::Stall> stalls) {
  std::sort(stalls.begin(), stalls.end(), [](const auto& a, const auto& b) { return a.duration_ms > b.duration_ms; });
  std::printf("%s (%zu > %g ms):\n", title, stalls.size(), kStall_ms);
  for (std::size_t i = 0; i < std::min<std::size_t>(stalls.size(), 12); ++i)
    std::printf("  t=%7.2f s  %8.2f ms wall, %7.2f ms CPU, %7.2f ms waiting for a CPU  %s\n", stalls[i].at_s,
                stalls[i].duration_ms, stalls[i].cpu_ms, stalls[i].wait_ms, stalls[i].kind.c_str());
}

void printKinds(const std::map<std::string, ProbeApplication::KindStats>& kinds) {
  std::vector<std::pair<std::string, ProbeApplication::KindStats>> sorted(kinds.begin(), kinds.end());
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second.max_ms > b.second.max_ms; });
  std::printf("dispatch kinds by longest (nested included):\n");
  for (std::size_t i = 0; i < std::min<std::size_t>(sorted.size(), 15); ++i) {
    const auto& [kind, s] = sorted[i];
    std::printf("  max %8.2f ms (max CPU %7.2f ms)  mean %7.3f ms  n %7zu  %s\n", s.max_ms, s.max_cpu_ms,
                s.total_ms / double(s.count), s.count, kind.c_str());
  }
}

void report(const ProbeApplication& app, const slamr::MainWindow& window, const Options& options) {
  using slamr::bench::summarize;
  const auto dispatch = summarize(app.dispatchDurations_ms(), kStall_ms);
  const auto dispatch_cpu = summarize(app.dispatchCpu_ms(), kStall_ms);
  const auto gaps = summarize(app.heartbeatGaps_ms(), kStall_ms);
  const auto dispatch_own = summarize(app.dispatchOwn_ms(), kStall_ms);
  const auto gaps_own = summarize(app.heartbeatGapsOwn_ms(), kStall_ms);
  const slamr::DeviceStatus laser = window.devices()->status(slamr::DeviceRole::Laser);
  const QWidget* canvas = window.findChild<slamr::MapCanvas*>();
  std::printf("gui_stall world=%s drive=%s platform=%s seconds=%g speed=%g window=%dx%d canvas=%dx%d\n",
              qPrintable(options.world), options.explore ? "explore" : qPrintable(options.drive),
              qPrintable(QGuiApplication::platformName()),
              options.seconds, options.speed, window.width(), window.height(), canvas->width(), canvas->height());
  std::printf("laser scans=%llu rate_hz=%.1f; %s; %s\n", static_cast<unsigned long long>(laser.messages),
              laser.message_rate_hz, qPrintable(statusText(window, QStringLiteral("map "))),
              qPrintable(statusText(window, QStringLiteral("queue "))));
  if (options.explore) {  // a run whose Explore ended early was not navigating the whole time
    const slamr::NavigationStatus& nav = window.workstation()->navigation()->status();
    std::printf("explore at the end: %s%s%s\n", std::string(slamr::nav::toString(nav.state)).c_str(),
                nav.reason.empty() ? "" : ": ", nav.reason.c_str());
  }
  std::printf("dispatch: %s\n", slamr::bench::describe(dispatch, kStall_ms).c_str());
  std::printf("dispatch, GUI-thread CPU: %s\n", slamr::bench::describe(dispatch_cpu, kStall_ms).c_str());
  std::printf("heartbeat (%d ms) gap: %s\n", app.heartbeatInterval_ms(), slamr::bench::describe(gaps, kStall_ms).c_str());
  std::printf("less waiting for a CPU: dispatch %s; gap %s\n", slamr::bench::describe(dispatch_own, kStall_ms).c_str(),
              slamr::bench::describe(gaps_own, kStall_ms).c_str());
  printStalls("longest dispatches", app.dispatchStalls());
  printStalls("longest heartbeat gaps", app.heartbeatStalls());
  const std::vector<std::string> late = app.lateSamples();
  std::printf("the GUI thread while a heartbeat was > %g ms late (%zu):\n", kStall_ms, late.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(late.size(), 12); ++i) std::printf("  %s\n", late[i].c_str());
  printKinds(app.byKind());
  std::printf("RESULT dispatch_max_ms=%.3f dispatch_p99_ms=%.3f dispatch_median_ms=%.4f dispatch_stalls=%zu "
              "dispatch_cpu_max_ms=%.3f gap_max_ms=%.3f gap_p99_ms=%.3f gap_median_ms=%.3f gap_stalls=%zu "
              "dispatch_own_max_ms=%.3f gap_own_max_ms=%.3f gap_own_stalls=%zu scans=%llu\n",
              dispatch.max_ms, dispatch.p99_ms, dispatch.median_ms, dispatch.over_threshold, dispatch_cpu.max_ms,
              gaps.max_ms, gaps.p99_ms, gaps.median_ms, gaps.over_threshold, dispatch_own.max_ms, gaps_own.max_ms,
              gaps_own.over_threshold, static_cast<unsigned long long>(laser.messages));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  ProbeApplication app(argc, argv, kHeartbeat_ms, kStall_ms);
  const Options options = parseOptions(app);
  slamr::registerRuntimeMetaTypes();
  // The simulator is found in PATH: put this build's `slamr` first.
  qputenv("PATH", QByteArray(SLAMR_CLI_DIR) + ':' + qgetenv("PATH"));
  QTemporaryDir settings_dir;  // a fresh window layout, and the user's settings untouched
  QSettings settings(settings_dir.filePath(QStringLiteral("bench.ini")), QSettings::IniFormat);

  slamr::MainWindow window(settings);
  window.show();
  bool recording = false;
  QObject::connect(window.devices(), &slamr::DeviceController::statusChanged, &app,
                   [&](slamr::DeviceRole role, const slamr::DeviceStatus& status) {
                     if (recording || role != slamr::DeviceRole::Laser || status.state != slamr::DeviceState::Connected) return;
                     recording = true;
                     QTimer::singleShot(int(options.warmup_s * 1000), &app, [&] {
                       if (options.explore) window.workstation()->navigation()->explore();
                       app.startRecording();
                       QTimer::singleShot(int(options.seconds * 1000), &app, [&] {
                         app.stopRecording();
                         report(app, window, options);
                         window.stopDevices();
                         // Closing asks whether to keep the recorded session: a benchmark keeps nothing.
                         auto* discard = new QTimer(&app);
                         QObject::connect(discard, &QTimer::timeout, &app, [] {
                           if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
                             if (QAbstractButton* button = box->button(QMessageBox::Discard)) button->click();
                         });
                         discard->start(50);
                         app.quit();
                       });
                     });
                   });
  QTimer::singleShot(30000, &app, [&] {
    if (recording) return;
    std::fprintf(stderr, "gui_stall: the simulated laser did not stream within 30 s\n");
    app.exit(1);
  });
  slamr::SimulationRequest request;
  request.world = options.world;
  request.drive = options.drive;
  request.speed = options.speed;
  window.startSimulation(request);
  return app.exec();
}
