#include "core/slam/loop_closure.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace slamr {

namespace {

std::vector<int> candidateKeyframes(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current,
                                    const LoopClosureOptions& options) {
  const Keyframe& now = keyframes[static_cast<std::size_t>(current)];
  const Pose2D& here = graph.node(now.node);
  std::vector<std::pair<double, int>> near;
  for (int k = 0; k < current; ++k) {
    const Keyframe& old = keyframes[static_cast<std::size_t>(k)];
    if (now.travel_m - old.travel_m < options.min_travel_gap_m) break;  // keyframes are in travel order
    if (old.hits_robot.empty()) continue;  // pruned: retained keyframes nearby hold its view
    const Pose2D& there = graph.node(old.node);
    const double d = std::hypot(there.x_m - here.x_m, there.y_m - here.y_m);
    if (d <= options.search_radius_m) near.emplace_back(d, k);
  }
  std::sort(near.begin(), near.end());
  if (static_cast<int>(near.size()) > options.max_render_keyframes) near.resize(options.max_render_keyframes);
  std::vector<int> out;
  for (const auto& [d, k] : near) out.push_back(k);
  return out;
}

std::vector<Point2f> withinRange(const std::vector<Point2f>& hits, double max_range_m) {
  std::vector<Point2f> out;
  out.reserve(hits.size());
  const double r2 = max_range_m * max_range_m;
  for (const Point2f& p : hits) {
    if (double(p.x_m) * p.x_m + double(p.y_m) * p.y_m <= r2) out.push_back(p);
  }
  return out;
}

struct Box {
  double min_x, min_y, max_x, max_y;
};

// Where the query can land anywhere in the search window: the field need not be larger.
Box searchedArea(const std::vector<Point2f>& query, const Pose2D& guess, const LoopClosureOptions& options) {
  const double w = options.search.window_heading_rad;
  Box box{guess.x_m, guess.y_m, guess.x_m, guess.y_m};
  double r_max = 0.0;
  // Each point sweeps an arc; the arc's ends and middle bound it up to the sagitta r·(1 - cos(w/2)).
  for (const double turn : {-w, 0.0, w}) {
    const Pose2D pose{guess.x_m, guess.y_m, guess.heading_rad + turn};
    for (const Point2f& p : query) {
      double x = 0.0, y = 0.0;
      pose.transformPoint(p.x_m, p.y_m, x, y);
      box = {std::min(box.min_x, x), std::min(box.min_y, y), std::max(box.max_x, x), std::max(box.max_y, y)};
      r_max = std::max(r_max, std::hypot(double(p.x_m), double(p.y_m)));
    }
  }
  const double margin = options.search.window_xy_m + r_max * (1.0 - std::cos(0.5 * w)) +
                        3.0 * options.field_sigma_m + options.resolution_m;
  return {box.min_x - margin, box.min_y - margin, box.max_x + margin, box.max_y + margin};
}

}  // namespace

std::vector<Point2f> buildQueryPoints(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current,
                                      const LoopClosureOptions& options) {
  const Keyframe& now = keyframes[static_cast<std::size_t>(current)];
  const Pose2D here_inv = graph.node(now.node).inverse();
  std::vector<std::pair<std::uint64_t, Point2f>> keyed;
  const double r2 = options.max_point_range_m * options.max_point_range_m;
  for (int k = current; k >= 0; --k) {
    const Keyframe& kf = keyframes[static_cast<std::size_t>(k)];
    if (now.travel_m - kf.travel_m > options.query_travel_m) break;
    const Pose2D to_here = here_inv * graph.node(kf.node);
    for (const Point2f& p : kf.hits_robot) {
      double x = 0.0, y = 0.0;
      to_here.transformPoint(p.x_m, p.y_m, x, y);
      if (x * x + y * y > r2) continue;
      // One point per cell: overlapping scans must not weigh a wall twice.
      const auto i = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(x / options.resolution_m)));
      const auto j = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(y / options.resolution_m)));
      keyed.emplace_back((std::uint64_t(i) << 32) | j, Point2f{static_cast<float>(x), static_cast<float>(y)});
    }
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Point2f> out;
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k == 0 || keyed[k].first != keyed[k - 1].first) out.push_back(keyed[k].second);
  }
  return out;
}

namespace {

using OldViews = std::vector<std::pair<Pose2D, ViewFreeSpace>>;  // world → each old robot frame, and what it saw

OldViews oldViewsOf(const LoopSearchInput& input, const LoopClosureOptions& options) {
  OldViews views;
  views.reserve(input.candidates.size());
  for (const LoopSearchInput::View& old : input.candidates) {
    views.emplace_back(old.pose.inverse(), ViewFreeSpace(old.hits, old.laser_offset, options.free_space));
  }
  return views;
}

// Away from every old hit: a ray grazing along a wall passes a few centimetres from the wall's hits, which are not
// open floor.
int countSeenThrough(const LikelihoodField& field, const OldViews& views, const std::vector<Point2f>& query,
                     const Pose2D& pose, const LoopClosureOptions& options) {
  int seen = 0;
  for (const Point2f& p : query) {
    double wx = 0.0, wy = 0.0, d_dx = 0.0, d_dy = 0.0;
    pose.transformPoint(p.x_m, p.y_m, wx, wy);
    if (field.sample(wx, wy, d_dx, d_dy) >= options.seen_through_field_below) continue;
    const bool through = std::any_of(views.begin(), views.end(), [wx, wy](const auto& view) {
      double x = 0.0, y = 0.0;
      view.first.transformPoint(wx, wy, x, y);
      return view.second.sawThrough(x, y);
    });
    seen += through ? 1 : 0;
  }
  return seen;
}

}  // namespace

