#include "core/nav/coast_path.h"

#include <cmath>

#include "core/nav/velocity_ramp.h"

namespace slamr::nav {

std::vector<Pose2D> coastPath(const VelocityCommand& current, const VelocityCommand& command, const CoastModel& model) {
  std::vector<Pose2D> path{{0.0, 0.0, 0.0}};
  const double dt = model.step_s, a = model.decel_mps2, alpha = model.angular_accel_radps2;
  VelocityCommand v = current;
  Pose2D pose;
  // Bounded: the speed reaches zero within |v|/a after the latency; the guard only stops a zero deceleration.
  const int max_steps = static_cast<int>(std::ceil((model.latency_s + 10.0) / dt));
  for (int i = 0; i < max_steps; ++i) {
    const double t = i * dt;
    const double linear_target = t < model.latency_s ? command.linear_mps : 0.0;
    v.linear_mps = rampTowards(v.linear_mps, linear_target, a, a, dt);
    v.angular_radps = rampTowards(v.angular_radps, command.angular_radps, alpha, alpha, dt);
    const double heading = pose.heading_rad + 0.5 * v.angular_radps * dt;  // midpoint rule
    pose = {pose.x_m + v.linear_mps * dt * std::cos(heading), pose.y_m + v.linear_mps * dt * std::sin(heading),
            pose.heading_rad + v.angular_radps * dt};
    path.push_back(pose);
    if (v.linear_mps == 0.0) break;
  }
  return path;
}

}  // namespace slamr::nav
