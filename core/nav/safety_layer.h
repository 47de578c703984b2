#pragma once
// The laser as the last word: whatever the map and the planner say, the commanded velocity is scaled down so the
// base can stop (the distance it covers before a new command takes effect, v·latency, then v²/2a, plus a margin)
// before anything the latest scan sees on the arc it is about to drive, and stopped when that is too close. Turning on
// the spot is left alone: the body is taken as a circle. The scan must be recent; without one the robot may only turn.
#include "core/nav/velocity_command.h"
#include "core/types/measurements.h"

namespace slamr::nav {

struct SafetyOptions {
  double robot_radius_m = 0.26;
  double lateral_margin_m = 0.05;  // the swept band is this much wider than the body on each side
  double stop_margin_m = 0.10;     // left between the body and the obstacle once stopped
  double decel_mps2 = 0.3;         // the base's deceleration (TransDecel 300 mm/s²)
  double min_speed_mps = 0.03;     // slower than this is a stop
  double max_scan_age_s = 0.5;     // an older scan is no evidence of free space
  // Sensor to command: from the scan being taken until this command moves the base, less the scan's age at the
  // step (measured, added). In-process the command holds one scan period (0.1 s) before the next can brake; the
  // live path adds the serial links and the base's SIP cycle (slamr navigate --ptys sets its own).
  double control_latency_s = 0.1;
  double blind_reverse_mps = 0.1;  // backing off where the laser cannot see (the URG covers ±120°)
};

struct SafetyVerdict {
  VelocityCommand command;
  bool limited = false;  // the speed was reduced
  bool stopped = false;  // translation was refused outright (obstacle, or no recent scan)
  double free_distance_m = 0.0;  // along the arc, before the body touches the nearest hit (large when clear)
};

class SafetyLayer {
 public:
  explicit SafetyLayer(const SafetyOptions& options = {});

  // scan may be null (none received yet); time_s is the data's time, compared with the scan's.
  SafetyVerdict apply(const VelocityCommand& command, const LaserScan* scan, double time_s) const;

  // The distance the base can travel along the arc of (v, w) before touching one of the scan's hits.
  double freeDistance_m(const LaserScan& scan, double linear_mps, double angular_radps) const;

  const SafetyOptions& options() const { return m_options; }

 private:
  double clearanceStraight_m(double x_m, double y_m, double direction) const;
  double clearanceOnArc_m(double x_m, double y_m, double radius_m, double angular_sign) const;
  double clearanceInBand_m(double along_m, double lateral_m) const;
  double allowedSpeed_mps(double free_m, double latency_s) const;
  bool seesBehind(const LaserScan& scan) const;

  SafetyOptions m_options;
};

}  // namespace slamr::nav