int seenThroughPoints(const LikelihoodField& field, const LoopSearchInput& input, const Pose2D& pose,
                      const LoopClosureOptions& options) {
  return countSeenThrough(field, oldViewsOf(input, options), input.query, pose, options);
}

namespace {

// Renders the candidates into the field, searches it, and judges the match.
LoopClosureResult matchOnField(LikelihoodField& field, const LoopSearchInput& input, const LoopClosureOptions& options,
                               std::vector<std::vector<float>>& pyramid) {
  LoopClosureResult result;
  for (const LoopSearchInput::View& old : input.candidates) field.addPoints(old.pose, old.hits, options.field_sigma_m);
  const BranchAndBoundMatcher matcher(field, options.search, &pyramid);
  const BranchAndBoundResult match = matcher.match(input.query, input.guess, options.rival_ratio);
  result.verdict = LoopVerdict::kLowScore;
  if (!match.found) return result;
  result.rival_score = match.rival_score;
  const Pose2D refined = refineOnField(field, input.query, match.pose, options.refine_iterations);
  result.matched_pose = refined;
  result.score = field.score(refined, input.query);
  if (result.score < options.search.min_score) return result;
  if (match.rival_score >= options.rival_ratio * match.score) {
    result.verdict = LoopVerdict::kAmbiguous;
    return result;
  }
  // Against where the robot already thinks it is: an object moved since the old scans (or a person) lies on their
  // free floor from both poses, while a wrong match adds what the estimate does not have.
  const OldViews views = oldViewsOf(input, options);  // once for both poses
  result.seen_through = countSeenThrough(field, views, input.query, refined, options);
  result.seen_through_at_guess = countSeenThrough(field, views, input.query, input.guess, options);
  if (result.seen_through - result.seen_through_at_guess >
      options.max_seen_through_fraction * static_cast<double>(input.query.size())) {
    result.verdict = LoopVerdict::kSeenThrough;
    return result;
  }
  const LoopSearchInput::View& anchor = input.candidates.front();
  result.edge.from = anchor.node;
  result.edge.to = input.current_node;
  result.edge.measurement = relativePose(anchor.pose, refined);
  result.edge.kind = EdgeKind::kLoopClosure;
  result.edge.information = Eigen::Vector3d(1.0 / (options.sigma_xy_m * options.sigma_xy_m),
                                            1.0 / (options.sigma_xy_m * options.sigma_xy_m),
                                            1.0 / (options.sigma_heading_rad * options.sigma_heading_rad))
                                .asDiagonal();
  result.verdict = LoopVerdict::kAccepted;
  return result;
}

}  // namespace

LoopSearchInput prepareLoopSearch(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current,
                                  const LoopClosureOptions& options) {
  LoopSearchInput input;
  const std::vector<int> candidates = candidateKeyframes(keyframes, graph, current, options);
  if (candidates.empty()) return input;
  input.current_node = keyframes[static_cast<std::size_t>(current)].node;
  input.guess = graph.node(input.current_node);
  input.query = buildQueryPoints(keyframes, graph, current, options);
  if (input.query.empty()) return input;
  for (const int k : candidates) {
    const Keyframe& old = keyframes[static_cast<std::size_t>(k)];
    input.candidates.push_back(
        {old.node, graph.node(old.node), withinRange(old.hits_robot, options.max_point_range_m), old.laser_offset});
  }
  return input;
}

LoopClosureResult solveLoopSearch(const LoopSearchInput& input, const LoopClosureOptions& options,
                                  LoopSearchScratch* scratch) {
  if (input.candidates.empty() || input.query.empty()) return {};
  const Box box = searchedArea(input.query, input.guess, options);
  LoopSearchScratch own;
  LoopSearchScratch& buffers = scratch ? *scratch : own;
  LikelihoodField field(options.resolution_m, box.min_x, box.min_y, box.max_x, box.max_y, std::move(buffers.field));
  LoopClosureResult found = matchOnField(field, input, options, buffers.pyramid);
  buffers.field = field.releaseStorage();
  return found;
}

LoopClosureResult findLoopClosure(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current,
                                  const LoopClosureOptions& options, LoopSearchScratch* scratch) {
  return solveLoopSearch(prepareLoopSearch(keyframes, graph, current, options), options, scratch);
}

}  // namespace slamr
