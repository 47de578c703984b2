// The real drivers against the simulator's device server (core/sim/emulators) on pseudo-terminals, and
// `slamr record` + `slamr map` on a shipped world compared with the simulator's ground truth.
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "core/devices/device_hub.h"
#include "core/devices/protocol/id12.h"
#include "core/devices/protocol/p2os.h"
#include "core/devices/protocol/scip2_host.h"
#include "tests/support/qt_core_test_main.h"
#include "core/eval/trajectory_error.h"
#include "core/io/trajectory_io.h"
#include "core/sim/emulators/sim_device_server.h"
#include "core/slam/slam_r_estimator.h"
#include "core/sim/world_catalog.h"

using namespace slamr;
using namespace slamr::devices;

namespace {

constexpr double kTimeScale = 4.0;
// The recorder stamps each measurement with its device's own clock (core/devices/device_time_filter.h), so a
// faster clock no longer multiplies the host's scheduling jitter into the log; 5x keeps the drive follower's
// steering, which runs on arrival, well inside its loop rate.
constexpr double kRecordTimeScale = 5.0;
// The unplug test's length is set by its own waits (each device out for a second, then back): its drive must
// still be under way at the end, which at 5x the square's lap is not.
constexpr double kUnplugTimeScale = 2.0;

LinkOptions link(const std::filesystem::path& path, double silence_s) {
  LinkOptions l;
  l.port = QString::fromStdString(path.string());
  l.retry_period_s = 0.1;
  l.silence_timeout_s = silence_s;
  return l;
}

struct Rig {
  std::unique_ptr<sim::SimDeviceServer> server;
  std::unique_ptr<HokuyoDriver> laser;
  std::unique_ptr<Id12Driver> rfid;
  std::unique_ptr<PioneerDriver> base;
};

struct RigOptions {
  int laser_cluster = 1;           // MD cluster count
  double silence_timeout_s = 2.0;  // laser and base watchdogs
};

Rig startRig(const sim::World& world, sim::SimServerOptions options, const QTemporaryDir& dir,
             const RigOptions& rig_options = {}) {
  Rig rig;
  options.time_scale = kTimeScale;
  options.symlink_dir = dir.path().toStdString();
  auto server = sim::SimDeviceServer::start(world, options);
  if (!server) qFatal("cannot start the simulator: %s", server.error().message.c_str());
  rig.server = std::move(*server);
  const DeviceClock clock(kTimeScale);
  HokuyoOptions laser;
  laser.link = link(rig.server->symlinkPath(sim::SimDevice::Laser), rig_options.silence_timeout_s);
  laser.cluster = rig_options.laser_cluster;
  rig.laser = std::make_unique<HokuyoDriver>(laser);
  Id12Options rfid;
  rfid.link = link(rig.server->symlinkPath(sim::SimDevice::Rfid), 0.0);
  rig.rfid = std::make_unique<Id12Driver>(rfid);
  PioneerOptions base;
  base.link = link(rig.server->symlinkPath(sim::SimDevice::Base), rig_options.silence_timeout_s);
  rig.base = std::make_unique<PioneerDriver>(base);
  for (DeviceDriver* d : {static_cast<DeviceDriver*>(rig.laser.get()), static_cast<DeviceDriver*>(rig.rfid.get()),
                          static_cast<DeviceDriver*>(rig.base.get())}) {
    d->setClock(clock);
    d->connectDevice();
  }
  return rig;
}

bool allStreaming(const Rig& rig) {
  return rig.laser->state() == DeviceState::Streaming && rig.rfid->state() == DeviceState::Streaming &&
         rig.base->state() == DeviceState::Streaming;
}

constexpr std::array<sim::SimDevice, 3> kAllDevices{sim::SimDevice::Laser, sim::SimDevice::Rfid, sim::SimDevice::Base};

const DeviceDriver& driverOf(const Rig& rig, sim::SimDevice device) {
  switch (device) {
    case sim::SimDevice::Laser: return *rig.laser;
    case sim::SimDevice::Rfid: return *rig.rfid;
    case sim::SimDevice::Base: break;
  }
  return *rig.base;
}

// Waits until no driver has decoded or dropped anything for a while (the simulator paused): what was
// sent has then been read. False if that does not happen within `timeout_ms`.
bool drained(const Rig& rig, int timeout_ms) {
  const auto activity = [&] {
    std::uint64_t sum = 0;
    for (sim::SimDevice d : kAllDevices) {
      const DeviceStatistics s = driverOf(rig, d).statistics();
      sum += s.frames_good + s.frames_bad + s.skipped_bytes + s.measurements;
    }
    return sum;
  };
  QElapsedTimer clock;
  clock.start();
  std::uint64_t last = activity();
  int quiet_ms = 0;
  while (clock.elapsed() < timeout_ms) {
    QTest::qWait(50);
    const std::uint64_t now = activity();
    quiet_ms = now == last ? quiet_ms + 50 : 0;
    last = now;
    if (quiet_ms >= 300) return true;
  }
  return false;
}

// How many measurements the driver would emit for this one frame (garbage in front included), fed
// alone to a fresh host decoder with the checks the driver applies: an MD "99" reply that parses as a
// scan, an ID-12 frame with a good checksum, a standard SIP that decodes. The reference for what a
// corrupted frame may still yield: a change the checksums cannot see leaves a frame valid.
std::uint64_t measurementsIn(sim::SimDevice device, const std::string& bytes) {
  std::uint64_t n = 0;
  switch (device) {
    case sim::SimDevice::Laser: {
      scip2::HostParser parser;
      for (const auto& reply : parser.feed(bytes))
        n += reply.command() == "MD" && reply.status == "99" && scip2::parseScan(reply).has_value();
      break;
    }
    case sim::SimDevice::Rfid: {
      id12::Decoder decoder;
      for (const auto& frame : decoder.feed(std::string_view(bytes))) n += frame.ok;
      break;
    }
    case sim::SimDevice::Base: {
      p2os::PacketDecoder decoder;
      const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
      for (const auto& payload : decoder.feed(std::span<const std::uint8_t>(data, bytes.size())))
        n += p2os::classifyRobotPacket(payload) == p2os::RobotPacketType::StandardSip &&
             p2os::decodeSip(payload).has_value();
      break;
    }
  }
  return n;
}

// The truth's pose at `time_s`, linearly interpolated (samples sorted by time).
Pose2D truthAt(const std::vector<sim::GroundTruthSample>& truth, double time_s) {
  auto it = std::lower_bound(truth.begin(), truth.end(), time_s,
                             [](const sim::GroundTruthSample& s, double t) { return s.time_s < t; });
  if (it == truth.begin()) return truth.front().pose;
  if (it == truth.end()) return truth.back().pose;
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double f = (time_s - a.time_s) / std::max(1e-9, b.time_s - a.time_s);
  return {a.pose.x_m + f * (b.pose.x_m - a.pose.x_m), a.pose.y_m + f * (b.pose.y_m - a.pose.y_m),
          a.pose.heading_rad + f * normalizeAngle(b.pose.heading_rad - a.pose.heading_rad)};
}

// Host (recording) times and sim times differ by an unknown constant: the one that fits best.
AbsoluteTrajectoryError bestAlignedError(const std::vector<TimedPose>& estimate,
                                         const std::vector<sim::GroundTruthSample>& truth) {
  AbsoluteTrajectoryError best;
  best.rms_m = std::numeric_limits<double>::infinity();
  const double base = estimate.front().time_s - truth.front().time_s;
  const double span = truth.back().time_s - truth.front().time_s;
  std::vector<Pose2D> est;
  for (const auto& p : estimate) est.push_back(p.pose);
  for (double offset = base - span; offset <= base + span; offset += 0.02) {
    std::vector<Pose2D> paired;
    for (const auto& p : estimate) paired.push_back(truthAt(truth, p.time_s - offset));
    const auto error = absoluteTrajectoryError(est, paired);
    if (error.rms_m < best.rms_m) best = error;
  }
  return best;
}

}  // namespace

class SimEndToEndTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { registerDeviceMetaTypes(); }

  void streamsFromTheSimulator() {
    QTemporaryDir dir;
    auto world = sim::loadWorldByName("square_8_objects");
    QVERIFY(world.has_value());
    Rig rig = startRig(*world, {}, dir);
    std::vector<LaserScan> scans;
    std::vector<OdometryReading> odometry;
    // Issue 7: the live stream goes through the estimator's input guard as the worker feeds it; the URG's
    // error codes (the model's dropouts, no echo within DMAX) are no-returns, never a "NaN/inf" warning.
    SlamREstimator estimator{SlamOptions{}};
    std::vector<std::string> guard_warnings;
    estimator.setLogSink([&](LogLevel, const std::string& message) { guard_warnings.push_back(message); });
    connect(rig.laser.get(), &HokuyoDriver::scanReceived, [&](const LaserScan& s) {
      scans.push_back(s);
      estimator.addScan(s);
    });
    connect(rig.base.get(), &PioneerDriver::odometryReceived, [&](const OdometryReading& o) {
      odometry.push_back(o);
      estimator.addOdometry(o);
    });
    QTRY_VERIFY_WITH_TIMEOUT(allStreaming(rig), 15000);
    QTRY_VERIFY_WITH_TIMEOUT(scans.size() >= 10, 10000);
    QCOMPARE(scans.back().ranges_m.size(), std::size_t{682});
    QCOMPARE(rig.laser->parameters().amin, 44);
    QCOMPARE(rig.laser->parameters().amax, 725);
    QCOMPARE(rig.laser->parameters().dmax_mm, 5600);
    QCOMPARE(rig.base->identity().robot_class, std::string("Pioneer"));
    QVERIFY(QString::fromStdString(rig.base->identity().subclass).toLower().startsWith("p3at"));
    // Sensor clock and host clock agree on the scan rate (~10 Hz of device time).
    const double sensor_span = scans.back().sensor_time_s - scans.front().sensor_time_s;
    const double host_span = scans.back().time_s - scans.front().time_s;
    QVERIFY(sensor_span > 0.5 * host_span && sensor_span < 2.0 * host_span);
    QVERIFY(static_cast<double>(scans.size() - 1) / sensor_span > 5.0);

    // Odometry follows the commanded velocity (device time: the simulator's).
    rig.base->setVelocity(0.3, 0.0);
    const std::size_t mark = odometry.size();
    QTRY_VERIFY_WITH_TIMEOUT(odometry.size() > mark + 30, 15000);
    const OdometryReading& a = odometry[mark + 15];  // past the acceleration ramp
    const OdometryReading& b = odometry.back();
    const double speed = std::hypot(b.pose.x_m - a.pose.x_m, b.pose.y_m - a.pose.y_m) / (b.time_s - a.time_s);
    QVERIFY2(speed > 0.2 && speed < 0.4, qPrintable(QString::number(speed)));
    QVERIFY(std::abs(b.linear_velocity_mps - 0.3) < 0.05);
    rig.base->stop();
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(odometry.back().linear_velocity_mps) < 1e-3, 15000);

    // The error codes did occur (0.2 % dropouts, ~1.4 a scan), so the assertion below is not vacuous.
    std::size_t no_returns = 0;
    for (const LaserScan& s : scans)
      no_returns += static_cast<std::size_t>(std::count(s.ranges_m.begin(), s.ranges_m.end(), 0.0f));
    QVERIFY2(no_returns > 0, "no URG error code in the whole run");
    QVERIFY2(guard_warnings.empty(), guard_warnings.empty() ? "" : guard_warnings.front().c_str());
    QCOMPARE(estimator.badInputs().non_finite_ranges, std::uint64_t{0});
    QCOMPARE(estimator.badInputs().total(), std::uint64_t{0});
  }

  void readsTagsOnlyNearTheirObjects() {
    QTemporaryDir dir;
    auto world = sim::loadWorldByName("square_8_objects");
    auto drive = sim::loadDriveByName("square_8_objects");
    QVERIFY(world && drive);
    sim::SimServerOptions options;
    options.drive = *drive;  // the autopilot drives; we only listen
    Rig rig = startRig(*world, options, dir);
    std::vector<std::pair<TagRead, Pose2D>> reads;  // with the true pose when it arrived
    connect(rig.rfid.get(), &Id12Driver::tagRead,
            [&](const TagRead& r) { reads.emplace_back(r, rig.server->truePose()); });
    QTRY_VERIFY_WITH_TIMEOUT(reads.size() >= 1, 30000);
    QTest::qWait(static_cast<int>(30'000 / kTimeScale));  // the rest of the lap
    std::set<std::string> seen;
    for (const auto& [read, pose] : reads) {
      const auto tag = std::find_if(world->tags.begin(), world->tags.end(),
                                    [&](const sim::WorldTag& t) { return t.id == read.tag_id; });
      QVERIFY2(tag != world->tags.end(), read.tag_id.c_str());
      const auto at = sim::tagPosition(*world, *tag);
      QVERIFY(at.has_value());
      // The reader sits on the robot's right; the robot moves a little while the frame travels.
      double rx = 0.0, ry = 0.0;
      pose.transformPoint(0.0, -0.25, rx, ry);
      // The pose is taken when the test sees the read: under load that lags by up to ~0.25 s of wall
      // time (1.5 m/s of sim motion at this time scale); the next object is 0.8 m away.
      QVERIFY2(std::hypot(rx - at->x_m, ry - at->y_m) < 0.12 + 0.4, read.tag_id.c_str());
      seen.insert(read.tag_id);
    }
    QVERIFY(seen.size() >= 5);
    QVERIFY(!seen.contains("0C000621AC"));  // tag 8 faces the wall
  }

  void reconnectsAfterUnplug() {
    QTemporaryDir dir;
    auto world = sim::loadWorldByName("square_8_objects");
    QVERIFY(world.has_value());
    Rig rig = startRig(*world, {}, dir);
    QSignalSpy scans(rig.laser.get(), &HokuyoDriver::scanReceived);
    std::vector<OdometryReading> odometry;
    connect(rig.base.get(), &PioneerDriver::odometryReceived, [&](const OdometryReading& o) { odometry.push_back(o); });
    QTRY_VERIFY_WITH_TIMEOUT(allStreaming(rig), 15000);
    // Away from the origin first (0.6 m of the 1.6 m free ahead), so a reset of the odometry would show.
    rig.base->setVelocity(0.3, 0.0);
    QTRY_VERIFY_WITH_TIMEOUT(!odometry.empty() && odometry.back().pose.x_m - odometry.front().pose.x_m > 0.6, 20000);

    QVERIFY(rig.server->unplug(sim::SimDevice::Laser).has_value());
    QVERIFY(rig.server->unplug(sim::SimDevice::Base).has_value());
    QTRY_COMPARE_WITH_TIMEOUT(rig.laser->state(), DeviceState::Error, 10000);
    QTRY_COMPARE_WITH_TIMEOUT(rig.base->state(), DeviceState::Error, 10000);
    const OdometryReading last_before = odometry.back();
    const std::size_t mark = odometry.size();
    QVERIFY(rig.server->replug(sim::SimDevice::Laser).has_value());
    QVERIFY(rig.server->replug(sim::SimDevice::Base).has_value());
    QTRY_VERIFY_WITH_TIMEOUT(allStreaming(rig), 15000);
    const auto before = scans.count();
    QTRY_VERIFY_WITH_TIMEOUT(scans.count() > before + 5, 10000);
    QCOMPARE(rig.base->statistics().reconnects, std::uint64_t{1});

    // The new session restarted the robot's odometry at zero (OPEN); the driver continues from the last
    // reading, so SLAM sees no jump (the robot was stopped while unplugged, so it barely moved).
    QTRY_VERIFY_WITH_TIMEOUT(odometry.size() > mark + 3, 10000);
    const OdometryReading& first_after = odometry[mark];
    QVERIFY(first_after.time_s > last_before.time_s);
    const double jump_m =
        std::hypot(first_after.pose.x_m - last_before.pose.x_m, first_after.pose.y_m - last_before.pose.y_m);
    QVERIFY2(jump_m < 0.1, qPrintable(QStringLiteral("odometry jumps %1 m across the reconnect").arg(jump_m)));
    QVERIFY(std::abs(normalizeAngle(first_after.pose.heading_rad - last_before.pose.heading_rad)) < 0.05);
    // And it still follows the motion from there.
    rig.base->setVelocity(0.0, 0.5);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(normalizeAngle(odometry.back().pose.heading_rad - first_after.pose.heading_rad)) >
                                 0.3,
                             15000);
    QVERIFY(std::hypot(odometry.back().pose.x_m - last_before.pose.x_m,
                       odometry.back().pose.y_m - last_before.pose.y_m) < 0.1);
    rig.base->stop();
  }

  // Issue 3: 1 % of the bytes corrupted on all three links, plus bursts of 1..16 garbage bytes before
  // 10 % of the frames. The server records the fate of every streamed frame; each driver must decode
  // exactly the frames that still decode on their own: every intact one (garbage in front or not), plus
  // a corrupted one only where the damage left its checksum right (SCIP's 6-bit line sum cannot see a
  // byte changed by a multiple of 64: with this seed two laser scans get through that way). The rest
  // are counted as bad, no link is dropped. A full 682-step scan (~2.2 kB) would almost never survive
  // 1 %, so the laser streams with MD cluster count 32 (a real SCIP option: 22 values, ~98 bytes a scan,
  // ~40 % intact). The autopilot drives the lap; the reader's range is widened and it repeats a tag that
  // stays in the field, so that ~25 tag frames go out in the 3 s run. Counters are compared at quiet
  // moments (sim paused, ptys drained), so no frame is in flight at either end of the window.
  void decodesEveryIntactFrameUnderOnePercentFaults() {
    QTemporaryDir dir;
    auto world = sim::loadWorldByName("square_8_objects");
    auto drive = sim::loadDriveByName("square_8_objects");
    QVERIFY(world && drive);
    sim::SimServerOptions options;
    options.drive = *drive;
    options.seed = 2;                 // its damage pattern includes laser scans whose SCIP sums still match (see below)
    options.rfid_read_range_m = 2.0;  // always some tag in the field ...
    options.rfid_repeat_while_in_field = true;  // ... and reported every 0.5 s
    Rig rig = startRig(*world, options, dir, RigOptions{.laser_cluster = 32, .silence_timeout_s = 5.0});
    QTRY_VERIFY_WITH_TIMEOUT(allStreaming(rig), 15000);

    rig.server->setPaused(true);
    QVERIFY(drained(rig, 5000));
    std::array<DeviceStatistics, 3> before;
    for (sim::SimDevice d : kAllDevices) before[static_cast<std::size_t>(d)] = driverOf(rig, d).statistics();
    sim::FaultOptions faults;
    faults.corrupt_fraction = 0.01;
    faults.garbage_probability = 0.1;  // bursts of 1..16 bytes: ~0.8 byte a frame
    for (sim::SimDevice d : kAllDevices) {
      rig.server->setFaults(d, faults);
      rig.server->setFrameRecording(d, 100'000);
    }
    const auto stats0 = [&] {
      std::array<sim::SimDeviceStats, 3> s;
      for (sim::SimDevice d : kAllDevices) s[static_cast<std::size_t>(d)] = rig.server->stats(d);
      return s;
    }();
    rig.server->setPaused(false);
    QTest::qWait(3000);
    rig.server->setPaused(true);
    for (sim::SimDevice d : kAllDevices) rig.server->setFaults(d, {});
    QVERIFY(drained(rig, 5000));

    for (sim::SimDevice d : kAllDevices) {
      const auto i = static_cast<std::size_t>(d);
      const DeviceStatistics after = driverOf(rig, d).statistics();
      const sim::SimDeviceStats sent = rig.server->stats(d);
      const std::vector<sim::SentFrame> frames = rig.server->takeSentFrames(d);
      std::uint64_t intact = 0, after_garbage = 0, corrupted = 0, expected = 0, corrupted_still_valid = 0;
      for (const sim::SentFrame& frame : frames) {
        const std::uint64_t n = measurementsIn(d, frame.bytes);
        if (frame.fate == sim::FrameFate::Corrupted) {
          ++corrupted;
          corrupted_still_valid += n;
        } else {
          ++intact;
          after_garbage += frame.fate == sim::FrameFate::AfterGarbage;
          QCOMPARE(n, std::uint64_t{1});  // an undamaged frame, garbage in front or not, is one measurement
        }
        expected += n;
      }
      QCOMPARE(static_cast<std::uint64_t>(frames.size()), sent.frames_streamed - stats0[i].frames_streamed);
      QCOMPARE(corrupted, sent.frames_corrupted - stats0[i].frames_corrupted);
      const std::uint64_t decoded = after.measurements - before[i].measurements;
      const std::uint64_t bad = after.frames_bad - before[i].frames_bad;
      const std::uint64_t skipped = after.skipped_bytes - before[i].skipped_bytes;
      const std::uint64_t bytes = sent.bytes_out - stats0[i].bytes_out;
      const std::uint64_t damaged =
          sent.bytes_corrupted - stats0[i].bytes_corrupted + sent.garbage_bytes - stats0[i].garbage_bytes;
      qInfo(
          "%s: %zu frames, %llu intact (%llu after garbage), %llu corrupted (%llu still valid); %llu of %llu bytes damaged; "
          "driver: %llu decoded, %llu bad, %llu bytes skipped",
          std::string(sim::deviceName(d)).c_str(), frames.size(), static_cast<unsigned long long>(intact),
          static_cast<unsigned long long>(after_garbage), static_cast<unsigned long long>(corrupted),
          static_cast<unsigned long long>(corrupted_still_valid), static_cast<unsigned long long>(damaged),
          static_cast<unsigned long long>(bytes), static_cast<unsigned long long>(decoded),
          static_cast<unsigned long long>(bad), static_cast<unsigned long long>(skipped));
      QVERIFY2(intact >= 10, sim::deviceName(d).data());
      QVERIFY2(corrupted >= 1, sim::deviceName(d).data());
      QCOMPARE(decoded, expected);
      QVERIFY2(bad > 0, sim::deviceName(d).data());      // the damage was seen and counted
      QCOMPARE(after.reconnects, before[i].reconnects);  // no link was dropped
    }
    rig.server->setPaused(false);
    QVERIFY(allStreaming(rig));
  }

#ifdef SLAMR_BINARY
  // `slamr record` on a shipped world with its drive script, then `slamr map` on the recording: the
  // trajectory must match the simulator's ground truth.
  void recordThenMapMatchesGroundTruth_data() {
    QTest::addColumn<QString>("world_name");
    QTest::addColumn<int>("min_tag_reads");
    QTest::addColumn<int>("duration_s");
    QTest::newRow("empty_square") << QStringLiteral("empty_square") << 0 << 120;
    QTest::newRow("square_8_objects") << QStringLiteral("square_8_objects") << 5 << 120;
    QTest::newRow("semi_rectangular") << QStringLiteral("semi_rectangular") << 3 << 120;
    // `slamr record --drive` steers by odometry (a real robot has no ground truth): after tens of metres the reader
    // no longer passes within its 12 cm of every tag, so no tag count is asserted for the 90 m office loop.
    QTest::newRow("office_loop") << QStringLiteral("office_loop") << 0 << 400;
  }

  // Every shipped world, driven by its own script.
  void recordThenMapMatchesGroundTruth() {
    QFETCH(QString, world_name);
    QFETCH(int, min_tag_reads);
    QFETCH(int, duration_s);
    QTemporaryDir dir;
    auto world = sim::loadWorldByName(world_name.toStdString());
    QVERIFY(world.has_value());
    sim::SimServerOptions options;
    options.time_scale = kRecordTimeScale;
    options.symlink_dir = dir.path().toStdString();
    auto server = sim::SimDeviceServer::start(*world, options);
    QVERIFY2(server.has_value(), server ? "" : server.error().message.c_str());
    const QString log = dir.filePath("run.clf");
    const auto port = [&](sim::SimDevice d) { return QString::fromStdString((*server)->symlinkPath(d).string()); };
    QProcess record;
    record.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    record.start(QStringLiteral(SLAMR_BINARY),
                 {"record", "--laser", port(sim::SimDevice::Laser), "--rfid", port(sim::SimDevice::Rfid), "--base",
                  port(sim::SimDevice::Base), "-o", log, "--drive", world_name, "--time-scale",
                  QString::number(kRecordTimeScale), "--laser-offset", "0.16", "--duration",
                  QString::number(duration_s), "-q"});
    QVERIFY(record.waitForStarted(5000));
    QVERIFY(record.waitForFinished(1000 * duration_s));
    QCOMPARE(record.exitCode(), 0);
    const auto truth = (*server)->groundTruth();
    (*server)->stop();

    QProcess map;
    map.setProcessChannelMode(QProcess::ForwardedChannels);
    map.start(QStringLiteral(SLAMR_BINARY), {"map", log, "-o", dir.filePath("map"), "-q"});
    QVERIFY(map.waitForFinished(120'000));
    QCOMPARE(map.exitCode(), 0);
    auto trajectory = readTrajectoryFile(dir.filePath("map/trajectory.txt").toStdString(), {});
    QVERIFY(trajectory.has_value());
    QVERIFY(trajectory->size() > 80);  // every shipped lap is at least ~11 s of driving at 10 scans/s
    QVERIFY(truth.size() > 80);
    const auto error = bestAlignedError(*trajectory, truth);
    qInfo("record + map on %s: %zu poses, ATE mean %.3f m, rms %.3f m, max %.3f m", qPrintable(world_name), error.poses,
          error.mean_m, error.rms_m, error.max_m);
    // The raw odometry of the same recording, for comparison (the accuracy floor without SLAM).
    QProcess odometry;
    odometry.start(QStringLiteral(SLAMR_BINARY), {"map", log, "-o", dir.filePath("odo"), "-q", "--odometry-only"});
    QVERIFY(odometry.waitForFinished(60'000));
    auto odometry_path = readTrajectoryFile(dir.filePath("odo/trajectory.txt").toStdString(), {});
    QVERIFY(odometry_path.has_value());
    const auto odometry_error = bestAlignedError(*odometry_path, truth);
    qInfo("odometry only: ATE mean %.3f m, rms %.3f m, max %.3f m", odometry_error.mean_m, odometry_error.rms_m,
          odometry_error.max_m);
    // Generous bounds, set when the log carried arrival times (a 5x recording under load 14 now gives rms 9 mm).
    // The office loop's 90 m of corridors once drifted to rms 0.19-0.34 m against 0.04 m for raw odometry (a match
    // slid along the corridors' weak axis); SLAM must not be worse than its own odometry beyond that jitter.
    QVERIFY(error.rms_m < 0.15);
    QVERIFY(error.max_m < 0.40);
    QVERIFY2(error.rms_m < odometry_error.rms_m + 0.03, "SLAM is worse than the raw odometry");
    // The recording has tag reads (RFID lines) for the objects the loop passes.
    QFile file(log);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    QVERIFY(text.count("\nRFID ") >= min_tag_reads);
    QVERIFY(text.count("\nODOM ") > 100);
  }
  // Issue 7: each device unplugged and replugged in turn while `slamr record` drives the lap. The log must
  // hold no measurement twice and none out of order (each kind's timestamps strictly increasing, the file in
  // time order), the odometry must not jump at the base's reconnect, the recording must still map against
  // the ground truth, and every reconnect must be in the recorder's output.
  void recordSurvivesEachDeviceUnpluggedAndReplugged() {
    QTemporaryDir dir;
    auto world = sim::loadWorldByName("square_8_objects");
    QVERIFY(world.has_value());
    sim::SimServerOptions options;
    options.time_scale = kUnplugTimeScale;
    options.symlink_dir = dir.path().toStdString();
    auto server = sim::SimDeviceServer::start(*world, options);
    QVERIFY2(server.has_value(), server ? "" : server.error().message.c_str());
    const QString log = dir.filePath("run.clf");
    const auto port = [&](sim::SimDevice d) { return QString::fromStdString((*server)->symlinkPath(d).string()); };
    QProcess record;
    record.start(QStringLiteral(SLAMR_BINARY),
                 {"record", "--laser", port(sim::SimDevice::Laser), "--rfid", port(sim::SimDevice::Rfid), "--base",
                  port(sim::SimDevice::Base), "-o", log, "--drive", "square_8_objects", "--time-scale",
                  QString::number(kUnplugTimeScale), "--laser-offset", "0.16", "--duration", "120"});
    QVERIFY(record.waitForStarted(5000));
    QByteArray status;  // the recorder's stderr: state changes and log messages
    const auto streamingCount = [&](const char* device) {
      status += record.readAllStandardError();
      return status.count(QByteArray(device) + ": streaming");
    };
    QTRY_VERIFY_WITH_TIMEOUT(streamingCount("laser") >= 1 && streamingCount("base") >= 1 && streamingCount("rfid") >= 1,
                             30000);
    QTest::qWait(2000);  // driving
    const std::array<const char*, 3> names{"laser", "rfid", "base"};
    for (std::size_t k = 0; k < kAllDevices.size(); ++k) {
      QVERIFY((*server)->unplug(kAllDevices[k]).has_value());
      QTest::qWait(1000);
      QVERIFY((*server)->replug(kAllDevices[k]).has_value());
      QTRY_VERIFY_WITH_TIMEOUT(streamingCount(names[k]) >= 2, 30000);
      QTest::qWait(1500);  // mapping goes on
    }
    record.terminate();  // SIGTERM: a clean stop, the summary is printed
    QVERIFY(record.waitForFinished(30000));
    status += record.readAllStandardError();
    QCOMPARE(record.exitStatus(), QProcess::NormalExit);
    QCOMPARE(record.exitCode(), 0);
    const auto truth = (*server)->groundTruth();
    (*server)->stop();

    // Every reconnect is in the output: the summary counts one per device, the base says how it continued.
    for (const char* name : names) {
      const QRegularExpression summary(QStringLiteral("\\n  %1: .* (\\d+) reconnects").arg(QLatin1String(name)));
      const auto match = summary.match(QString::fromUtf8(status));
      QVERIFY2(match.hasMatch() && match.captured(1).toInt() >= 1, qPrintable(QString::fromUtf8(status.right(600))));
    }
    QVERIFY(status.contains("base: reconnected, odometry continues from the last reading"));

    // No measurement twice, none out of order.
    QFile file(log);
    QVERIFY(file.open(QIODevice::ReadOnly));
    std::map<QByteArray, double> last_time;
    std::set<QByteArray> scan_ranges;
    double last_any = -1.0;
    std::optional<Pose2D> last_odometry;
    double last_odometry_time_s = 0.0;
    double largest_odometry_step_m = 0.0;
    double fastest_odometry_mps = 0.0;  // a step over its own time: a jump is fast, a gap while unplugged is not
    std::size_t scans = 0, odometry = 0, tags = 0;
    while (!file.atEnd()) {
      const QByteArray line = file.readLine().trimmed();
      if (line.isEmpty() || line.startsWith('#') || line.startsWith("PARAM")) continue;
      const QList<QByteArray> f = line.split(' ');
      QVERIFY(f.size() > 4);
      const QByteArray kind = f.front();
      const double time_s = f[f.size() - 3].toDouble();
      QVERIFY2(!last_time.contains(kind) || time_s > last_time[kind], line.left(80).constData());
      QVERIFY2(time_s >= last_any, line.left(80).constData());
      last_time[kind] = time_s;
      last_any = time_s;
      if (kind == "ROBOTLASER1" || kind == "FLASER") {
        ++scans;
        const qsizetype n = kind == "FLASER" ? f[1].toInt() : f[8].toInt();
        const qsizetype first = kind == "FLASER" ? 2 : 9;
        QVERIFY(n > 0 && first + n <= f.size());
        QByteArray ranges;
        for (qsizetype i = first; i < first + n; ++i) ranges += f[i] + ' ';
        QVERIFY2(scan_ranges.insert(ranges).second, "a scan is in the log twice");
      } else if (kind == "ODOM") {
        ++odometry;
        const Pose2D pose{f[1].toDouble(), f[2].toDouble(), f[3].toDouble()};
        if (last_odometry) {
          const double step_m = std::hypot(pose.x_m - last_odometry->x_m, pose.y_m - last_odometry->y_m);
          largest_odometry_step_m = std::max(largest_odometry_step_m, step_m);
          fastest_odometry_mps = std::max(fastest_odometry_mps, step_m / (time_s - last_odometry_time_s));
        }
        last_odometry = pose;
        last_odometry_time_s = time_s;
      } else if (kind == "RFID") {
        ++tags;
      }
    }
    qInfo(
        "unplug/replug recording: %zu scans, %zu odometry, %zu tag reads; largest odometry step %.3f m, fastest "
        "%.2f m/s",
        scans, odometry, tags, largest_odometry_step_m, fastest_odometry_mps);
    QVERIFY(scans > 50 && odometry > 50);
    // Before the driver fix the odometry jumped 0.6 m within one SIP at the base's reconnect (6 m/s). The step
    // across the reconnect itself spans the time the base was away (0.19 m idle, over 0.2 m once under load), so
    // it is judged by its speed: faster than a P3-AT can drive (1.2 m/s at most, our driver's old assumption) is
    // a jump.
    QVERIFY2(fastest_odometry_mps < 1.2, "the odometry jumps at a reconnect");

    // The map is kept: the recording maps, and the trajectory matches the ground truth as without unplugs.
    QProcess map;
    map.setProcessChannelMode(QProcess::ForwardedChannels);
    map.start(QStringLiteral(SLAMR_BINARY), {"map", log, "-o", dir.filePath("map"), "-q"});
    QVERIFY(map.waitForFinished(120'000));
    QCOMPARE(map.exitCode(), 0);
    auto trajectory = readTrajectoryFile(dir.filePath("map/trajectory.txt").toStdString(), {});
    QVERIFY(trajectory.has_value() && trajectory->size() > 50);
    const auto error = bestAlignedError(*trajectory, truth);
    // The same recording's raw odometry, aligned the same way: arrival times carry the host's load (a run in
    // parallel with the whole suite once gave SLAM rms 0.17 m), so SLAM is judged against its own odometry,
    // which the reconnects would have broken first (before the driver fix the odometry jumped 0.6 m).
    QProcess odometry_only;
    odometry_only.start(QStringLiteral(SLAMR_BINARY), {"map", log, "-o", dir.filePath("odo"), "-q", "--odometry-only"});
    QVERIFY(odometry_only.waitForFinished(60'000));
    auto odometry_path = readTrajectoryFile(dir.filePath("odo/trajectory.txt").toStdString(), {});
    QVERIFY(odometry_path.has_value());
    const auto odometry_error = bestAlignedError(*odometry_path, truth);
    qInfo("record with unplugs + map: %zu poses, ATE rms %.3f m, max %.3f m (odometry only: rms %.3f m, max %.3f m)",
          error.poses, error.rms_m, error.max_m, odometry_error.rms_m, odometry_error.max_m);
    QVERIFY2(error.rms_m < std::max(0.15, odometry_error.rms_m + 0.05), "SLAM lost the map at a reconnect");
    QVERIFY(error.max_m < std::max(0.40, odometry_error.max_m + 0.10));
  }

  // Ctrl-C / SIGTERM ends a recording cleanly (exit 0, robot stopped); kill -9 keeps what was written.
  void recordStopsOnSignalAndSurvivesKill() {
    QTemporaryDir dir;
    auto world = sim::loadWorldByName("square_8_objects");
    QVERIFY(world.has_value());
    sim::SimServerOptions options;
    options.time_scale = kRecordTimeScale;
    options.symlink_dir = dir.path().toStdString();
    auto server = sim::SimDeviceServer::start(*world, options);
    QVERIFY(server.has_value());
    const auto port = [&](sim::SimDevice d) { return QString::fromStdString((*server)->symlinkPath(d).string()); };
    const auto run = [&](const QString& log, bool hard) -> QByteArray {
      QProcess record;
      record.start(QStringLiteral(SLAMR_BINARY),
                   {"record", "--laser", port(sim::SimDevice::Laser), "--base", port(sim::SimDevice::Base), "-o", log,
                    "--time-scale", QString::number(kRecordTimeScale), "-q"});
      if (!record.waitForStarted(5000)) return {};
      QFile file(log);
      for (int i = 0; i < 400 && file.size() < 40'000; ++i) QTest::qWait(50);  // some scans are in
      if (hard) record.kill();
      else record.terminate();
      record.waitForFinished(10'000);
      if (!hard && (record.exitStatus() != QProcess::NormalExit || record.exitCode() != 0)) return {};
      return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
    };
    const QByteArray clean = run(dir.filePath("term.clf"), false);
    QVERIFY(clean.count("\nROBOTLASER1 ") >= 3);
    QVERIFY(clean.endsWith('\n'));
    const QByteArray killed = run(dir.filePath("kill.clf"), true);
    QVERIFY(killed.count("\nROBOTLASER1 ") >= 3);
    QProcess map;
    map.start(QStringLiteral(SLAMR_BINARY), {"map", dir.filePath("kill.clf"), "-o", dir.filePath("kill-map"), "-q"});
    QVERIFY(map.waitForFinished(60'000));
    QCOMPARE(map.exitCode(), 0);
  }
#endif
};

SLAMR_CORE_TEST_MAIN(SimEndToEndTest)
#include "sim_end_to_end_test.moc"
