#pragma once
// Checks a world and its drive script by driving it in the simulator (noise-free sensors, the true pose):
// the robot's footprint never comes closer than a margin to a wall or object, every tag comes within the
// ID-12's read range (with a margin) and is read, every scan has hits, and the drive ends where it started.
#include <string>
#include <vector>

#include "core/common/pose2d.h"
#include "core/sim/drive_script.h"
#include "core/sim/world.h"

namespace slamr::sim {

struct ValidationOptions {
  double clearance_margin_m = 0.03;  // between the robot's body circle and any surface
  double read_margin_m = 0.02;       // the reader must pass this much inside its read range
  double min_hit_fraction = 0.25;    // of a scan's rays that return
  double end_tolerance_m = 0.05;     // the drive ends this close to where it started
  double max_time_s = 1500.0;
};

struct TagCheck {
  std::string tag_id;
  std::string label;
  double closest_m = 0.0;  // the reader's closest approach to the tag
  bool read = false;       // the simulated ID-12 reported it
};

struct ValidationReport {
  bool finished = false;          // the script ran to its end within max_time_s
  double min_clearance_m = 0.0;   // body circle to the nearest surface, over the whole drive
  Pose2D closest_pose;            // where that was
  bool stalled = false;           // the robot ran into something
  std::vector<TagCheck> tags;
  std::size_t scans = 0;
  double min_hit_fraction = 0.0;  // over all scans
  double end_gap_m = 0.0;         // true end vs start
  double read_range_m = 0.0;
  ValidationOptions options;

  bool collisionFree() const;
  bool tagsReadable() const;
  bool scansHit() const;
  bool closed() const;
  bool ok() const { return finished && collisionFree() && tagsReadable() && scansHit() && closed(); }
  std::string summary() const;  // one line per check: "collision-free: yes (closest 0.071 m)"
};

ValidationReport validateWorld(const World& world, const DriveScript& drive, const ValidationOptions& options = {});

}  // namespace slamr::sim
