#pragma once
// The laser as the last word: whatever the map and the planner say, the commanded velocity is scaled down so the
// base can stop (the distance it covers before a new command takes effect, v·latency, then v²/2a, plus a margin)
// before anything the latest scan sees on the arc it is about to drive, and stopped when that is too close. Turning on
// the spot is left alone: the body is taken as a circle. The scan must be recent; without one the robot may only turn.
// A base still moving faster than the command does not follow the commanded arc: it brakes along the coast path
// (coast_path.h). When that path meets what the scan sees, the commanded turn is held back (the base brakes along
// its present arc, straight, or turning away, whichever keeps the body clear) until the base has slowed enough.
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
  double angular_accel_radps2 = 1.0;  // how fast the base changes its turn rate (BaseLimits)
  // A coast path keeps at least this between the body and every hit; a held turn must gain more than
  // hold_gain_m over the commanded one (else the command stands: nothing the turn rate can do is better).
  double coast_clearance_m = 0.05;
  double hold_gain_m = 0.01;
  // An arc tighter than this turns the body into its inner lateral margin as the base ramps its turn rate up
  // faster than its speed, so an object there alongside the body counts (on a wider arc, or on the outer side,
  // it does not: no arc out of a tight spot would be allowed).
  double tight_arc_radius_m = 1.0;
  double max_hold_turn_radps = 0.75;  // the fastest turn a held turn may take instead (BaseLimits)
};

struct SafetyVerdict {
  VelocityCommand command;
  bool limited = false;  // the speed was reduced
  bool stopped = false;  // translation was refused outright (obstacle, or no recent scan)
  bool turn_held = false;        // the commanded turn was refused while the base still coasts (coast_path.h)
  double free_distance_m = 0.0;  // along the arc, before the body touches the nearest hit (large when clear)
};

class SafetyLayer {
 public:
  explicit SafetyLayer(const SafetyOptions& options = {});

  // scan may be null (none received yet); time_s is the data's time, compared with the scan's. base_velocity is
  // what the base is executing now (a standing base, unless told).
  SafetyVerdict apply(const VelocityCommand& command, const LaserScan* scan, double time_s,
                      const VelocityCommand& base_velocity = {}) const;

  // The distance the base can travel along the arc of (v, w) before touching one of the scan's hits.
  double freeDistance_m(const LaserScan& scan, double linear_mps, double angular_radps) const;

  // The least clearance between the body and the scan's hits along the coast path from base_velocity under
  // command (infinite when nothing is near).
  double coastClearance_m(const LaserScan& scan, const VelocityCommand& base_velocity, const VelocityCommand& command,
                          double latency_s) const;

  const SafetyOptions& options() const { return m_options; }

 private:
  SafetyVerdict judgeCommand(const VelocityCommand& command, const LaserScan* scan, double time_s) const;
  void holdTurnWhileCoasting(SafetyVerdict& verdict, const LaserScan& scan, double time_s,
                             const VelocityCommand& base_velocity) const;
  bool isFresh(const LaserScan* scan, double time_s) const;
  double latency_s(const LaserScan& scan, double time_s) const;
  double clearanceStraight_m(double x_m, double y_m, double direction) const;
  double clearanceOnArc_m(double x_m, double y_m, double radius_m, double angular_sign) const;
  double clearanceOnTightArc_m(double from_centre_m, double radius_m, double swept_rad) const;
  double clearanceInBand_m(double along_m, double lateral_m, bool margin_alongside_counts) const;
  double allowedSpeed_mps(double free_m, double latency_s) const;
  bool seesBehind(const LaserScan& scan) const;

  SafetyOptions m_options;
};

}  // namespace slamr::nav
