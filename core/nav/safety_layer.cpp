#include "core/nav/safety_layer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/nav/coast_path.h"

namespace slamr::nav {
namespace {

constexpr double kFar_m = std::numeric_limits<double>::infinity();
constexpr double kStraightRadius_m = 100.0;  // arcs wider than this are driven as straight lines

// Calls on_hit(x_m, y_m) with each hit of the scan in the base frame (the laser's mount applied): what every
// clearance here is measured against.
template <typename OnHit>
void forEachHitInBaseFrame(const LaserScan& scan, OnHit&& on_hit) {
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (!scan.isHit(i)) continue;
    double x = 0.0, y = 0.0;
    const double r = scan.ranges_m[i], b = scan.bearing_rad(i);
    scan.laser_offset.transformPoint(r * std::cos(b), r * std::sin(b), x, y);
    on_hit(x, y);
  }
}

}  // namespace

SafetyLayer::SafetyLayer(const SafetyOptions& options) : m_options(options) {}

SafetyVerdict SafetyLayer::apply(const VelocityCommand& command, const LaserScan* scan, double time_s,
                                 const VelocityCommand& base_velocity) const {
  SafetyVerdict verdict = judgeCommand(command, scan, time_s);
  // A base no faster than the command follows the commanded arc, which is judged already.
  const bool coasting =
      base_velocity.linear_mps >= m_options.min_speed_mps && verdict.command.linear_mps < base_velocity.linear_mps;
  if (coasting && isFresh(scan, time_s)) holdTurnWhileCoasting(verdict, *scan, time_s, base_velocity);
  return verdict;
}

bool SafetyLayer::isFresh(const LaserScan* scan, double time_s) const {
  return scan && std::abs(time_s - scan->time_s) <= m_options.max_scan_age_s && !scan->ranges_m.empty();
}

double SafetyLayer::latency_s(const LaserScan& scan, double time_s) const {
  return m_options.control_latency_s + std::max(0.0, time_s - scan.time_s);
}

SafetyVerdict SafetyLayer::judgeCommand(const VelocityCommand& command, const LaserScan* scan, double time_s) const {
  SafetyVerdict verdict{command, false, false, false, kFar_m};
  if (command.linear_mps == 0.0) return verdict;
  if (!isFresh(scan, time_s)) {
    verdict.command.linear_mps = 0.0;
    verdict.stopped = verdict.limited = true;
    verdict.free_distance_m = 0.0;
    return verdict;
  }
  verdict.free_distance_m = freeDistance_m(*scan, command.linear_mps, command.angular_radps);
  double allowed = allowedSpeed_mps(verdict.free_distance_m, latency_s(*scan, time_s));
  if (command.linear_mps < 0.0 && !seesBehind(*scan)) allowed = std::min(allowed, m_options.blind_reverse_mps);
  if (std::abs(command.linear_mps) <= allowed) return verdict;
  verdict.limited = true;
  if (allowed < m_options.min_speed_mps) {
    verdict.command.linear_mps = 0.0;  // turning on the spot stays allowed
    verdict.stopped = true;
    return verdict;
  }
  // Same arc, slower: the angular rate scales with the linear one.
  const double scale = allowed / std::abs(command.linear_mps);
  verdict.command = {command.linear_mps * scale, command.angular_radps * scale};
  return verdict;
}

