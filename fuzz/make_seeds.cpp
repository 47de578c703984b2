// Writes the binary seed inputs of the protocol fuzzers (fuzz/corpus/<target>/seed-*) with the codecs' own
// encoders, so the seeds are well formed frames the fuzzers then mutate. Run once by hand:
//   build-fuzz/fuzz/fuzz_make_seeds fuzz/corpus
// The text formats' seeds are hand-written files.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/devices/protocol/id12.h"
#include "core/devices/protocol/p2os.h"
#include "core/devices/protocol/scip2_device.h"
#include "core/devices/protocol/scip2_host.h"
#include "core/io/session/measurement_blob.h"
#include "core/io/session/session_writer.h"

namespace {

namespace fs = std::filesystem;

void writeSeed(const fs::path& root, const std::string& target, const std::string& name, std::string_view bytes) {
  fs::create_directories(root / target);
  std::ofstream out(root / target / ("seed-" + name), std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string asString(const std::vector<std::uint8_t>& bytes) { return {bytes.begin(), bytes.end()}; }

void scip2Seeds(const fs::path& root) {
  using namespace slamr::scip2;
  const auto params = urg04lxParameters();
  VersionInfo version{"Hokuyo Automatic Co.,Ltd.", "SOKUIKI Sensor URG-04LX", "3.3.00", "SCIP 2.0", "H0000001"};
  StatusInfo status{params.model, "ON", "Initial(600[rpm])", "001 Single", "115200", "0012AB", "Stable 000 no error."};
  writeSeed(root, "scip2_host", "version", replyVersion("VV", version));
  writeSeed(root, "scip2_host", "parameters", replyParameters("PP;tag1", params));
  writeSeed(root, "scip2_host", "status", replyStatusInfo("II", status) + replyStatus("BM", "00"));
  writeSeed(root, "scip2_host", "timestamp", replyTimestamp("TM1", 0x123456));
  std::vector<std::uint32_t> ranges;
  for (int i = 0; i < 80; ++i) ranges.push_back(static_cast<std::uint32_t>(i < 3 ? i : 500 + 37 * i));
  writeSeed(root, "scip2_host", "gd", replyScan("GD0044012301", "00", ScanCommand::GD, 4711, ranges));
  writeSeed(root, "scip2_host", "ms-stream",
            replyStatus("MS0100013002101;s", "00") + replyScan("MS0100013002100;s", "99", ScanCommand::MS, 99, ranges));
  writeSeed(root, "scip2_host", "scip11", std::string("SCIP2.0\n0\n\n") + replyStatus("QT", "00"));

  writeSeed(root, "scip2_device", "handshake", "\nSCIP2.0\nVV\nPP\nII\nBM\n");
  writeSeed(root, "scip2_device", "scans", "GD0044072501\r\nGS0100020002;abc\rMD0044072501000\nMS0044072510105\nQT\n");
  writeSeed(root, "scip2_device", "settings", "SS115200\nCR05\nTM0\nTM1;t\nTM2\nRS\nXX\n");
}

void id12Seeds(const fs::path& root) {
  std::string two = *slamr::id12::encodeFrame("0C000621A5") + *slamr::id12::encodeFrame("0c000621a6");
  writeSeed(root, "id12", "two-frames", two);
  std::string bare = *slamr::id12::encodeFrame("4500B8F04D");
  bare.erase(bare.size() - 3, 2);  // no CR LF, as Seeed's compatible reader sends it
  writeSeed(root, "id12", "no-crlf", "noise" + bare);
  std::string bad = *slamr::id12::encodeFrame("0C000621A5");
  bad[11] = bad[11] == '0' ? '1' : '0';
  writeSeed(root, "id12", "bad-checksum", bad + *slamr::id12::encodeFrame("0C000621A5"));
}

void p2osSeeds(const fs::path& root) {
  namespace p2os = slamr::p2os;
  writeSeed(root, "p2os", "handshake",
            asString(p2os::encodeSyncEcho(0)) + asString(p2os::encodeSyncEcho(1)) +
                asString(p2os::encodeSync2Echo({"Pioneer3", "Pioneer", "P3AT-SH"})));
  std::string commands = "WMS2\r";
  commands += asString(p2os::encodeCommand(p2os::command::kOpen));
  commands += asString(p2os::encodeCommand(p2os::command::kEnable, 1));
  commands += asString(p2os::encodeCommand(p2os::command::kVel, -300));
  commands += asString(p2os::encodeCommand(p2os::command::kConfig, std::string_view("hello")));
  commands += asString(p2os::encodeVel2(10, -12));
  writeSeed(root, "p2os", "commands", commands);
  p2os::StandardSip sip;
  sip.moving = true;
  sip.x_raw = 1200;
  sip.y_raw = 32000;
  sip.th_raw = -1024;
  sip.left_vel_mm_s = 250;
  sip.right_vel_mm_s = 260;
  sip.battery_dv = 128;
  sip.flags = 0x21;
  sip.sonars = {{0, 1500}, {7, 300}};
  writeSeed(root, "p2os", "sip", asString(p2os::encodeSip(sip)));
}

slamr::LaserScan seedScan() {
  slamr::LaserScan scan;
  scan.time_s = 12.5;
  scan.sensor_time_s = 3.25;
  scan.angle_min_rad = -2.0;
  scan.angle_increment_rad = 0.0061;
  scan.range_min_m = 0.02f;
  scan.range_max_m = 5.6f;
  scan.ranges_m = {1.0f, 2.5f, 0.0f, 5.6f, 3.0f, 0.5f};
  scan.laser_offset = {0.16, 0.0, 0.0};
  scan.has_odometry = true;
  scan.odometry_pose = {1.0, -2.0, 0.5};
  return scan;
}

std::string withType(slamr::MeasurementType type, const std::vector<std::uint8_t>& blob) {
  return std::string(1, static_cast<char>(type)) + asString(blob);
}

void sessionSeeds(const fs::path& root) {
  using slamr::MeasurementType;
  const slamr::OdometryReading odometry{12.6, {1.1, -2.0, 0.52}, 0.3, 0.1};
  const slamr::TagRead tag{12.7, "0C000621A5", true};
  writeSeed(root, "measurement_blob", "laser", withType(MeasurementType::Laser, slamr::encodeMeasurement(seedScan())));
  writeSeed(root, "measurement_blob", "odometry", withType(MeasurementType::Odometry, slamr::encodeMeasurement(odometry)));
  writeSeed(root, "measurement_blob", "tag", withType(MeasurementType::Tag, slamr::encodeMeasurement(tag)));

  // A small but complete session; shrink it afterwards (docs/hardening.md): sqlite3 FILE
  // "PRAGMA journal_mode=DELETE; PRAGMA page_size=512; VACUUM;".
  const fs::path path = root / "session_file" / "seed-small";
  fs::create_directories(path.parent_path());
  fs::remove(path);
  auto writer = slamr::SessionWriter::create(path.string());
  if (!writer) {
    std::fprintf(stderr, "%s\n", writer.error().message.c_str());
    return;
  }
  (void)(*writer)->append(seedScan());
  (void)(*writer)->append(odometry);
  (void)(*writer)->append(tag);
  (void)(*writer)->setTags({{"0C000621A5", "planta", true, 1.0, 2.0, 3, 12.7}});
  (void)(*writer)->setTrajectory({{12.5, {1.0, -2.0, 0.5}}});
  slamr::GridSnapshot map;
  map.width_cells = 4;
  map.height_cells = 3;
  map.cells.assign(12, slamr::GridSnapshot::kUnknown);
  map.cells[5] = slamr::GridSnapshot::kOccupied;
  (void)(*writer)->setMap(map);
  (void)(*writer)->setOptions({});
  (void)(*writer)->close();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <fuzz/corpus folder>\n", argv[0]);
    return 2;
  }
  const fs::path root = argv[1];
  scip2Seeds(root);
  id12Seeds(root);
  p2osSeeds(root);
  sessionSeeds(root);
  return 0;
}
