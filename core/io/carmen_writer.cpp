#include "core/io/carmen_writer.h"

#include <algorithm>
#include <numbers>

#include "core/io/carmen_lines.h"
#include "core/io/carmen_version.h"
#include "core/io/text_parse.h"

namespace slamr {
namespace {

// Exact: a live run written as a log must map to the same trajectory, bit for bit (text_parse.h).
std::string num(double value, int decimals = 6) { return formatExact(value, decimals); }

std::string poseFields(const Pose2D& p) { return num(p.x_m) + " " + num(p.y_m) + " " + num(p.heading_rad); }

std::string tail(double time_s, const std::string& host, double logger_time_s) {
  return num(time_s) + " " + host + " " + num(logger_time_s) + "\n";
}

// CARMEN has no NaN. A NaN/inf range is a bad value, not an echo-free beam, so it is written as 0 (an
// invalid reading that clears nothing), never as range_max (which a reader would take for free space).
std::string rangeFields(const LaserScan& scan) {
  std::string out;
  out.reserve(scan.ranges_m.size() * 7);
  for (const float r : scan.ranges_m) {
    out += formatExact(std::isfinite(r) ? r : 0.0f, 3);
    out += ' ';
  }
  return out;
}

// CARMEN's first triple is the laser's pose in the odometry frame.
Pose2D laserPose(const LaserScan& scan) { return scan.odometry_pose * scan.laser_offset; }

bool isToken(const std::string& s) {
  return !s.empty() && std::none_of(s.begin(), s.end(), [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  });
}

}  // namespace

std::string formatOdomLine(const OdometryReading& odom, const std::string& host, double logger_time_s) {
  return "ODOM " + poseFields(odom.pose) + " " + num(odom.linear_velocity_mps) + " " + num(odom.angular_velocity_radps) +
         " 0.000000 " + tail(odom.time_s, host, logger_time_s);
}

std::string formatFlaserLine(const LaserScan& scan, const std::string& host, double logger_time_s) {
  return "FLASER " + std::to_string(scan.ranges_m.size()) + " " + rangeFields(scan) + poseFields(laserPose(scan)) + " " +
         poseFields(scan.odometry_pose) + " " + tail(scan.time_s, host, logger_time_s);
}

std::string formatRobotLaserLine(const LaserScan& scan, const std::string& host, double logger_time_s) {
  const std::size_t n = scan.ranges_m.size();
  // One beam spans nothing, but readers refuse a zero field of view: give it one resolution step.
  const double fov_rad = n > 1 ? scan.angle_increment_rad * static_cast<double>(n - 1) : scan.angle_increment_rad;
  return "ROBOTLASER1 0 " + num(scan.angle_min_rad) + " " + num(fov_rad) + " " + num(scan.angle_increment_rad) + " " +
         num(scan.range_max_m) + " 0.010000 0 " + std::to_string(n) + " " + rangeFields(scan) + "0 " +
         poseFields(laserPose(scan)) + " " + poseFields(scan.odometry_pose) +
         " 0.000000 0.000000 0.000000 0.000000 0.000000 " + tail(scan.time_s, host, logger_time_s);
}

std::string formatRfidLine(const TagRead& read, const std::string& host, double logger_time_s) {
  return "RFID " + read.tag_id + (read.reread ? " 1 " : " 0 ") + tail(read.time_s, host, logger_time_s);
}

bool flaserKeepsAngles(const LaserScan& scan) {
  const std::size_t n = scan.ranges_m.size();
  return n > 0 && std::abs(scan.angle_min_rad + std::numbers::pi / 2.0) < 1e-9 &&
         std::abs(scan.angle_increment_rad - carmenGuessAngleIncrement_rad(n)) < 1e-9;
}

CarmenWriter::CarmenWriter(FileSink& sink, CarmenWriteOptions options) : m_sink(sink), m_options(std::move(options)) {}

Result<void> CarmenWriter::writeHeader(const std::map<std::string, std::string>& params) {
  if (!isToken(m_options.hostname)) return makeError(m_sink.path() + ": hostname '" + m_options.hostname + "' must be one word");
  std::string header = std::string("# ") + kCarmenVersionTag + " " + std::to_string(kCarmenFormatVersion) + "\n" +
                       "# CARMEN Logfile written by SLAM-R Workstation\n"
                       "# file format is one message per line\n"
                       "# message_name [message contents] ipc_timestamp ipc_hostname logger_timestamp\n"
                       "# message formats defined: PARAM ODOM FLASER ROBOTLASER1 RFID\n"
                       "# PARAM param_name param_value\n"
                       "# ODOM x y theta tv rv accel\n"
                       "# FLASER num_readings [range_readings] x y theta odom_x odom_y odom_theta\n"
                       "# ROBOTLASER1 laser_type start_angle field_of_view angular_resolution maximum_range accuracy "
                       "remission_mode num_readings [range_readings] num_remissions [remissions] laser_x laser_y "
                       "laser_theta robot_x robot_y robot_theta tv rv forward_safety_dist side_safety_dist turn_axis\n"
                       "# RFID tag_id reread(0/1)   (SLAM-R extension; CARMEN tools skip it)\n";
  for (const auto& [name, value] : params) {
    if (!isToken(name) || !isToken(value))
      return makeError(m_sink.path() + ": PARAM '" + name + "' = '" + value + "' must be two single words");
    header += "PARAM " + name + " " + value + " 0.000000 " + m_options.hostname + " 0.000000\n";
  }
  return m_sink.write(header);
}

double CarmenWriter::loggerTime(double time_s) {
  if (std::isnan(m_options.logger_origin_s)) m_options.logger_origin_s = time_s;
  return time_s - m_options.logger_origin_s;
}

Result<void> CarmenWriter::write(const Measurement& measurement) {
  const double time_s = measurementTime_s(measurement);
  if (!std::isfinite(time_s)) return makeError(m_sink.path() + ": message " + std::to_string(m_messages + 1) + " has no finite time");
  const double logger_s = loggerTime(time_s);
  const std::string& host = m_options.hostname;
  std::string line;
  if (const auto* odom = std::get_if<OdometryReading>(&measurement)) {
    line = formatOdomLine(*odom, host, logger_s);
  } else if (const auto* scan = std::get_if<LaserScan>(&measurement)) {
    if (scan->ranges_m.empty()) return makeError(m_sink.path() + ": a scan without readings cannot be written");
    const bool flaser = m_options.scan_line == CarmenScanLine::Flaser ||
                        (m_options.scan_line == CarmenScanLine::Auto && flaserKeepsAngles(*scan));
    line = flaser ? formatFlaserLine(*scan, host, logger_s) : formatRobotLaserLine(*scan, host, logger_s);
  } else if (const auto* read = std::get_if<TagRead>(&measurement)) {
    if (!isToken(read->tag_id)) return makeError(m_sink.path() + ": tag id '" + read->tag_id + "' must be one word");
    line = formatRfidLine(*read, host, logger_s);
  }
  ++m_messages;
  return m_sink.write(line);
}

Result<void> writeCarmenLog(FileSink& sink, const std::vector<Measurement>& measurements,
                            const std::map<std::string, std::string>& params, CarmenWriteOptions options) {
  CarmenWriter writer(sink, std::move(options));
  if (auto header = writer.writeHeader(params); !header) return header;
  for (const auto& m : measurements)
    if (auto written = writer.write(m); !written) return written;
  return writer.close();
}

}  // namespace slamr
