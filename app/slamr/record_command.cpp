// `slamr record`: headless recording of the live devices into a CARMEN text log (docs/recording.md).
// The drivers run on the device hub's thread; this thread writes every measurement as it arrives and,
// with --drive, plays the drive script from the base's odometry.
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include <QCoreApplication>
#include <QTimer>

#include "app/slamr/cli_options.h"
#include "app/slamr/commands.h"
#include "core/devices/device_hub.h"
#include "core/io/carmen_writer.h"
#include "core/io/file_sink.h"
#include "core/sim/drive_follower.h"
#include "core/sim/drive_script.h"
#include "core/sim/world_catalog.h"
#include "core/slam/measurement_pairing.h"

namespace slamr::cli {

namespace {

constexpr double kP3atUrgMount_m = 0.16;  // as core/sim/urg_model.h mounts the simulated URG

const char* kRecordDescription =
    "Records the live devices into a CARMEN log (ODOM, ROBOTLASER1/FLASER, RFID), written as data arrives.\n"
    "Stops at the end of the drive script, after --duration, or on Ctrl-C; the robot is stopped first.";

// The words as given; parseRecordOptions checks what goes together.
struct RecordArgs {
  std::optional<std::string> laser, rfid, base, output, drive, start;
  double duration_s = 0.0;
  double laser_offset_m = kP3atUrgMount_m;
  double time_scale = 1.0;
  bool quiet = false;
};

int fail(const std::string& reason) {
  std::fprintf(stderr, "slamr record: %s\n", reason.c_str());
  return 1;
}

std::atomic<bool> g_interrupted{false};
extern "C" void onInterrupt(int) { g_interrupted = true; }

// Appends straight to the file descriptor: each line is in the kernel as soon as it is written, so a
// killed recorder loses at most the message in flight (AtomicFileSink would lose the whole run).
class AppendFileSink final : public FileSink {
 public:
  static Result<std::unique_ptr<AppendFileSink>> open(const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) return makeError(path + ": " + std::strerror(errno));
    return std::unique_ptr<AppendFileSink>(new AppendFileSink(path, fd));
  }
  ~AppendFileSink() override {
    if (m_fd >= 0) ::close(m_fd);
  }
  Result<void> write(std::string_view bytes) override {
    while (!bytes.empty()) {
      const ssize_t n = ::write(m_fd, bytes.data(), bytes.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return makeError(m_path + ": write failed: " + std::strerror(errno));
      bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    return {};
  }
  Result<void> close() override {
    if (m_fd < 0) return {};
    ::fsync(m_fd);
    const int rc = ::close(m_fd);
    m_fd = -1;
    if (rc != 0) return makeError(m_path + ": " + std::strerror(errno));
    return {};
  }
  const std::string& path() const override { return m_path; }

 private:
  AppendFileSink(std::string path, int fd) : m_path(std::move(path)), m_fd(fd) {}
  std::string m_path;
  int m_fd;
};

struct RecordOptions {
  std::optional<std::string> laser, rfid, base;
  std::string output;
  std::optional<sim::DriveScript> drive;
  std::optional<Pose2D> start;
  double duration_s = 0.0;  // 0: no limit
  double laser_offset_m = kP3atUrgMount_m;
  double time_scale = 1.0;
  bool quiet = false;
};

Result<Pose2D> parsePose(const std::string& text) {
  Pose2D pose;
  char comma1 = 0, comma2 = 0;
  std::istringstream in(text);
  if (!(in >> pose.x_m >> comma1 >> pose.y_m >> comma2 >> pose.heading_rad) || comma1 != ',' || comma2 != ',')
    return makeError("--start expects X,Y,THETA (metres, metres, radians), got '" + text + "'");
  return pose;
}

Result<sim::DriveScript> loadDrive(const std::string& what) {
  if (std::filesystem::exists(what)) return sim::loadDriveScriptFile(what);
  if (auto shipped = sim::loadDriveByName(what)) return shipped;
  return makeError("--drive: no file and no shipped drive script named '" + what + "'");
}

Result<RecordOptions> parseRecordOptions(const RecordArgs& args) {
  RecordOptions o;
  o.laser = args.laser;
  o.rfid = args.rfid;
  o.base = args.base;
  if (!args.output) return makeError("needs -o FILE");
  o.output = *args.output;
  if (!o.laser && !o.rfid && !o.base) return makeError("needs at least one of --laser, --rfid, --base");
  o.duration_s = args.duration_s;
  o.laser_offset_m = args.laser_offset_m;
  o.time_scale = args.time_scale;
  if (args.start) {
    auto pose = parsePose(*args.start);
    if (!pose) return std::unexpected(pose.error());
    o.start = *pose;
  }
  if (args.drive) {
    if (!o.base) return makeError("--drive needs --base");
    auto script = loadDrive(*args.drive);
    if (!script) return std::unexpected(script.error());
    o.drive = std::move(*script);
  }
  o.quiet = args.quiet;
  return o;
}

devices::DeviceHubOptions hubOptions(const RecordOptions& o) {
  devices::DeviceHubOptions h;
  h.time_scale = o.time_scale;
  const auto link = [](const std::string& port, qint32 baud, double silence_s) {
    devices::LinkOptions l;
    l.port = QString::fromStdString(port);
    l.baud_rate = baud;
    l.silence_timeout_s = silence_s;
    return l;
  };
  if (o.laser) {
    devices::HokuyoOptions laser;
    laser.link = link(*o.laser, 115200, 2.0);
    laser.laser_offset = {o.laser_offset_m, 0.0, 0.0};
    h.laser = laser;
  }
  if (o.rfid) {
    devices::Id12Options rfid;
    rfid.link = link(*o.rfid, 9600, 0.0);
    h.rfid = rfid;
  }
  if (o.base) {
    devices::PioneerOptions base;
    base.link = link(*o.base, 9600, 2.0);
    h.base = base;
  }
  return h;
}

class Recorder {
 public:
  Recorder(RecordOptions options, FileSink& sink)
      : m_options(std::move(options)),
        m_writer(sink, {}),
        m_hub(std::make_unique<devices::DeviceHub>(hubOptions(m_options))) {
    if (m_options.drive) {
      m_follower.emplace(*m_options.drive);
      m_start = m_options.start.value_or(Pose2D{});
      if (!m_options.start && !m_options.drive->world.empty()) {
        if (auto world = sim::loadWorldByName(m_options.drive->world)) m_start = world->start;
      }
    }
    // The measurements come queued from the drivers on the device thread, in the order they were emitted.
    constexpr auto queued = Qt::QueuedConnection;
    if (m_hub->laser()) {
      QObject::connect(
          m_hub->laser(), &devices::HokuyoDriver::scanReceived, &m_context, [this](const LaserScan& s) { onScan(s); },
          queued);
    }
    if (m_hub->base()) {
      QObject::connect(
          m_hub->base(), &devices::PioneerDriver::odometryReceived, &m_context,
          [this](const OdometryReading& o) { onOdometry(o); }, queued);
    }
    if (m_hub->rfid()) {
      QObject::connect(
          m_hub->rfid(), &devices::Id12Driver::tagRead, &m_context, [this](const TagRead& t) { m_pairing.push(t); },
          queued);
    }
    QObject::connect(m_hub.get(), &devices::DeviceHub::deviceStateChanged, &m_context,
                     [this](const QString& device, devices::DeviceState state) { onState(device, state); });
    QObject::connect(m_hub.get(), &devices::DeviceHub::statisticsUpdated, &m_context,
                     [this](const QString& device, const devices::DeviceStatistics& s) { m_stats[device] = s; });
    QObject::connect(m_hub.get(), &devices::DeviceHub::deviceError, &m_context,
                     [](const QString& message) { std::fprintf(stderr, "slamr record: %s\n", qPrintable(message)); });
    QObject::connect(m_hub.get(), &devices::DeviceHub::logMessage, &m_context, [this](const QString& message) {
      if (!m_options.quiet) std::fprintf(stderr, "%s\n", qPrintable(message));
    });
    QObject::connect(&m_tick, &QTimer::timeout, &m_context, [this] { onTick(); });
  }

  Result<void> start() {
    std::map<std::string, std::string> params{{"robot_frontlaser_offset", std::to_string(m_options.laser_offset_m)}};
    if (m_options.time_scale != 1.0) params["slamr_time_scale"] = std::to_string(m_options.time_scale);
    if (auto header = m_writer.writeHeader(params); !header) return header;
    m_begin_s = m_hub->clock().now_s();
    m_hub->start();
    m_tick.start(100);
    return {};
  }

  int exitCode() const { return m_exit_code; }

 private:
  bool deviceWanted(const QString& name) const {
    return (name == "laser" && m_options.laser) || (name == "rfid" && m_options.rfid) ||
           (name == "base" && m_options.base);
  }
  bool allStreaming() const {
    for (const QString& name : {QStringLiteral("laser"), QStringLiteral("rfid"), QStringLiteral("base")}) {
      if (!deviceWanted(name)) continue;
      const auto it = m_states.find(name);
      if (it == m_states.end() || it->second != devices::DeviceState::Streaming) return false;
    }
    return true;
  }

  void onState(const QString& device, devices::DeviceState state) {
    m_states[device] = state;
    if (!m_options.quiet)
      std::fprintf(stderr, "%s: %s\n", qPrintable(device), std::string(devices::deviceStateName(state)).c_str());
  }

  void write(const Measurement& m) {
    if (m_finishing) return;
    if (auto written = m_writer.write(m); !written) {
      std::fprintf(stderr, "slamr record: %s\n", written.error().message.c_str());
      m_exit_code = 1;
      finish("write error");
    }
  }

  // The scan goes out with the odometry of its own time, as the estimator pairs it (measurement_pairing.h): the log
  // then maps exactly as the live run did. It waits for the odometry reading after it (a SIP cycle or so).
  void onScan(const LaserScan& scan) {
    ++m_scans;
    m_pairing.push(scan);
  }

  void onOdometry(const OdometryReading& odometry) {
    if (!m_odometry_origin) m_odometry_origin = odometry.pose;
    m_pairing.push(odometry);
    if (!m_follower || m_finishing) return;
    if (!m_driving) {
      if (!allStreaming()) return;  // the map should see the start: wait for every device
      m_driving = true;
      m_odometry_origin = odometry.pose;
      if (!m_options.quiet) std::fprintf(stderr, "driving '%s'\n", m_follower->script().name.c_str());
    }
    // A real robot has no ground truth: the script follows the odometry, placed at the start pose.
    const Pose2D pose = m_start * relativePose(*m_odometry_origin, odometry.pose);
    const sim::VelocityCommand command = m_follower->update(pose, odometry.time_s);
    if (m_follower->finished()) return finish("end of the drive script");
    m_hub->setVelocity(command.linear_mps, command.angular_radps);
  }

  void onTick() {
    if (g_interrupted) return finish("interrupted");
    const double now = m_hub->clock().now_s();
    if (m_options.duration_s > 0.0 && now - m_begin_s >= m_options.duration_s) return finish("duration reached");
    if (!m_options.quiet && now - m_last_status_s >= 5.0 * m_options.time_scale) {
      m_last_status_s = now;
      std::fprintf(stderr, "%.0f s: %zu messages (%zu scans)\n", now - m_begin_s, m_writer.messagesWritten(), m_scans);
    }
  }

  void finish(const char* reason) {
    if (m_finishing) return;
    m_finishing = true;
    m_tick.stop();
    if (!m_options.quiet) std::fprintf(stderr, "stopping: %s\n", reason);
    m_hub->stopRobot();
    // Let the stop command leave before the session is closed.
    QTimer::singleShot(200, &m_context, [this] {
      m_hub->stop();
      m_finishing = false;  // what the pairing still holds is written, then nothing more
      m_pairing.finish();
      m_finishing = true;
      if (auto closed = m_writer.close(); !closed) {
        std::fprintf(stderr, "slamr record: %s\n", closed.error().message.c_str());
        m_exit_code = 1;
      }
      printSummary();
      QCoreApplication::quit();
    });
  }

  void printSummary() const {
    std::fprintf(stderr, "%s: %zu messages (%zu scans)\n", m_options.output.c_str(), m_writer.messagesWritten(), m_scans);
    for (const auto& [device, s] : m_stats) {
      std::fprintf(stderr, "  %s: %llu good, %llu bad frames, %llu bytes skipped, %llu reconnects\n", qPrintable(device),
                   static_cast<unsigned long long>(s.frames_good), static_cast<unsigned long long>(s.frames_bad),
                   static_cast<unsigned long long>(s.skipped_bytes), static_cast<unsigned long long>(s.reconnects));
    }
    // Measurements that came out of time order (a device thread lagging on a loaded machine) are counted here.
    if (const std::string late = describeLateData(m_pairing.stats()); !late.empty())
      std::fprintf(stderr, "  time order: %s\n", late.c_str());
  }

  RecordOptions m_options;
  CarmenWriter m_writer;
  MeasurementPairing m_pairing{[this](const Measurement& m) { write(m); }};
  QObject m_context;  // receives the hub's queued signals on this thread
  std::unique_ptr<devices::DeviceHub> m_hub;
  QTimer m_tick;
  std::optional<sim::DriveFollower> m_follower;
  Pose2D m_start;
  std::optional<Pose2D> m_odometry_origin;
  std::map<QString, devices::DeviceState> m_states;
  std::map<QString, devices::DeviceStatistics> m_stats;
  double m_begin_s = 0.0;
  double m_last_status_s = 0.0;
  std::size_t m_scans = 0;
  bool m_driving = false;
  bool m_finishing = false;
  int m_exit_code = 0;
};

int runRecord(const RecordArgs& args) {
  auto options = parseRecordOptions(args);
  if (!options) return fail(options.error().message);
  auto sink = AppendFileSink::open(options->output);
  if (!sink) return fail(sink.error().message);

  static int argc = 1;
  static char name[] = "slamr";
  static char* argv[] = {name, nullptr};
  std::unique_ptr<QCoreApplication> app;
  if (!QCoreApplication::instance()) app = std::make_unique<QCoreApplication>(argc, argv);
  g_interrupted = false;
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);

  int code = 0;
  {
    Recorder recorder(std::move(*options), **sink);
    if (auto started = recorder.start(); !started) return fail(started.error().message);
    QCoreApplication::exec();
    code = recorder.exitCode();
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  return code;
}

}  // namespace

CommandRun addRecordCommand(CLI::App& slamr) {
  CLI::App* record =
      slamr.add_subcommand("record", "record a live run as a CARMEN log (--laser P --rfid P --base P -o FILE)");
  record->footer(kRecordDescription);
  auto args = std::make_shared<RecordArgs>();
  addText(*record, "--laser", args->laser, "PORT", "Hokuyo URG (SCIP 2.0) serial port");
  addText(*record, "--rfid", args->rfid, "PORT", "ID-12 RFID reader serial port");
  addText(*record, "--base", args->base, "PORT", "Pioneer 3 (ARCOS/P2OS) serial port");
  addText(*record, "-o,--output", args->output, "FILE", "the CARMEN log to write (replaced)");
  addText(*record, "--drive", args->drive, "SCRIPT",
          "drive the base along a drive script (file, or a shipped name such as office_loop)");
  addText(*record, "--start", args->start, "X,Y,THETA",
          "where the robot starts in the script's frame (default: the start of the script's world)");
  addReal(*record, "--duration", args->duration_s, {0.0, 1e7, "s (0 = until stopped)"},
          "stop after S seconds of recording");
  addReal(*record, "--laser-offset", args->laser_offset_m, {-5.0, 5.0, "m"},
          "laser mount ahead of the robot centre (default 0.16: a URG on a P3-AT's top plate, where the simulator "
          "mounts it)");
  addReal(*record, "--time-scale", args->time_scale, {0.01, 1000.0},
          "the devices run K times faster than real time (a simulator's time_scale; default 1)");
  addSwitch(*record, "-q,--quiet", args->quiet, "no status lines on stderr");
  return [args] { return runRecord(*args); };
}

}  // namespace slamr::cli
