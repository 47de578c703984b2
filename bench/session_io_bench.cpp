// How long the workstation's File → Save and File → Open take on a session of a given length: Save copies the
// live file (SessionWriter::saveAs, on the GUI thread), Open reads it back (SessionReader::open, on a loader
// thread). A URG-04LX at 10 Hz (682 beams) plus odometry per scan, and a 2000 × 2000 map. Build and run:
//   cmake --build build --target session_io_bench
//   build/bench/session_io_bench 6000 /tmp        # 6000 scans = 10 minutes; prints medians of 5 runs
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/session/session_reader.h"
#include "core/io/session/session_writer.h"

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace slamr;
  if (argc != 3) {
    std::fprintf(stderr, "usage: session_io_bench SCANS DIR\n");
    return 2;
  }
  const int scans = std::atoi(argv[1]);
  const std::string live = std::string(argv[2]) + "/bench_live.slamr", saved = std::string(argv[2]) + "/bench_saved.slamr";
  std::filesystem::remove(live);
  auto writer = SessionWriter::create(live);
  if (!writer) return 1;
  for (int i = 0; i < scans; ++i) {
    LaserScan scan;
    scan.time_s = i * 0.1;
    scan.angle_min_rad = -2.0944;
    scan.angle_increment_rad = 0.0061359;
    for (int b = 0; b < 682; ++b) scan.ranges_m.push_back(1.0f + 0.001f * static_cast<float>((b * 7 + i) % 1000));
    (void)(*writer)->append(scan);
    (void)(*writer)->append(OdometryReading{i * 0.1, Pose2D{0.01 * i, 0.0, 0.0}, 0.1, 0.0});
  }
  GridSnapshot map;
  map.width_cells = map.height_cells = 2000;
  map.cells.assign(2000u * 2000u, GridSnapshot::kUnknown);
  (void)(*writer)->setMap(map);
  (void)(*writer)->flush();
  std::vector<double> save_ms, open_ms;
  for (int run = 0; run < 5; ++run) {
    auto start = std::chrono::steady_clock::now();
    if (!(*writer)->saveAs(saved)) return 1;
    save_ms.push_back(msSince(start));
    start = std::chrono::steady_clock::now();
    auto data = SessionReader::open(saved);
    open_ms.push_back(msSince(start));
    if (!data || data->measurements.size() != static_cast<std::size_t>(2 * scans)) return 1;
  }
  std::printf("%d scans, %.1f MB: save median %.0f ms, open median %.0f ms\n", scans,
              static_cast<double>(std::filesystem::file_size(saved)) / 1e6, median(save_ms), median(open_ms));
  (void)(*writer)->close();
  std::filesystem::remove(live);
  std::filesystem::remove(saved);
  return 0;
}
