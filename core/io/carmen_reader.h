#pragma once
// Streaming reader for CARMEN text logs (.clf/.log): FLASER, ROBOTLASER1, ODOM, PARAM and our RFID line.
// Bad lines are reported through the LogSink with file:line, counted and skipped; a file that is not a
// CARMEN log at all is refused at open(). See docs/carmen_format.md.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/common/log_sink.h"
#include "core/common/result.h"
#include "core/io/carmen_version.h"
#include "core/io/laser_offset_tracker.h"
#include "core/io/line_reader.h"
#include "core/types/measurements.h"

namespace slamr {

struct CarmenReadOptions {
  // > 0: every scan's no-return threshold (range_max_m) is this, whatever the log says.
  double range_max_override_m = 0.0;
  // The threshold never exceeds this. SICK error codes sit at 81.83 / 81.91 m while ROBOTLASER1 states 81.9 m.
  double range_max_cap_m = 80.0;
  float range_min_m = 0.0f;
  bool include_odometry = true;   // ODOM lines become OdometryReading
  bool include_tag_reads = true;  // RFID lines become TagRead
  std::size_t sniff_lines = 200;          // open() fails if none of these (non-comment) lines is a CARMEN line
  std::size_t max_beams = 20000;          // a larger n is treated as corruption, not allocated
  std::size_t max_line_bytes = 1u << 20;  // longer lines are skipped as malformed
  std::size_t max_line_warnings = 20;     // malformed lines reported one by one; after that only counted
  OffsetTolerance offset_tolerance;
};

struct CarmenReadStats {
  std::size_t lines = 0;
  std::size_t flaser = 0;
  std::size_t robotlaser = 0;
  std::size_t odometry = 0;
  std::size_t tag_reads = 0;
  std::size_t params = 0;
  std::size_t comments = 0;   // '#' lines
  std::size_t blank = 0;
  std::size_t skipped_known = 0;    // RLASER, TRUEPOS, SYNC, NMEA...: valid CARMEN we do not use
  std::size_t skipped_unknown = 0;  // a message name we do not know
  std::map<std::string, std::size_t> skipped_by_type;
  std::size_t malformed = 0;
  std::size_t first_malformed_line = 0;
  std::size_t backwards_timestamps = 0;  // a message older than the previous one of its kind (file order kept)
  double max_backwards_s = 0.0;
  std::size_t first_backwards_line = 0;
  std::uint64_t no_return_readings = 0;  // readings at or above range_max_m
  std::uint64_t readings = 0;
  std::size_t laser_offset_mismatches = 0;  // lines whose poses disagree with the offset used
  int slamr_format_version = 0;  // from a '# SLAMR-CARMEN <n>' header line; 0 for other writers' logs

  std::size_t scans() const { return flaser + robotlaser; }
};

class CarmenReader {
 public:
  static Result<CarmenReader> open(const std::string& path, const CarmenReadOptions& options, LogSink log);

  // The next measurement in file order, or nullopt at the end (then a summary warning may be logged once).
  std::optional<Measurement> next();

  const CarmenReadStats& stats() const { return m_stats; }
  double progressFraction() const;
  const std::map<std::string, std::string>& params() const { return m_params; }
  const std::string& path() const { return m_path; }

 private:
  CarmenReader(std::string path, const CarmenReadOptions& options, LogSink log, LineReader lines);

  std::optional<Measurement> parseLine(const TextLine& line);
  std::optional<Measurement> laserLine(const TextLine& line, const std::vector<std::string_view>& fields, bool robotlaser);
  void handleParam(const std::vector<std::string_view>& fields);
  void noteVersion(const std::vector<std::string_view>& fields, std::size_t line_number);
  void checkOrder(double time_s, double& last_time_s, std::size_t line_number);
  // Counts and reports the line; returns nullopt so parsers can `return malformed(...)`.
  std::nullopt_t malformed(std::size_t line_number, const std::string& why);
  void skipped(std::string_view type, bool known, std::size_t line_number);
  void finish();

  std::string m_path;
  CarmenReadOptions m_options;
  LogSink m_log;
  LineReader m_lines;
  CarmenReadStats m_stats;
  std::map<std::string, std::string> m_params;
  LaserOffsetTracker m_flaser_offset;
  LaserOffsetTracker m_robotlaser_offset;
  double m_last_laser_s = -1e300;
  double m_last_odom_s = -1e300;
  double m_last_tag_s = -1e300;
  bool m_finished = false;
};

struct CarmenLog {
  std::vector<Measurement> measurements;  // file order
  std::map<std::string, std::string> params;
  CarmenReadStats stats;
};

// Reads the whole log. Fails if the file is not a CARMEN log or holds no laser scan.
Result<CarmenLog> readCarmenLog(const std::string& path, const CarmenReadOptions& options, LogSink log);

// A one-line human summary of the stats ("13631 scans, 26915 odometry, 0 malformed ...").
std::string describeCarmenStats(const CarmenReadStats& stats);

}  // namespace slamr
