#pragma once
// Writes measurements as a CARMEN text log that CARMEN tools (and our reader) understand; tag reads go
// into RFID lines that other tools skip as an unknown message. See docs/carmen_format.md.
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "core/common/result.h"
#include "core/io/file_sink.h"
#include "core/types/measurements.h"

namespace slamr {

enum class CarmenScanLine {
  Auto,        // FLASER when the scan's angles are what CARMEN guesses for its beam count, else ROBOTLASER1
  Flaser,      // always FLASER (angles are lost if they differ from the guess)
  RobotLaser,  // always ROBOTLASER1 (keeps start angle, resolution and max range)
};

struct CarmenWriteOptions {
  std::string hostname = "slamr";
  CarmenScanLine scan_line = CarmenScanLine::Auto;
  // logger_timestamp = time - origin. NaN: the time of the first message written, as CARMEN's logger does.
  double logger_origin_s = std::numeric_limits<double>::quiet_NaN();
};

// Single lines, with their '\n'.
std::string formatOdomLine(const OdometryReading& odom, const std::string& host, double logger_time_s);
std::string formatFlaserLine(const LaserScan& scan, const std::string& host, double logger_time_s);
std::string formatRobotLaserLine(const LaserScan& scan, const std::string& host, double logger_time_s);
std::string formatRfidLine(const TagRead& read, const std::string& host, double logger_time_s);
// True when FLASER (which has no angles) describes the scan exactly.
bool flaserKeepsAngles(const LaserScan& scan);

class CarmenWriter {
 public:
  explicit CarmenWriter(FileSink& sink, CarmenWriteOptions options = {});

  // Version line, format comments and one PARAM line per entry. Call once, before any message.
  Result<void> writeHeader(const std::map<std::string, std::string>& params = {});
  Result<void> write(const Measurement& measurement);
  Result<void> close() { return m_sink.close(); }
  std::size_t messagesWritten() const { return m_messages; }

 private:
  double loggerTime(double time_s);

  FileSink& m_sink;
  CarmenWriteOptions m_options;
  std::size_t m_messages = 0;
};

// Header + every measurement + close.
Result<void> writeCarmenLog(FileSink& sink, const std::vector<Measurement>& measurements,
                            const std::map<std::string, std::string>& params = {}, CarmenWriteOptions options = {});

}  // namespace slamr
