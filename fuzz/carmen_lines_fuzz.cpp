// CARMEN log lines (core/io/carmen_lines.h): each input line is split into fields and handed to the parser
// its message name selects. Invariants: beam counts stay under max_beams, and what parses formats back (with
// the writer's line formatters) into a line that parses again and formats to the same text.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string>

#include "core/io/carmen_lines.h"
#include "core/io/carmen_types.h"
#include "core/io/carmen_writer.h"
#include "core/io/text_parse.h"
#include "fuzz/fuzz_support.h"

namespace {

constexpr std::size_t kMaxBeams = 4096;

std::string chomp(std::string line) {
  if (!line.empty() && line.back() == '\n') line.pop_back();
  return line;
}

slamr::LaserScan toScan(const slamr::CarmenLaserLine& laser) {
  slamr::LaserScan scan;
  scan.time_s = laser.ipc_time_s;
  scan.angle_min_rad = laser.start_angle_rad;
  scan.angle_increment_rad = laser.angle_increment_rad;
  scan.range_max_m = static_cast<float>(std::min(laser.max_range_m, 80.0));
  scan.ranges_m = laser.ranges_m;
  scan.has_odometry = true;
  scan.odometry_pose = laser.robot_pose;
  return scan;
}

// The writer prints 6 decimals, so a resolution or maximum range that rounds to zero cannot survive, and a
// span just under 2 pi may round above it. The reader refuses beams spanning more than 2 pi (finding F2, fixed)
// and the writer gives a one-beam scan a non-zero fov (finding F3, fixed).
bool writable(const slamr::CarmenLaserLine& laser) {
  if (laser.ranges_m.empty()) return false;
  const double span_rad = laser.angle_increment_rad * static_cast<double>(laser.ranges_m.size() - 1);
  return laser.angle_increment_rad >= 1e-4 && laser.max_range_m >= 1e-3 && span_rad <= 2.0 * std::numbers::pi - 1e-3;
}

void checkLaser(const slamr::CarmenLaserLine& laser) {
  SLAMR_FUZZ_CHECK(laser.ranges_m.size() <= kMaxBeams);
  for (const float r : laser.ranges_m) SLAMR_FUZZ_CHECK(std::isfinite(r));
  if (!writable(laser)) return;
  const std::string text = chomp(slamr::formatRobotLaserLine(toScan(laser), "fuzz", 0.0));
  const auto fields = slamr::splitFields(text);
  const auto again = slamr::parseRobotLaserFields(fields, kMaxBeams);
  SLAMR_FUZZ_CHECK(again.has_value());
  SLAMR_FUZZ_CHECK(again->ranges_m.size() == laser.ranges_m.size());
  // The first pass rounds the resolution to 6 decimals (and the fov is derived from it), so the text is
  // stable from the second pass on.
  const std::string second = chomp(slamr::formatRobotLaserLine(toScan(*again), "fuzz", 0.0));
  const auto third = slamr::parseRobotLaserFields(slamr::splitFields(second), kMaxBeams);
  SLAMR_FUZZ_CHECK(third.has_value());
  SLAMR_FUZZ_CHECK(chomp(slamr::formatRobotLaserLine(toScan(*third), "fuzz", 0.0)) == second);
}

void parseLine(std::string_view line) {
  const auto fields = slamr::splitFields(line);
  if (fields.empty()) return;
  switch (slamr::classifyCarmenType(fields[0])) {
    case slamr::CarmenLineKind::Flaser:
      if (auto laser = slamr::parseFlaserFields(fields, kMaxBeams)) checkLaser(*laser);
      break;
    case slamr::CarmenLineKind::RobotLaser:
      if (auto laser = slamr::parseRobotLaserFields(fields, kMaxBeams)) {
        const double span_rad = laser->angle_increment_rad * static_cast<double>(laser->ranges_m.size() - 1);
        SLAMR_FUZZ_CHECK(laser->ranges_m.empty() || span_rad <= 2.0 * std::numbers::pi + 1e-6);
        checkLaser(*laser);
      }
      break;
    case slamr::CarmenLineKind::Odom:
      if (auto odom = slamr::parseOdomFields(fields)) {
        const std::string text = chomp(slamr::formatOdomLine(*odom, "fuzz", 0.0));
        const auto again = slamr::parseOdomFields(slamr::splitFields(text));
        SLAMR_FUZZ_CHECK(again.has_value());
        SLAMR_FUZZ_CHECK(chomp(slamr::formatOdomLine(*again, "fuzz", 0.0)) == text);
      }
      break;
    case slamr::CarmenLineKind::Rfid:
      if (auto read = slamr::parseRfidFields(fields)) {
        SLAMR_FUZZ_CHECK(!read->tag_id.empty());
        const std::string text = chomp(slamr::formatRfidLine(*read, "fuzz", 0.0));
        const auto again = slamr::parseRfidFields(slamr::splitFields(text));
        SLAMR_FUZZ_CHECK(again.has_value() && again->tag_id == read->tag_id && again->reread == read->reread);
        SLAMR_FUZZ_CHECK(chomp(slamr::formatRfidLine(*again, "fuzz", 0.0)) == text);
      }
      break;
    case slamr::CarmenLineKind::Param:
      (void)slamr::parseParamFields(fields);
      break;
    default:
      // Every parser must refuse a line of another kind without crashing, too.
      (void)slamr::parseFlaserFields(fields, kMaxBeams);
      (void)slamr::parseRobotLaserFields(fields, kMaxBeams);
      (void)slamr::parseOdomFields(fields);
      (void)slamr::parseRfidFields(fields);
      (void)slamr::parseParamFields(fields);
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text = slamr::fuzz::asText(data, size);
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    parseLine(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return 0;
}
