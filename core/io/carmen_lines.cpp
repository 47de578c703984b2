#include "core/io/carmen_lines.h"

#include <cmath>
#include <numbers>

#include "core/io/text_parse.h"

namespace slamr {
namespace {

constexpr double kPi = std::numbers::pi;

// Reads consecutive numeric fields; remembers the first bad one so a parser can check once at the end.
class FieldCursor {
 public:
  explicit FieldCursor(Fields fields, std::size_t start) : m_fields(fields), m_pos(start) {}

  double number() {
    if (m_pos >= m_fields.size()) return fail("missing field");
    const auto value = parseFiniteDouble(m_fields[m_pos]);
    if (!value) return fail("field " + std::to_string(m_pos + 1) + " '" + clip(m_fields[m_pos]) + "' is not a finite number");
    ++m_pos;
    return *value;
  }
  long long integer() {
    if (m_pos >= m_fields.size()) return static_cast<long long>(fail("missing field"));
    const auto value = parseInteger(m_fields[m_pos]);
    if (!value) return static_cast<long long>(fail("field " + std::to_string(m_pos + 1) + " '" + clip(m_fields[m_pos]) + "' is not an integer"));
    ++m_pos;
    return *value;
  }
  Pose2D pose() {
    Pose2D p;
    p.x_m = number();
    p.y_m = number();
    p.heading_rad = number();
    return p;
  }
  void skip(std::size_t n) { m_pos += n; }
  void reject(std::string why) {
    if (m_error.empty()) m_error = std::move(why);
  }
  std::size_t position() const { return m_pos; }
  bool ok() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }

 private:
  double fail(std::string why) {
    if (m_error.empty()) m_error = std::move(why);
    ++m_pos;
    return 0.0;
  }
  static std::string clip(std::string_view s) {
    return std::string(s.substr(0, 24)) + (s.size() > 24 ? "..." : "");
  }
  Fields m_fields;
  std::size_t m_pos;
  std::string m_error;
};

std::string countError(std::string_view type, std::size_t expected, std::size_t got) {
  return std::string(type) + " needs " + std::to_string(expected) + " fields, the line has " + std::to_string(got);
}

// n comes from the file: check it against the line's real length before trusting it with an allocation.
Result<std::size_t> beamCount(FieldCursor& cursor, std::string_view type, std::size_t max_beams) {
  const long long n = cursor.integer();
  if (!cursor.ok()) return makeError(std::string(type) + ": " + cursor.error());
  if (n <= 0) return makeError(std::string(type) + ": beam count " + std::to_string(n) + " is not positive");
  if (static_cast<unsigned long long>(n) > max_beams)
    return makeError(std::string(type) + ": beam count " + std::to_string(n) + " exceeds the limit " + std::to_string(max_beams));
  return static_cast<std::size_t>(n);
}

// Ranges are stored as float: a value that is finite as a double but not as a float is corruption too.
std::vector<float> readRanges(FieldCursor& cursor, std::size_t n) {
  constexpr double kMaxRange_m = 1e6;
  std::vector<float> ranges(n);
  for (auto& r : ranges) {
    const double value = cursor.number();
    if (std::abs(value) > kMaxRange_m) cursor.reject("range " + formatFixed(value, 1) + " m is not a distance");
    r = static_cast<float>(value);
  }
  return ranges;
}

}  // namespace

double carmenGuessFov_rad(std::size_t beams) {
  switch (beams) {
    case 181: return kPi;
    case 180: return kPi / 180.0 * 179.0;  // the 181st beam was dropped
    case 361: return kPi;
    case 360: return kPi / 180.0 * 179.5;
    case 401: return kPi / 180.0 * 100.0;
    case 400: return kPi / 180.0 * 99.75;
    default: return kPi;
  }
}

double carmenGuessAngleIncrement_rad(std::size_t beams) {
  if (beams == 181 || beams == 180) return kPi / 180.0;
  if (beams == 361 || beams == 360) return kPi / 360.0;
  if (beams == 401 || beams == 400) return kPi / 720.0;
  return beams > 1 ? carmenGuessFov_rad(beams) / static_cast<double>(beams - 1) : 0.0;
}

// FLASER n r_1..r_n x y theta odom_x odom_y odom_theta ipc_timestamp host logger_timestamp
Result<CarmenLaserLine> parseFlaserFields(Fields fields, std::size_t max_beams) {
  FieldCursor cursor(fields, 1);
  auto n = beamCount(cursor, "FLASER", max_beams);
  if (!n) return std::unexpected(n.error());
  if (fields.size() != *n + 11) return makeError(countError("FLASER", *n + 11, fields.size()));
  CarmenLaserLine line;
  line.ranges_m = readRanges(cursor, *n);
  line.laser_pose = cursor.pose();
  line.robot_pose = cursor.pose();
  line.ipc_time_s = cursor.number();
  cursor.skip(1);  // host
  line.logger_time_s = cursor.number();
  if (!cursor.ok()) return makeError("FLASER: " + cursor.error());
  line.start_angle_rad = -kPi / 2.0;
  line.angle_increment_rad = carmenGuessAngleIncrement_rad(*n);
  line.max_range_m = kCarmenFlaserMaxRange_m;
  return line;
}

