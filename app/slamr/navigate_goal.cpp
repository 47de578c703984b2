#include "app/slamr/navigate_goal.h"

#include <charconv>
#include <cmath>
#include <filesystem>

#include "app/slamr/closure_input.h"
#include "core/nav/truth_measures.h"
#include "core/sim/true_grid.h"
#include "core/sim/world_catalog.h"

namespace slamr::cli {

namespace {

std::optional<double> number(const std::string& s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end || s.empty()) return std::nullopt;
  return v;
}

std::optional<GoalSpec> parsePoint(const std::string& to) {
  const auto comma = to.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const auto x = number(to.substr(0, comma)), y = number(to.substr(comma + 1));
  if (!x || !y) return std::nullopt;
  GoalSpec goal;
  goal.kind = GoalSpec::Kind::Point;
  goal.x_m = *x;
  goal.y_m = *y;
  return goal;
}

std::string tagList(const sim::World& world) {
  std::string out;
  for (const sim::WorldTag& t : world.tags) out += (out.empty() ? "" : ", ") + (t.label.empty() ? t.id : t.label);
  return out.empty() ? "none" : out;
}

bool looksLikePath(const std::string& s) {
  return s.find('/') != std::string::npos || s.find('.') != std::string::npos;
}

}  // namespace

Result<GoalSpec> parseGoal(const std::string& to, const sim::World& world, const std::string& world_name) {
  if (to == "explore") return GoalSpec{};
  if (auto point = parsePoint(to)) return *point;
  for (const sim::WorldTag& t : world.tags)
    if (t.label == to || t.id == to) {
      GoalSpec goal;
      goal.kind = GoalSpec::Kind::Tag;
      goal.tag_id = t.id;
      goal.label = t.label.empty() ? t.id : t.label;
      return goal;
    }
  return makeError("--to: no tag '" + to + "' in world " + world_name + " (its tags: " + tagList(world) +
                   "; or give X,Y or explore)");
}

std::optional<std::string> lapDrive(const std::string& drive_arg, const std::string& world_arg, const GoalSpec& goal) {
  if (drive_arg == "none") return std::nullopt;
  if (!drive_arg.empty()) return drive_arg;
  if (goal.kind == GoalSpec::Kind::Explore) return std::nullopt;
  if (!looksLikePath(world_arg)) {
    if (sim::loadDriveByName(world_arg)) return world_arg;
    return std::nullopt;
  }
  std::filesystem::path beside(world_arg);
  beside.replace_extension(".drive");
  std::error_code ec;
  if (std::filesystem::is_regular_file(beside, ec)) return beside.string();
  return std::nullopt;
}

nav::NavGoal navGoal(const GoalSpec& goal, const Pose2D& world_from_map,
                     const std::optional<std::pair<double, double>>& landmark_xy_m) {
  switch (goal.kind) {
    case GoalSpec::Kind::Tag: return nav::NavGoal::tag(goal.label, landmark_xy_m);
    case GoalSpec::Kind::Point: {
      const Pose2D in_map = world_from_map.inverse() * Pose2D{goal.x_m, goal.y_m, 0.0};
      return nav::NavGoal::point(in_map.x_m, in_map.y_m);
    }
    case GoalSpec::Kind::Explore: break;
  }
  return nav::NavGoal::explore();
}

double defaultTimeout_s(const GoalSpec& goal, double world_diagonal_m, double reachable_floor_m2) {
  if (goal.kind == GoalSpec::Kind::Explore) return 120.0 + 5.0 * reachable_floor_m2;
  return 60.0 + 10.0 * world_diagonal_m;
}

Result<NavigateSetup> prepareNavigate(const std::string& world_arg, const std::string& to, const std::string& drive_arg,
                                      std::optional<double> timeout_s) {
  NavigateSetup s;
  auto world = loadWorld(world_arg);
  if (!world) return makeError("--world " + world_arg + ": " + world.error().message);
  s.world = std::move(*world);
  auto goal = parseGoal(to, s.world, world_arg);
  if (!goal) return std::unexpected(goal.error());
  s.goal = *goal;
  s.lap_name = lapDrive(drive_arg, world_arg, s.goal);
  if (s.lap_name) {
    auto lap = loadDrive(*s.lap_name);
    if (!lap) return makeError("--drive " + *s.lap_name + ": " + lap.error().message);
    s.lap = std::move(*lap);
  }
  for (const sim::WorldTag& tag : s.world.tags)
    if (!tag.label.empty()) s.names[tag.id] = tag.label;
  s.true_grid = sim::trueOccupancyGrid(s.world);
  if (timeout_s) {
    s.timeout_s = *timeout_s;
    return s;
  }
  const GridSnapshot& g = s.true_grid;
  const double diagonal_m = std::hypot(g.width_cells, g.height_cells) * g.resolution_m;
  const nav::Coverage floor = nav::reachableCoverage(g, s.world.start.x_m, s.world.start.y_m, g, Pose2D{});
  s.timeout_s = defaultTimeout_s(s.goal, diagonal_m, floor.reachable_cells * g.resolution_m * g.resolution_m);
  return s;
}

}  // namespace slamr::cli
