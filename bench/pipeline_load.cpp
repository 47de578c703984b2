// Load test of the workstation's live pipeline (issue 7): `slamr sim` at k x real time drives the real
// drivers over pseudo-terminals into the SLAM worker and the session recorder, through the Workstation the window
// uses (without the window), for a stretch of simulated time. Every few seconds it prints the worker's queue depth, the
// measurements dropped, the scans processed and this process' resident memory, so a reader can see that the queue stays
// bounded, drops are counted, and memory stays flat. Not a test: the numbers go to BENCHMARKS.md.
//   pipeline_load [--world NAME] [--speed K] [--sim-minutes M] [--laps N] [--csv FILE]
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "app/workstation/device_controller.h"
#include "app/workstation/workstation_app.h"
#include "core/runtime/slam_worker.h"

namespace {

// Resident set size of this process in MB (Linux /proc).
double residentMb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(4096, '\n');
  }
  return 0.0;
}

// The office loop's ring corridor `laps` times, so the robot keeps moving (and SLAM keeps integrating) for
// the whole run instead of parking after one lap.
QString writeLapsDrive(const QString& dir, int laps) {
  const QString path = dir + QStringLiteral("/laps.drive");
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) return {};
  QTextStream out(&file);
  out << "slamr-drive 1\nname \"office_loop laps\"\nworld office_loop\nspeed 0.5 0.8\n";
  for (int lap = 0; lap < laps; ++lap)
    out << "via 28.75 1.25\nvia 28.75 18.75\nvia 1.25 18.75\nvia 1.25 1.25\n";
  out << "goto 2.0 1.25\n";
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QCommandLineParser parser;
  parser.addHelpOption();
  parser.addOption({"world", "Simulated world.", "NAME", "office_loop"});
  parser.addOption({"speed", "Simulator time scale.", "K", "20"});
  parser.addOption({"sim-minutes", "Simulated minutes to run.", "M", "30"});
  parser.addOption({"laps", "Laps of the office loop in the drive.", "N", "12"});
  parser.addOption({"csv", "Also write the samples as CSV.", "FILE"});
  parser.process(app);
  const double speed = parser.value("speed").toDouble();
  const double sim_minutes = parser.value("sim-minutes").toDouble();
  if (speed <= 0.0 || sim_minutes <= 0.0) {
    std::fprintf(stderr, "pipeline_load: --speed and --sim-minutes must be positive\n");
    return 2;
  }
  QTemporaryDir scratch;
  const QString drive = parser.value("world") == QLatin1String("office_loop")
                            ? writeLapsDrive(scratch.path(), parser.value("laps").toInt())
                            : parser.value("world");

  QSettings settings(scratch.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
  slamr::WorkstationOptions options;
  options.session.autosave_dir = scratch.filePath(QStringLiteral("sessions"));  // the live recording, thrown away
  slamr::Workstation workstation(settings, slamr::SessionPrompts{}, options);
  slamr::DeviceController& devices = *workstation.devices();
  slamr::SlamWorker* worker = &workstation.worker();
  std::uint64_t warnings = 0;
  QObject::connect(&workstation, &slamr::Workstation::message, &app, [&warnings](int level, const QString& message) {
    if (level >= static_cast<int>(slamr::LogLevel::Warning)) {
      ++warnings;
      std::fprintf(stderr, "  log: %s\n", qPrintable(message));
    }
  });
  slamr::WorkerStats latest;
  double first_time_s = -1.0;  // the measurements' own (simulated) clock, from the first processed one
  std::size_t max_queued = 0;
  double max_rss_mb = 0.0;
  QObject::connect(
      worker, &slamr::SlamWorker::statsUpdated, &app,
      [&](slamr::WorkerStats stats) {
        latest = stats;
        if (first_time_s < 0.0 && stats.last_time_s > 0.0) first_time_s = stats.last_time_s;
        max_queued = std::max(max_queued, stats.queued);
      },
      Qt::QueuedConnection);
  workstation.start();

  FILE* csv = nullptr;
  if (parser.isSet("csv")) csv = std::fopen(parser.value("csv").toLocal8Bit().constData(), "w");
  if (csv) std::fprintf(csv, "wall_s,sim_min,rss_mb,queued,capacity,dropped,scans,integrated,odometry,tags\n");
  std::printf("%7s %7s %8s %7s %8s %8s %9s %8s\n", "wall_s", "sim_min", "rss_MB", "queued", "dropped", "scans",
              "integr.", "tags");
  QElapsedTimer wall;
  // The simulator may fall behind k x real time on a loaded machine: run until the measurements' clock has
  // covered the simulated minutes, with a wall-clock cap.
  const double cap_wall_s = 3.0 * sim_minutes * 60.0 / speed + 60.0;
  QTimer sampler;
  QObject::connect(&sampler, &QTimer::timeout, &app, [&] {
    const double wall_s = wall.elapsed() / 1000.0;
    const double sim_min = first_time_s < 0.0 ? 0.0 : (latest.last_time_s - first_time_s) / 60.0;
    const double rss_mb = residentMb();  // one sample for the table, the CSV and the maximum
    max_rss_mb = std::max(max_rss_mb, rss_mb);
    std::printf("%7.1f %7.1f %8.1f %3zu/%-3zu %8llu %8llu %9llu %8llu\n", wall_s, sim_min, rss_mb, latest.queued,
                latest.queue_capacity, static_cast<unsigned long long>(latest.dropped),
                static_cast<unsigned long long>(latest.scans), static_cast<unsigned long long>(latest.integrated_scans),
                static_cast<unsigned long long>(latest.tag_reads));
    std::fflush(stdout);
    if (csv)
      std::fprintf(csv, "%.1f,%.2f,%.1f,%zu,%zu,%llu,%llu,%llu,%llu,%llu\n", wall_s, sim_min, rss_mb,
                   latest.queued, latest.queue_capacity, static_cast<unsigned long long>(latest.dropped),
                   static_cast<unsigned long long>(latest.scans),
                   static_cast<unsigned long long>(latest.integrated_scans),
                   static_cast<unsigned long long>(latest.odometry), static_cast<unsigned long long>(latest.tag_reads));
    if (sim_min >= sim_minutes) app.quit();
    if (wall_s >= cap_wall_s) app.exit(1);
  });
  QObject::connect(&devices, &slamr::DeviceController::simulationStarted, &app, [&] {
    wall.start();
    sampler.start(5000);
  });
  slamr::SimulationRequest request;
  request.world = parser.value("world");
  request.drive = drive;
  request.speed = speed;
  devices.startSimulation(request);
  QTimer::singleShot(60000, &app, [&app, &wall] {
    if (wall.isValid()) return;
    std::fprintf(stderr, "pipeline_load: the simulator did not start within 60 s\n");
    app.exit(1);
  });
  const int rc = app.exec();
  std::printf("summary: %.1f simulated min in %.1f s wall; queue max %zu of %zu; dropped %llu; scans %llu; "
              "RSS max %.1f MB\n",
              first_time_s < 0.0 ? 0.0 : (latest.last_time_s - first_time_s) / 60.0, wall.elapsed() / 1000.0,
              max_queued, latest.queue_capacity, static_cast<unsigned long long>(latest.dropped),
              static_cast<unsigned long long>(latest.scans), max_rss_mb);
  devices.disconnectAll();
  if (csv) std::fclose(csv);
  std::printf("warnings logged: %llu\n", static_cast<unsigned long long>(warnings));
  return rc;
}