// ROBOTLASER1 type start fov res max_range accuracy remission_mode n r.. n_rem rem.. laser(3) robot(3)
//   tv rv forward_safety side_safety turn_axis ipc_timestamp host logger_timestamp
Result<CarmenLaserLine> parseRobotLaserFields(Fields fields, std::size_t max_beams) {
  FieldCursor cursor(fields, 1);
  CarmenLaserLine line;
  cursor.integer();  // laser type
  line.start_angle_rad = cursor.number();
  const double fov_rad = cursor.number();
  line.angle_increment_rad = cursor.number();
  line.max_range_m = cursor.number();
  cursor.number();   // accuracy
  cursor.integer();  // remission mode
  if (!cursor.ok()) return makeError("ROBOTLASER1: " + cursor.error());
  if (std::abs(line.start_angle_rad) > 2.0 * kPi || fov_rad <= 0.0 || fov_rad > 2.0 * kPi + 1e-6 ||
      line.angle_increment_rad <= 0.0 || line.angle_increment_rad > 2.0 * kPi + 1e-6 || line.max_range_m <= 0.0)
    return makeError("ROBOTLASER1: implausible laser configuration (start, fov, resolution or max range)");
  auto n = beamCount(cursor, "ROBOTLASER1", max_beams);
  if (!n) return std::unexpected(n.error());
  if (fields.size() < *n + 24) return makeError(countError("ROBOTLASER1", *n + 24, fields.size()));
  // The bearings come from the resolution, so it must fit the beams into one turn whatever the fov says (and
  // even one beam may not claim more than a turn between beams: the writer would print that as its fov, F11).
  if (*n > 1 && line.angle_increment_rad * static_cast<double>(*n - 1) > 2.0 * kPi + 1e-6)
    return makeError("ROBOTLASER1: " + std::to_string(*n) + " beams at a resolution of " +
                     std::to_string(line.angle_increment_rad) + " rad span more than a full turn");
  line.ranges_m = readRanges(cursor, *n);
  const long long remissions = cursor.integer();
  if (!cursor.ok()) return makeError("ROBOTLASER1: " + cursor.error());
  if (remissions < 0 || fields.size() != *n + static_cast<std::size_t>(remissions) + 24)
    return makeError("ROBOTLASER1: " + std::to_string(remissions) + " remissions do not fit the line's " +
                     std::to_string(fields.size()) + " fields");
  for (long long i = 0; i < remissions; ++i) cursor.number();
  line.laser_pose = cursor.pose();
  line.robot_pose = cursor.pose();
  for (int i = 0; i < 5; ++i) cursor.number();  // tv rv forward_safety side_safety turn_axis
  line.ipc_time_s = cursor.number();
  cursor.skip(1);
  line.logger_time_s = cursor.number();
  if (!cursor.ok()) return makeError("ROBOTLASER1: " + cursor.error());
  return line;
}

// ODOM x y theta tv rv accel ipc_timestamp host logger_timestamp
Result<OdometryReading> parseOdomFields(Fields fields) {
  if (fields.size() != 10) return makeError(countError("ODOM", 10, fields.size()));
  FieldCursor cursor(fields, 1);
  OdometryReading odom;
  odom.pose = cursor.pose();
  odom.linear_velocity_mps = cursor.number();
  odom.angular_velocity_radps = cursor.number();
  cursor.number();  // acceleration
  odom.time_s = cursor.number();
  cursor.skip(1);
  cursor.number();
  if (!cursor.ok()) return makeError("ODOM: " + cursor.error());
  odom.pose.heading_rad = normalizeAngle(odom.pose.heading_rad);
  return odom;
}

// RFID tag_id reread ipc_timestamp host logger_timestamp (our own line type, see docs/carmen_format.md)
Result<TagRead> parseRfidFields(Fields fields) {
  if (fields.size() != 6) return makeError(countError("RFID", 6, fields.size()));
  TagRead read;
  read.tag_id = std::string(fields[1]);
  FieldCursor cursor(fields, 2);
  const long long reread = cursor.integer();
  read.time_s = cursor.number();
  cursor.skip(1);
  cursor.number();
  if (!cursor.ok()) return makeError("RFID: " + cursor.error());
  if (reread != 0 && reread != 1) return makeError("RFID: reread flag must be 0 or 1, not " + std::to_string(reread));
  read.reread = reread == 1;
  return read;
}

Result<std::pair<std::string, std::string>> parseParamFields(Fields fields) {
  if (fields.size() < 3) return makeError(countError("PARAM", 3, fields.size()));
  return std::pair<std::string, std::string>(std::string(fields[1]), std::string(fields[2]));
}

}  // namespace slamr
