#include "app/slamr/relocalisation_drive.h"

#include <algorithm>
#include <cmath>

namespace slamr::cli {

namespace {

constexpr double kRunStep_m = 0.05;
constexpr int kDirections = 36;  // every 10 degrees

sim::DriveStep velocityStep(double v_mps, double w_radps, double duration_s) {
  sim::DriveStep step;
  step.kind = sim::DriveStepKind::Velocity;
  step.a = v_mps;
  step.b = w_radps;
  step.c = duration_s;
  return step;
}

struct Leg {
  double turn_rad = 0.0;
  double run_m = 0.0;
};

// The longest free run inside the laser's view; on a tie the smaller turn, so the choice is stable.
Leg bestLeg(const sim::WorldGeometry& geometry, const Pose2D& pose, const ExploringDriveOptions& options) {
  Leg best;
  for (int k = 0; k < kDirections; ++k) {
    const double turn = normalizeAngle(2.0 * 3.141592653589793 * k / kDirections);
    if (std::abs(turn) > options.view_half_rad) continue;
    const double run = freeRun_m(geometry, pose, pose.heading_rad + turn, options);
    if (run > best.run_m + 1e-9 || (std::abs(run - best.run_m) <= 1e-9 && std::abs(turn) < std::abs(best.turn_rad)))
      best = {turn, run};
  }
  return best;
}

}  // namespace

double freeRun_m(const sim::WorldGeometry& geometry, const Pose2D& from, double heading_rad,
                 const ExploringDriveOptions& options) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  double run = 0.0;
  while (run + kRunStep_m <= options.max_leg_m) {
    const double next = run + kRunStep_m;
    if (geometry.clearance_m({from.x_m + c * next, from.y_m + s * next}) < options.body_clearance_m) break;
    run = next;
  }
  return run;
}

sim::DriveScript exploringDrive(const sim::WorldGeometry& geometry, const Pose2D& start_world,
                                const ExploringDriveOptions& options) {
  sim::DriveScript script;
  script.name = "relocalisation drive";
  Pose2D pose = start_world;
  double left_s = options.duration_s;
  while (left_s > 1e-6) {
    const Leg leg = bestLeg(geometry, pose, options);
    if (leg.run_m < options.min_leg_m) break;
    const double turn_s = std::min(left_s, std::abs(leg.turn_rad) / options.turn_rate_radps);
    if (turn_s > 0.0)
      script.steps.push_back(velocityStep(0.0, std::copysign(options.turn_rate_radps, leg.turn_rad), turn_s));
    left_s -= turn_s;
    const double run_s = std::min(left_s, leg.run_m / options.speed_mps);
    if (run_s > 0.0) script.steps.push_back(velocityStep(options.speed_mps, 0.0, run_s));
    left_s -= run_s;
    pose.heading_rad = normalizeAngle(pose.heading_rad + leg.turn_rad);
    pose.x_m += std::cos(pose.heading_rad) * run_s * options.speed_mps;
    pose.y_m += std::sin(pose.heading_rad) * run_s * options.speed_mps;
  }
  if (left_s > 1e-6) script.steps.push_back(velocityStep(0.0, options.turn_rate_radps, left_s));
  return script;
}

std::optional<TagPass> tagPassDrive(const sim::World& world, const sim::WorldTag& tag,
                                    const ExploringDriveOptions& options) {
  constexpr double kOut_m = 0.35, kBefore_m = 0.6, kPass_m = 1.2;
  const sim::WorldObject* object = sim::findObject(world, tag.object);
  const std::optional<sim::Vec2> at = sim::tagPosition(world, tag);
  if (!object || !at) return std::nullopt;
  const sim::Vec2 offset = sim::tagOffset(*object, tag);
  const double norm = std::hypot(offset.x_m, offset.y_m);
  if (norm <= 0.0) return std::nullopt;
  const double nx = offset.x_m / norm, ny = offset.y_m / norm;          // out of the face
  const double heading = std::atan2(ny, nx) - 0.5 * 3.141592653589793;  // the right side faces the tag
  TagPass pass;
  pass.start_world = {at->x_m + kOut_m * nx - kBefore_m * std::cos(heading),
                      at->y_m + kOut_m * ny - kBefore_m * std::sin(heading), heading};
  pass.drive.name = "relocalisation drive past a tag";
  const double pass_s = std::min(options.duration_s, kPass_m / options.speed_mps);
  pass.drive.steps.push_back(velocityStep(options.speed_mps, 0.0, pass_s));
  if (options.duration_s > pass_s)
    pass.drive.steps.push_back(velocityStep(0.0, options.turn_rate_radps, options.duration_s - pass_s));
  return pass;
}

}  // namespace slamr::cli
