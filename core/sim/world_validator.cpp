#include "core/sim/world_validator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/sim/sim_world_runner.h"

namespace slamr::sim {
namespace {

// Sensors without noise or dropouts and the reader without misses: the check is about the world's geometry.
SimRunnerOptions checkingOptions() {
  SimRunnerOptions o;
  o.laser.sigma_near_m = 0.0;
  o.laser.sigma_far_fraction = 0.0;
  o.laser.dropout_probability = 0.0;
  o.rfid.miss_probability = 0.0;
  o.rfid.pass_miss_probability = 0.0;
  o.laser_enabled = false;  // scans are cast here, stopping once a scan has proved enough hits
  return o;
}

// The fraction of the URG's rays that return from pose, or (once that is certain) at least `enough`. Rays go
// in a strided order so that an early stop has still looked all round; ray casting is what validation costs.
double hitFraction(const WorldGeometry& g, const UrgOptions& urg, const Pose2D& robot, double enough) {
  const Pose2D laser = robot * urg.mount;
  const int n = static_cast<int>(urgStepCount(urg));
  const double max_m = urg.max_range_mm / 1000.0, min_m = urg.min_range_mm / 1000.0;
  constexpr int kStride = 7;
  int hits = 0;
  for (int phase = 0; phase < kStride; ++phase) {
    for (int k = phase; k < n; k += kStride) {
      const RayHit hit = g.castRay({laser.x_m, laser.y_m},
                                   laser.heading_rad + urgStepAngle_rad(urg, urg.first_step + k), max_m);
      hits += hit.hit && hit.range_m >= min_m;
      if (hits >= enough * n) return enough;
    }
  }
  return static_cast<double>(hits) / n;
}

class DriveCheck {
 public:
  DriveCheck(const World& world, const DriveScript& drive, const ValidationOptions& options)
      : m_runner(world, checkingOptions()) {
    m_runner.setAutopilot(std::make_unique<DriveFollower>(drive));
    m_report.options = options;
    m_report.read_range_m = m_runner.options().rfid.read_range_m;
    m_report.min_clearance_m = std::numeric_limits<double>::infinity();
    m_report.min_hit_fraction = 1.0;
    for (const PlacedTag& tag : m_runner.geometry().tags())
      m_report.tags.push_back({tag.id, tag.label, std::numeric_limits<double>::infinity(), false});
  }

  ValidationReport run() {
    const Pose2D start = m_runner.robot().truePose();
    const double dt = m_runner.options().physics_dt_s;
    const double scan_period = m_runner.options().scan_period_s;
    double next_scan_s = scan_period;
    while (m_runner.time_s() < m_report.options.max_time_s && !m_runner.autopilotFinished()) {
      for (const SimOutput& out : m_runner.advance(dt)) record(out);
      checkPose();
      if (m_runner.time_s() + 1e-9 >= next_scan_s) {
        next_scan_s += scan_period;
        checkScan();
      }
    }
    m_report.finished = m_runner.autopilotFinished();
    const Pose2D end = m_runner.robot().truePose();
    m_report.end_gap_m = std::hypot(end.x_m - start.x_m, end.y_m - start.y_m);
    return m_report;
  }

 private:
  void record(const SimOutput& out) {
    if (const auto* tag = std::get_if<SimTagOutput>(&out))
      for (TagCheck& t : m_report.tags) t.read |= t.tag_id == tag->read.tag_id;
  }

  void checkScan() {
    ++m_report.scans;
    const double f = hitFraction(m_runner.geometry(), m_runner.options().laser, m_runner.robot().truePose(),
                                 m_report.options.min_hit_fraction);
    m_report.min_hit_fraction = std::min(m_report.min_hit_fraction, f);
  }

  void checkPose() {
    const DiffDriveRobot& robot = m_runner.robot();
    const Pose2D pose = robot.truePose();
    const double clearance = m_runner.geometry().clearance_m({pose.x_m, pose.y_m}) - robot.options().body_radius_m;
    if (clearance < m_report.min_clearance_m) {
      m_report.min_clearance_m = clearance;
      m_report.closest_pose = pose;
    }
    m_report.stalled |= robot.stalled();
    Vec2 reader;
    const Pose2D& mount = m_runner.options().rfid.mount;
    pose.transformPoint(mount.x_m, mount.y_m, reader.x_m, reader.y_m);
    const auto& placed = m_runner.geometry().tags();
    for (std::size_t i = 0; i < placed.size(); ++i) {
      const double d = std::hypot(placed[i].position.x_m - reader.x_m, placed[i].position.y_m - reader.y_m);
      m_report.tags[i].closest_m = std::min(m_report.tags[i].closest_m, d);
    }
  }

  SimWorldRunner m_runner;
  ValidationReport m_report;
};

const char* yesNo(bool b) { return b ? "yes" : "NO"; }

}  // namespace

bool ValidationReport::collisionFree() const { return !stalled && min_clearance_m >= options.clearance_margin_m; }

bool ValidationReport::tagsReadable() const {
  return std::all_of(tags.begin(), tags.end(), [&](const TagCheck& t) {
    return t.read && t.closest_m <= read_range_m - options.read_margin_m;
  });
}

bool ValidationReport::scansHit() const { return scans > 0 && min_hit_fraction >= options.min_hit_fraction; }

bool ValidationReport::closed() const { return finished && end_gap_m <= options.end_tolerance_m; }

std::string ValidationReport::summary() const {
  char buf[256];
  std::string out;
  std::snprintf(buf, sizeof buf, "drive finishes: %s\n", yesNo(finished));
  out += buf;
  std::snprintf(buf, sizeof buf, "collision-free: %s (closest %.3f m beyond the body at %.2f %.2f; margin %.3f m)\n",
                yesNo(collisionFree()), min_clearance_m, closest_pose.x_m, closest_pose.y_m, options.clearance_margin_m);
  out += buf;
  double worst = 0.0;
  for (const TagCheck& t : tags) worst = std::max(worst, t.closest_m);
  std::snprintf(buf, sizeof buf, "tags readable: %s (%zu tags, farthest pass %.3f m, range %.3f m)\n",
                yesNo(tagsReadable()), tags.size(), worst, read_range_m);
  out += buf;
  for (const TagCheck& t : tags) {
    if (t.read && t.closest_m <= read_range_m - options.read_margin_m) continue;
    std::snprintf(buf, sizeof buf, "  tag %s (%s): closest %.3f m, %s\n", t.tag_id.c_str(), t.label.c_str(),
                  t.closest_m, t.read ? "read" : "never read");
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "every scan has hits: %s (%zu scans, each with at least %.0f %% of its rays returning)\n", yesNo(scansHit()),
                scans, 100.0 * min_hit_fraction);
  out += buf;
  std::snprintf(buf, sizeof buf, "ends where it started: %s (%.3f m)\n", yesNo(closed()), end_gap_m);
  out += buf;
  return out;
}

ValidationReport validateWorld(const World& world, const DriveScript& drive, const ValidationOptions& options) {
  return DriveCheck(world, drive, options).run();
}

}  // namespace slamr::sim
