#include "app/slamr/closure_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <memory>

#include "app/slamr/estimator_feed.h"
#include "core/render/path_plot.h"
#include "core/slam/estimator_runner.h"
#include "core/types/slam_estimator.h"
#include "core/slam/slam_r_estimator.h"

namespace slamr::cli {

namespace {

struct Run {
  std::vector<TimedPose> poses;  // in processing order
  std::vector<Landmark> landmarks;
  GridSnapshot map;
  std::optional<LoopClosureReport> closures;
};

constexpr std::size_t kProgressEvery = 256;  // measurements between progress reports

// Reports `offset + share * done / total`; false once the caller cancelled.
template <typename It>
std::optional<Run> runThrough(It begin, It end, const SlamOptions& options, const ProgressFn& progress,
                              double offset, double share, bool reversed, const TruthAt& truth = {}) {
  EstimatorRunnerOptions runner_options;
  runner_options.reversed = reversed;
  EstimatorRunner runner(createSlamEstimator(options), runner_options);
  Run run;
  const auto total = static_cast<double>(std::max<std::ptrdiff_t>(std::distance(begin, end), 1));
  std::size_t done = 0;
  for (It it = begin; it != end; ++it, ++done) {
    if (done % kProgressEvery == 0 && !reportProgress(progress, offset + share * static_cast<double>(done) / total))
      return std::nullopt;
    runner.push(*it);
  }
  runner.finish();
  run.poses = timedPoses(runner.trajectory());
  const SlamEstimator& estimator = runner.estimator();
  run.landmarks = estimator.landmarks();
  run.map = estimator.mapSnapshot();
  if (const auto* slam_r = dynamic_cast<const SlamREstimator*>(&estimator)) {
    run.closures = reportLoopClosures(slam_r->poseGraph(), slam_r->keyframes(), {}, truth);
    run.closures->searches = slam_r->backEndStats().loop_searches;
    run.closures->low_score = slam_r->backEndStats().loops_low_score;
    run.closures->ambiguous = slam_r->backEndStats().loops_ambiguous;
    run.closures->seen_through = slam_r->backEndStats().loops_seen_through;
  }
  return run;
}

// The true pose at each scan's time, when the input carries one per scan (simulated runs).
TruthAt truthByScanTime(const ClosureInput& input) {
  auto by_time = std::make_shared<std::map<double, Pose2D>>();
  std::size_t i = 0;
  for (const Measurement& m : input.measurements) {
    const auto* scan = std::get_if<LaserScan>(&m);
    if (!scan) continue;
    if (i >= input.true_path.size()) return {};
    (*by_time)[scan->time_s] = input.true_path[i++];
  }
  if (i != input.true_path.size()) return {};
  return [by_time](double time_s) -> std::optional<Pose2D> {
    const auto it = by_time->find(time_s);
    if (it == by_time->end()) return std::nullopt;
    return it->second;
  };
}

std::vector<Pose2D> posesOf(const std::vector<TimedPose>& t) {
  std::vector<Pose2D> out;
  out.reserve(t.size());
  for (const auto& p : t) out.push_back(p.pose);
  return out;
}

// The raw odometry pose of every laser scan that carries one (simulated runs all do).
std::vector<Pose2D> scanOdometry(const std::vector<Measurement>& measurements) {
  std::vector<Pose2D> out;
  for (const Measurement& m : measurements) {
    if (const auto* scan = std::get_if<LaserScan>(&m); scan && scan->has_odometry) out.push_back(scan->odometry_pose);
  }
  return out;
}

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

double headingError(const Pose2D& a, const Pose2D& b) { return std::abs(normalizeAngle(a.heading_rad - b.heading_rad)); }

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

std::vector<TagError> scoreTags(const std::vector<Landmark>& landmarks, const std::vector<TrueTag>& truth,
                                const Pose2D& alignment) {
  std::vector<TagError> out;
  for (const Landmark& l : landmarks) {
    const auto t = std::find_if(truth.begin(), truth.end(), [&](const TrueTag& x) { return x.tag_id == l.tag_id; });
    if (t == truth.end()) continue;
    const Pose2D aligned = alignment * Pose2D{l.x_m, l.y_m, 0.0};
    out.push_back({l.tag_id, t->label, std::hypot(aligned.x_m - t->x_m, aligned.y_m - t->y_m), l.reads});
  }
  return out;
}

}  // namespace

Result<ClosureResult> runClosure(const ClosureInput& input, const SlamOptions& options, const ProgressFn& progress) {
  const auto& m = input.measurements;
  const std::optional<Run> fwd_run = runThrough(m.begin(), m.end(), options, progress, 0.0, 0.5, false, truthByScanTime(input));
  if (!fwd_run) return makeError("the cycle-closure test was cancelled");
  const Run& fwd = *fwd_run;
  if (fwd.poses.size() < 2) return makeError("the log needs at least two laser scans");
  std::optional<Run> bwd_run = runThrough(m.rbegin(), m.rend(), options, progress, 0.5, 0.5, true);
  if (!bwd_run) return makeError("the cycle-closure test was cancelled");
  Run& bwd = *bwd_run;
  std::reverse(bwd.poses.begin(), bwd.poses.end());  // now in forward order, index i = scan i

  ClosureResult r;
  r.readings = fwd.poses.size();
  r.forward = fwd.poses;
  // Both runs start from their first scan's odometry; the backward run started at the forward run's last scan,
  // so anchor it there: the reversed replay must then end where the forward one began.
  const Pose2D anchor = fwd.poses.back().pose * bwd.poses.back().pose.inverse();
  for (const auto& p : bwd.poses) r.backward.push_back({p.time_s, anchor * p.pose});
  r.closure_error_m = distance(r.backward.front().pose, r.forward.front().pose);
  r.forward_loop_gap_m = distance(r.forward.back().pose, r.forward.front().pose);
  r.closure_heading_error_rad = headingError(r.backward.front().pose, r.forward.front().pose);
  if (input.true_path.size() == r.readings) {
    r.forward_ate = absoluteTrajectoryError(posesOf(r.forward), input.true_path);
    r.backward_ate = absoluteTrajectoryError(posesOf(r.backward), input.true_path);
    const std::vector<Pose2D> odometry = scanOdometry(input.measurements);
    if (odometry.size() == r.readings) r.odometry_ate = absoluteTrajectoryError(odometry, input.true_path);
    r.tag_errors = scoreTags(fwd.landmarks, input.true_tags, r.forward_ate->alignment);
    r.forward_final_heading_error_rad =
        headingError(r.forward_ate->alignment * r.forward.back().pose, input.true_path.back());
    r.backward_final_heading_error_rad =
        headingError(r.backward_ate->alignment * r.backward.front().pose, input.true_path.front());
  }
  r.landmarks = fwd.landmarks;
  r.map = fwd.map;
  r.forward_closures = fwd.closures;
  reportProgress(progress, 1.0);
  return r;
}

Result<std::string> plotClosurePng(const ClosureResult& r, const std::string& title, int size_px) {
  char heading[160];
  std::snprintf(heading, sizeof heading, "%s: cycle closure %.2f mm over %zu readings", title.c_str(),
                1000.0 * r.closure_error_m, r.readings);
  render::PathPlotOptions options;
  options.size_px = size_px;
  options.title = heading;
  options.solid_label = "forward";
  options.dotted_label = "backward (reversed replay)";
  return plotClosurePng(r, options);
}

Result<std::string> plotClosurePng(const ClosureResult& r, const render::PathPlotOptions& options) {
  return render::plotPathsPng(posesOf(r.forward), posesOf(r.backward), options);
}

std::string describeClosure(const ClosureResult& r) {
  char buf[256];
  std::string out;
  std::snprintf(buf, sizeof buf, "readings %zu\ncycle closure error %.2f mm\nforward loop gap %.2f mm\n", r.readings,
                1000.0 * r.closure_error_m, 1000.0 * r.forward_loop_gap_m);
  out += buf;
  auto ate = [&](const char* name, const std::optional<AbsoluteTrajectoryError>& a) {
    if (!a) return;
    std::snprintf(buf, sizeof buf,
                  "%s ATE mean %.2f mm rms %.2f mm max %.2f mm, heading rms %.2f deg max %.2f deg, final pose %.2f mm "
                  "%.2f deg\n",
                  name, 1000.0 * a->mean_m, 1000.0 * a->rms_m, 1000.0 * a->max_m, a->heading_rms_rad * kDegPerRad,
                  a->heading_max_rad * kDegPerRad, 1000.0 * a->final_error_m, a->final_heading_error_rad * kDegPerRad);
    out += buf;
  };
  ate("forward", r.forward_ate);
  ate("backward", r.backward_ate);
  ate("odometry", r.odometry_ate);
  std::snprintf(buf, sizeof buf, "cycle closure heading error %.3f deg\n", kDegPerRad * r.closure_heading_error_rad);
  out += buf;
  if (r.forward_final_heading_error_rad && r.backward_final_heading_error_rad) {
    std::snprintf(buf, sizeof buf, "final heading error forward %.3f deg backward %.3f deg\n",
                  kDegPerRad * *r.forward_final_heading_error_rad, kDegPerRad * *r.backward_final_heading_error_rad);
    out += buf;
  }
  if (!r.tag_errors.empty()) {
    double sum = 0.0, worst = 0.0;
    for (const TagError& t : r.tag_errors) sum += t.error_m, worst = std::max(worst, t.error_m);
    std::snprintf(buf, sizeof buf, "tags scored %zu error mean %.1f mm max %.1f mm\n", r.tag_errors.size(),
                  1000.0 * sum / static_cast<double>(r.tag_errors.size()), 1000.0 * worst);
    out += buf;
  }
  if (const auto& c = r.forward_closures) {
    std::snprintf(buf, sizeof buf, "loop closures (forward run): %d accepted, %d consistent with the optimised graph",
                  c->accepted, c->consistent);
    out += buf;
    if (c->truth_checked > 0) {
      std::snprintf(buf, sizeof buf, ", %d of %d correct against ground truth (within 0.10 m, 2 deg)", c->truth_correct,
                    c->truth_checked);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "; %d searches, refused: %d low score, %d ambiguous, %d seen through", c->searches,
                  c->low_score, c->ambiguous, c->seen_through);
    out += buf;
    out += "\n";
  }
  for (const TagError& t : r.tag_errors) {
    std::snprintf(buf, sizeof buf, "tag %s (%s) error %.1f mm reads %d\n", t.tag_id.c_str(), t.label.c_str(),
                  1000.0 * t.error_m, t.reads);
    out += buf;
  }
  return out;
}

}  // namespace slamr::cli
