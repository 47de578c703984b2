#pragma once
// Trajectory text files: a "# slamr trajectory v1" header, then one "timestamp x y theta" line per scan
// (%.6f: microseconds and micrometres, enough to match relation timestamps exactly). A file whose header
// names a newer version is refused with its place; files without our header are read as version 0.
#include <string>
#include <string_view>
#include <vector>

#include "core/common/log_sink.h"
#include "core/common/pose2d.h"
#include "core/common/result.h"
#include "core/io/file_sink.h"

namespace slamr {

inline constexpr int kTrajectoryVersion = 1;

struct TimedPose {
  double time_s = 0.0;
  Pose2D pose;
};

// Ours ("timestamp x y theta"), or the TUM RGB-D benchmark's "t x y z qx qy qz qw" that evo and most SLAM
// evaluation tools read (z = 0, the heading as a unit quaternion about z; a "# slamr tum v1" comment line first).
enum class TrajectoryFormat { Slamr, Tum };

inline constexpr int kTumTrajectoryVersion = 1;

std::string formatTrajectory(const std::vector<TimedPose>& trajectory);
std::string formatTrajectoryTum(const std::vector<TimedPose>& trajectory);
Result<void> exportTrajectory(const std::vector<TimedPose>& trajectory, const std::string& path, const FileSinkFactory& sinks,
                              TrajectoryFormat format = TrajectoryFormat::Slamr);
// TUM for a path ending in ".tum", ours otherwise.
TrajectoryFormat trajectoryFormatOfPath(std::string_view path);

struct TrajectoryReadStats {
  std::size_t lines = 0;
  std::size_t poses = 0;
  std::size_t comments = 0;  // '#' and blank lines
  std::size_t malformed = 0;
  int version = 0;           // from the header; 0 when absent
};

// Comments and blank lines are skipped; a malformed line is reported through `log` with source:line and
// skipped. Fails only when lines were there but none of them was a pose.
Result<std::vector<TimedPose>> parseTrajectory(std::string_view text, const std::string& source, const LogSink& log,
                                               TrajectoryReadStats* stats = nullptr);
Result<std::vector<TimedPose>> readTrajectoryFile(const std::string& path, const LogSink& log,
                                                  TrajectoryReadStats* stats = nullptr);

}  // namespace slamr
