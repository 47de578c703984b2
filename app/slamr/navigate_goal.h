#pragma once
// What `slamr navigate --to` asks for, checked against the world before anything runs: a tag of the world (by its
// label or its ID), a point (world frame, metres), or explore. Also the mapping lap a goal starts after, and the
// time a goal may take before it fails with "timeout".
#include <optional>
#include <string>

#include "app/slamr/tag_outputs.h"
#include "core/common/result.h"
#include "core/nav/navigator.h"
#include "core/sim/drive_script.h"
#include "core/sim/world.h"
#include "core/types/grid_snapshot.h"

namespace slamr::cli {

struct GoalSpec {
  enum class Kind { Tag, Point, Explore };
  Kind kind = Kind::Explore;
  std::string tag_id;  // Tag
  std::string label;   // Tag: its label (the ID when it has none)
  double x_m = 0.0;    // Point: world frame
  double y_m = 0.0;
};

// "explore", "X,Y" or a tag's label or ID; an unknown tag is an error listing the world's tags.
Result<GoalSpec> parseGoal(const std::string& to, const sim::World& world, const std::string& world_name);

// The mapping lap before the goal. drive_arg: a drive (shipped name or file), "none", or empty for the default:
// none for explore (it maps as it goes); otherwise the world's own drive when there is one (a shipped world's
// namesake, or NAME.drive beside NAME.world), so the tags are read and the map is there, as after an operator's lap.
std::optional<std::string> lapDrive(const std::string& drive_arg, const std::string& world_arg, const GoalSpec& goal);

// The navigator's goal in the map frame; world_from_map: where the map frame lies in the world (the robot's true
// pose when the map began, the world's start in-process); landmark: the tag's, when it has been read.
nav::NavGoal navGoal(const GoalSpec& goal, const Pose2D& world_from_map,
                     const std::optional<std::pair<double, double>>& landmark_xy_m);

// Simulated seconds a goal may take: 60 s plus 10 s per metre of the world's diagonal for a tag or a point,
// 120 s plus 5 s per square metre of reachable floor for explore.
double defaultTimeout_s(const GoalSpec& goal, double world_diagonal_m, double reachable_floor_m2);

// Everything a run needs, loaded and checked before it starts (shared by the in-process and the pty runs).
struct NavigateSetup {
  sim::World world;
  GoalSpec goal;
  std::optional<std::string> lap_name;
  std::optional<sim::DriveScript> lap;
  GridSnapshot true_grid;  // the world rasterised (core/sim/true_grid.h)
  double timeout_s = 0.0;
  TagNames names;  // the world's tag labels
};

// timeout_s: none for the default. Errors name the world, the tag or the drive.
Result<NavigateSetup> prepareNavigate(const std::string& world_arg, const std::string& to, const std::string& drive_arg,
                                      std::optional<double> timeout_s);

}  // namespace slamr::cli