// The base brakes along the coast path whatever is commanded; only the turn rate is free. When the commanded turn
// brings the body nearer a hit than it is now and closer than coast_clearance_m, another turn rate is taken: the
// first of the present one, straight, full left, full right that keeps coast_clearance_m, else the clearest, if it
// is clearer by hold_gain_m. Braking straight into a wall stays as it is: no turn rate does better. (office_loop
// explore: a new path began with a turn on the spot at 0.39 m/s while the base was already turning right 0.5 rad/s
// towards a wall 0.2 m off; it coasted 0.13 m on along a tightening right-hand arc and touched the wall.)
void SafetyLayer::holdTurnWhileCoasting(SafetyVerdict& verdict, const LaserScan& scan, double time_s,
                                        const VelocityCommand& base_velocity) const {
  const double latency = latency_s(scan, time_s);
  const double now_m = coastClearance_m(scan, {}, {}, latency);  // the body where it stands
  const double wanted_m = coastClearance_m(scan, base_velocity, verdict.command, latency);
  if (wanted_m >= std::min(m_options.coast_clearance_m, now_m - m_options.hold_gain_m)) return;
  const double full_radps = m_options.max_hold_turn_radps;
  double best_m = wanted_m, best_radps = verdict.command.angular_radps;
  for (const double turn_radps : {base_velocity.angular_radps, 0.0, full_radps, -full_radps}) {
    const double clear_m = coastClearance_m(scan, base_velocity, {verdict.command.linear_mps, turn_radps}, latency);
    if (clear_m > best_m) best_m = clear_m, best_radps = turn_radps;
    if (clear_m >= m_options.coast_clearance_m) break;
  }
  if (best_m <= wanted_m + m_options.hold_gain_m) return;
  const bool stopped = verdict.stopped;
  verdict = judgeCommand({verdict.command.linear_mps, best_radps}, &scan, time_s);
  verdict.turn_held = verdict.limited = true;
  verdict.stopped = verdict.stopped || stopped;
}

double SafetyLayer::coastClearance_m(const LaserScan& scan, const VelocityCommand& base_velocity,
                                     const VelocityCommand& command, double latency_s) const {
  const CoastModel model{latency_s, m_options.decel_mps2, m_options.angular_accel_radps2};
  const std::vector<Pose2D> path = coastPath(base_velocity, command, model);
  double reach_m = 0.0;  // no pose of the path is farther from the start than the path is long
  for (std::size_t i = 1; i < path.size(); ++i)
    reach_m += std::hypot(path[i].x_m - path[i - 1].x_m, path[i].y_m - path[i - 1].y_m);
  const double near_m = reach_m + m_options.robot_radius_m + m_options.coast_clearance_m;
  double least_m = kFar_m;
  forEachHitInBaseFrame(scan, [&](double x, double y) {
    if (std::hypot(x, y) > near_m) return;
    for (const Pose2D& pose : path)
      least_m = std::min(least_m, std::hypot(x - pose.x_m, y - pose.y_m) - m_options.robot_radius_m);
  });
  return least_m;
}

// The fastest speed from which the base still stops with the margin left, having gone on for the latency first:
// v·t + v²/2a + margin = free, solved for v.
double SafetyLayer::allowedSpeed_mps(double free_m, double latency_s) const {
  const double a = m_options.decel_mps2, room_m = std::max(0.0, free_m - m_options.stop_margin_m);
  if (!std::isfinite(room_m)) return kFar_m;
  const double at = a * latency_s;
  return std::sqrt(at * at + 2.0 * a * room_m) - at;
}

double SafetyLayer::freeDistance_m(const LaserScan& scan, double linear_mps, double angular_radps) const {
  const double direction = linear_mps >= 0.0 ? 1.0 : -1.0;
  const bool straight = std::abs(angular_radps) < 1e-9 || std::abs(linear_mps / angular_radps) > kStraightRadius_m;
  const double radius_m = straight ? 0.0 : linear_mps / angular_radps;  // signed: > 0 turns left of the motion
  double free_m = kFar_m;
  forEachHitInBaseFrame(scan, [&](double x, double y) {
    const double d = straight ? clearanceStraight_m(x, y, direction)
                              : clearanceOnArc_m(x, y, radius_m, angular_radps >= 0.0 ? 1.0 : -1.0);
    free_m = std::min(free_m, d);
  });
  return free_m;
}

// The body's leading edge meets a point at lateral offset y when the centre is sqrt(r² - y²) short of it.
double contactSetback_m(double radius_m, double lateral_m) {
  return std::abs(lateral_m) < radius_m ? std::sqrt(radius_m * radius_m - lateral_m * lateral_m) : 0.0;
}

