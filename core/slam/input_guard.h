#pragma once
// Checks what reaches the estimator from outside (logs, devices, the worker) before it can touch the pose
// or the map: a NaN must never reach the grid. Each kind of bad value is counted and reported through a
// LogSink on its 1st, 10th, 100th, ... occurrence, so a broken source is visible without flooding the log.
#include <cstdint>
#include <string>

#include "core/common/log_sink.h"
#include "core/types/bad_input_stats.h"
#include "core/types/measurements.h"

namespace slamr {

class InputGuard {
 public:
  void setLogSink(LogSink sink) { m_log = std::move(sink); }
  const BadInputStats& stats() const { return m_stats; }

  // False (counted) when the reading cannot be used at all.
  bool acceptOdometry(const OdometryReading& odometry);
  // False (counted) when the scan cannot be used at all; NaN/inf readings and a clock running backwards
  // are counted but the scan is kept (its bad beams are ignored; time is only a label for the estimator).
  bool acceptScan(const LaserScan& scan);
  void noteEmptyScan(double time_s);
  void noteOdometryJump(double jump_m, double limit_m, double time_s);

 private:
  void report(std::uint64_t& counter, const std::string& what);

  LogSink m_log;
  BadInputStats m_stats;
  bool m_have_scan_time = false;
  double m_last_scan_time_s = 0.0;
};

}  // namespace slamr
