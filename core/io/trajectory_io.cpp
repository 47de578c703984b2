#include "core/io/trajectory_io.h"

#include <cmath>

#include "core/io/file_read.h"
#include "core/io/text_parse.h"

namespace slamr {
namespace {

constexpr std::size_t kMaxTrajectoryBytes = std::size_t{1} << 30;
constexpr std::string_view kHeader = "# slamr trajectory v";

// Our header names the format version. A newer one may mean something else by the same four numbers, so
// it is refused rather than guessed at; files without our header (other tools, Kuemmerle's) are version 0.
Result<void> noteHeader(std::string_view line, const std::string& source, std::size_t number,
                        TrajectoryReadStats& stats) {
  if (!line.starts_with(kHeader)) return {};
  const auto rest = splitFields(line.substr(kHeader.size()));
  const auto version = rest.empty() ? std::nullopt : parseInteger(rest.front());
  if (!version) return {};
  stats.version = static_cast<int>(*version);
  if (*version > kTrajectoryVersion)
    return makeError(placeOf(source, number) + ": trajectory format v" + std::to_string(*version) +
                     " is newer than this program reads (v" + std::to_string(kTrajectoryVersion) + "); not read");
  return {};
}

}  // namespace

std::string formatTrajectory(const std::vector<TimedPose>& trajectory) {
  std::string out = std::string(kHeader) + std::to_string(kTrajectoryVersion) + "\n# timestamp x y theta (s, m, m, rad)\n";
  out.reserve(out.size() + trajectory.size() * 48);
  for (const auto& p : trajectory)
    out += formatFixed(p.time_s, 6) + " " + formatFixed(p.pose.x_m, 6) + " " + formatFixed(p.pose.y_m, 6) + " " +
           formatFixed(p.pose.heading_rad, 6) + "\n";
  return out;
}

std::string formatTrajectoryTum(const std::vector<TimedPose>& trajectory) {
  std::string out = "# slamr tum v" + std::to_string(kTumTrajectoryVersion) + "\n# timestamp tx ty tz qx qy qz qw\n";
  out.reserve(out.size() + trajectory.size() * 96);
  for (const auto& p : trajectory) {
    // A rotation by theta about z is the quaternion (0, 0, sin(theta/2), cos(theta/2)).
    const double half_rad = 0.5 * p.pose.heading_rad;
    out += formatFixed(p.time_s, 6) + " " + formatFixed(p.pose.x_m, 6) + " " + formatFixed(p.pose.y_m, 6) +
           " 0.000000 0.000000 0.000000 " + formatFixed(std::sin(half_rad), 9) + " " + formatFixed(std::cos(half_rad), 9) +
           "\n";
  }
  return out;
}

Result<void> exportTrajectory(const std::vector<TimedPose>& trajectory, const std::string& path, const FileSinkFactory& sinks,
                              TrajectoryFormat format) {
  return writeWholeFile(sinks, path,
                        format == TrajectoryFormat::Tum ? formatTrajectoryTum(trajectory) : formatTrajectory(trajectory));
}

TrajectoryFormat trajectoryFormatOfPath(std::string_view path) {
  return path.ends_with(".tum") ? TrajectoryFormat::Tum : TrajectoryFormat::Slamr;
}

Result<std::vector<TimedPose>> parseTrajectory(std::string_view text, const std::string& source, const LogSink& log,
                                               TrajectoryReadStats* stats_out) {
  TrajectoryReadStats stats;
  std::vector<TimedPose> poses;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++stats.lines;
    const auto fields = splitFields(line);
    if (fields.empty() || fields[0].front() == '#') {
      ++stats.comments;
      if (auto header = noteHeader(line, source, stats.lines, stats); !header) return std::unexpected(header.error());
      continue;
    }
    std::optional<double> v[4];
    bool ok = fields.size() == 4;
    for (std::size_t i = 0; ok && i < 4; ++i) ok = (v[i] = parseFiniteDouble(fields[i])).has_value();
    if (!ok) {
      ++stats.malformed;
      logTo(log, LogLevel::Warning, placeOf(source, stats.lines) + ": malformed trajectory line skipped (need 4 numbers: "
                                        "timestamp x y theta)");
      continue;
    }
    poses.push_back({*v[0], Pose2D{*v[1], *v[2], normalizeAngle(*v[3])}});
  }
  stats.poses = poses.size();
  if (stats_out) *stats_out = stats;
  if (poses.empty() && stats.malformed > 0)
    return makeError(source + ": no valid trajectory line (" + std::to_string(stats.malformed) + " malformed)");
  return poses;
}

Result<std::vector<TimedPose>> readTrajectoryFile(const std::string& path, const LogSink& log, TrajectoryReadStats* stats) {
  auto text = readFileBytes(path, kMaxTrajectoryBytes);
  if (!text) return std::unexpected(text.error());
  return parseTrajectory(*text, path, log, stats);
}

}  // namespace slamr
