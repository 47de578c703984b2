#pragma once
// One relocalisation trial in the simulator, scored on the truth, shared by the tests and bench/relocalisation.sh:
// a world mapped once (the saved session), a start drawn inside the saved map's free area, a short drive from it
// (relocalisation_drive.h: turn to the longest free way, drive, stop short, turn again), the Relocaliser fed the
// drive's measurements, and the result compared with where the robot really was. Qt-free.
#include <cstdint>
#include <vector>

#include "core/common/result.h"
#include "core/sim/drive_script.h"
#include "core/sim/world.h"
#include "core/slam/relocaliser.h"

namespace slamr::cli {

// A localisation is wrong when its start pose is further than this from the truth (issue 18's benchmark rule).
constexpr double kWrongBeyond_m = 0.3;
constexpr double kWrongBeyond_rad = 10.0 * 3.141592653589793 / 180.0;

struct SavedRoom {
  sim::World world;
  GridSnapshot map;  // in the first session's frame: the world moved by its start's inverse
  std::vector<Landmark> tags;
  SlamOptions options;
  // The mapping run's scans, where each truly was (world frame) and where the saved session put it (map frame):
  // the saved map's own local error, which a right localisation shares.
  std::vector<Pose2D> path_world;
  std::vector<Pose2D> path_map;
};

Result<SavedRoom> mapRoomOnce(const sim::World& world, const sim::DriveScript& drive, const SlamOptions& options);

// Poses (world frame) the robot can turn on: clear of everything by its body and a margin, enclosed by walls, on
// a cell the saved map saw as free.
std::vector<Pose2D> randomMappedStarts(const SavedRoom& room, int count, std::uint64_t seed);

// Where the saved map has the place start_world: the start seen from the mapping run's nearest true pose, put on
// that pose as the saved session estimated it. The map is off the world by its own drift (0.2-0.3 m in places of
// the larger generated worlds); a right localisation lands where the map has the place, not where the world has it.
Pose2D placeInSavedMap(const SavedRoom& room, const Pose2D& start_world);

struct TrialOutcome {
  Relocalisation result;
  Pose2D truth_map;  // where the saved map has the drive's true start (placeInSavedMap): what is scored
  Pose2D rigid_map;  // the true start in the saved map's frame by the first session's start alone
  double error_m = 0.0;
  double error_rad = 0.0;
  double rigid_error_m = 0.0;  // against rigid_map: the map's own drift included
  bool accepted() const { return result.state == RelocaliserState::kLocalised; }
  bool wrong() const { return accepted() && (error_m > kWrongBeyond_m || error_rad > kWrongBeyond_rad); }
};

// From start_world along the exploring drive (relocalisation_drive.h).
TrialOutcome relocaliseFrom(const SavedRoom& room, const Pose2D& start_world, std::uint64_t seed,
                            const RelocaliserOptions& options = {});
// From start_world along a given drive (e.g. tagPassDrive's).
TrialOutcome relocaliseAlong(const SavedRoom& room, const Pose2D& start_world, const sim::DriveScript& drive,
                             double drive_s, std::uint64_t seed, const RelocaliserOptions& options = {});

}  // namespace slamr::cli
