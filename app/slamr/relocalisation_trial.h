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
};

Result<SavedRoom> mapRoomOnce(const sim::World& world, const sim::DriveScript& drive, const SlamOptions& options);

// Poses (world frame) the robot can turn on: clear of everything by its body and a margin, enclosed by walls, on
// a cell the saved map saw as free.
std::vector<Pose2D> randomMappedStarts(const SavedRoom& room, int count, std::uint64_t seed);

struct TrialOutcome {
  Relocalisation result;
  Pose2D truth_map;  // the drive's true start pose in the saved map's frame
  double error_m = 0.0;
  double error_rad = 0.0;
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