// A point `along_m` ahead on the track, `lateral_m` off it, already known to lie in the swept band. One inside the
// body's width is met after along − setback. One in the lateral margin (just outside the width) is never met on
// this arc: ahead of the body's front it counts, grazing, at its own distance (the arc may tighten); alongside
// the body it does not, since the body passes it with the clearance it has now. Counting those stopped a robot
// that the mapping lap had left 6 cm beside an object: every arc out grazed it, and nothing moved. The exception,
// margin_alongside_counts, is the inner side of a tight arc: the base's turn rate ramps up faster than its speed,
// so the path starts tighter than the arc and the body swings into that margin (gen_mixed_2's explore touched a
// cabinet 9 cm to its right on a tight right arc out).
double SafetyLayer::clearanceInBand_m(double along_m, double lateral_m, bool margin_alongside_counts) const {
  const double radius_m = m_options.robot_radius_m;
  if (std::abs(lateral_m) < radius_m) return std::max(0.0, along_m - contactSetback_m(radius_m, lateral_m));
  return along_m >= radius_m || margin_alongside_counts ? along_m : kFar_m;
}

// A point in the robot frame against the band the body sweeps driving straight (forwards or back).
double SafetyLayer::clearanceStraight_m(double x_m, double y_m, double direction) const {
  const double half_width = m_options.robot_radius_m + m_options.lateral_margin_m;
  const double ahead = direction * x_m;
  if (ahead <= 0.0 || std::abs(y_m) >= half_width) return kFar_m;
  return clearanceInBand_m(ahead, y_m, false);
}

// The centre drives a circle of radius |radius_m| round (0, radius_m); every point of the body turns about it at
// the same rate, so a hit inside the swept annulus is met after the angle between the robot and the hit.
double SafetyLayer::clearanceOnArc_m(double x_m, double y_m, double radius_m, double angular_sign) const {
  const double half_width = m_options.robot_radius_m + m_options.lateral_margin_m;
  const double cy = radius_m;
  const double from_centre = std::hypot(x_m, y_m - cy);
  const double off_track = from_centre - std::abs(radius_m);
  if (std::abs(off_track) >= half_width) return kFar_m;
  const double robot_angle = std::atan2(-cy, 0.0);
  const double point_angle = std::atan2(y_m - cy, x_m);
  double swept = angular_sign * (point_angle - robot_angle);
  swept = std::fmod(swept + 4.0 * std::numbers::pi, 2.0 * std::numbers::pi);
  if (std::abs(radius_m) < m_options.robot_radius_m + m_options.lateral_margin_m)
    return clearanceOnTightArc_m(from_centre, std::abs(radius_m), swept);
  if (swept > std::numbers::pi) return kFar_m;  // behind on the circle: the robot moves away from it
  const bool inner_of_a_tight_arc = off_track < 0.0 && std::abs(radius_m) < m_options.tight_arc_radius_m;
  return clearanceInBand_m(std::abs(radius_m) * swept, off_track, inner_of_a_tight_arc);
}

// An arc tighter than the body is wide (a pivot about a point inside or just outside the body): the band
// approximation (contact a setback short of the point's own angle, nothing behind) no longer holds, since the
// body's far side swings round the centre. Exact instead, for the body itself: the centre runs a circle of
// radius_m, a point from_centre_m from the turn centre is touched when the angle between the two (seen from the
// turn centre) falls to the contact angle, after travelling radius_m × (swept − contact). Not grown by the lateral
// margin: that also stopped pivots out of tight places, and gen_mixed_7's explore, sent another way by them, crept
// into a cabinet alongside (the margin's alongside exemption, clearanceInBand_m).
double SafetyLayer::clearanceOnTightArc_m(double from_centre_m, double radius_m, double swept_rad) const {
  const double body_m = m_options.robot_radius_m;
  if (from_centre_m >= radius_m + body_m) return kFar_m;  // outside what the body sweeps
  if (from_centre_m <= body_m - radius_m) return 0.0;     // the body covers it at every angle: already there
  const double c =
      (from_centre_m * from_centre_m + radius_m * radius_m - body_m * body_m) / (2.0 * from_centre_m * radius_m);
  const double contact_rad = std::acos(std::clamp(c, -1.0, 1.0));
  if (swept_rad <= contact_rad || swept_rad >= 2.0 * std::numbers::pi - contact_rad) return 0.0;
  return radius_m * (swept_rad - contact_rad);
}

// Whether the scan covers the rear (a full-circle laser): otherwise backing off is blind.
bool SafetyLayer::seesBehind(const LaserScan& scan) const {
  const double first = scan.angle_min_rad, last = scan.bearing_rad(scan.ranges_m.size() - 1);
  return std::abs(last - first) >= 2.0 * std::numbers::pi - 0.1;
}

}  // namespace slamr::nav
