#pragma once
// The drive a relocalisation trial makes from its start: issue 18 asks for a localisation "within 10 s of
// driving", and a submap that only turned on the spot holds one viewpoint's structure. So the robot turns to the
// longest free direction its laser sees, drives straight at a walking pace, stops short of what is ahead and turns
// again; planned once on the world's geometry from the true start (what the first scan sees, without its noise),
// so the same start always makes the same drive. Qt-free.
#include <optional>

#include "core/common/pose2d.h"
#include "core/sim/drive_script.h"
#include "core/sim/world_geometry.h"

namespace slamr::cli {

struct ExploringDriveOptions {
  double duration_s = 13.0;  // longer than the Relocaliser's 10 s
  double speed_mps = 0.3;    // a modest pace: the local tinySLAM keeps up
  double turn_rate_radps = 0.5;
  double view_half_rad = 2.0944;   // the URG's ±120 degrees: a new leg is chosen inside what the laser sees
  double body_clearance_m = 0.45;  // every point of a leg stays this far from every surface (the starts' margin)
  double max_leg_m = 2.5;          // then turn again: a new viewpoint
  double min_leg_m = 0.3;          // a shorter free run is not worth the drive
};

// Velocity steps (turn, straight, turn, ...) filling options.duration_s; a start with nowhere to go turns on the
// spot for the whole time.
sim::DriveScript exploringDrive(const sim::WorldGeometry& geometry, const Pose2D& start_world,
                                const ExploringDriveOptions& options = {});

// An operator who knows the room drives past a tagged object: a start 0.6 m before the tag, 0.35 m out from its
// face, heading along the face with the reader (the right side) towards it; from there the passing drive goes
// straight 1.2 m (the reader crosses the tag) and turns on the spot for the rest of options.duration_s. None when
// the tag is not on an object of the world.
struct TagPass {
  Pose2D start_world;
  sim::DriveScript drive;
};
std::optional<TagPass> tagPassDrive(const sim::World& world, const sim::WorldTag& tag,
                                    const ExploringDriveOptions& options = {});

// How far the robot can drive from `from` along heading_rad keeping body_clearance_m, up to max_leg_m.
double freeRun_m(const sim::WorldGeometry& geometry, const Pose2D& from, double heading_rad,
                 const ExploringDriveOptions& options);

}  // namespace slamr::cli
