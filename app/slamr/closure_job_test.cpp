#include "app/slamr/closure_job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/sim/sim_recording.h"
#include "core/sim/world_catalog.h"
#include "core/sim/world_generator.h"

namespace slamr::cli {
namespace {

ClosureInput simulated(const std::string& world_name, const std::string& drive_name) {
  auto world = sim::loadWorldByName(world_name);
  auto drive = sim::loadDriveByName(drive_name);
  EXPECT_TRUE(world && drive);
  const sim::SimRecording rec = sim::recordDrive(*world, *drive, sim::SimRunnerOptions{});
  ClosureInput input;
  input.measurements = rec.measurements;
  for (const auto& p : rec.true_path) input.true_path.push_back(p.pose);
  return input;
}

// The paper's Table 2 on its tagged room: the reversed replay (which reads the first tag at its start and again
// at its end) must come back to the forward start closer than the paper's 21.37 mm, and the forward path must beat
// the simulated odometry. Deterministic (fixed simulator and search seeds), so this guards BENCHMARKS.md §2.
TEST(Closure, TaggedRoomReversedReplayBeatsThePaper) {
  const ClosureInput input = simulated("square_8_objects", "square_8_objects_cycle");
  auto r = runClosure(input, SlamOptions{});
  ASSERT_TRUE(r);
  EXPECT_LT(r->closure_error_m, 0.02137);
  ASSERT_TRUE(r->forward_ate && r->odometry_ate);
  EXPECT_LT(r->forward_ate->rms_m, r->odometry_ate->rms_m);
}

// The heading figures: the reversed replay's end against the forward start, and each run's last pose against the
// truth (0.5 degrees is well above what this lap gives and far below a lost run).
TEST(Closure, ReportsHeadingErrorsAndATagSummary) {
  ClosureInput input = simulated("square_8_objects", "square_8_objects_cycle");
  input.true_tags.push_back({"0C000621A5", "1", 1.6, 0.7});
  auto r = runClosure(input, SlamOptions{});
  ASSERT_TRUE(r);
  ASSERT_TRUE(r->forward_final_heading_error_rad && r->backward_final_heading_error_rad);
  EXPECT_LT(*r->forward_final_heading_error_rad, 0.5 * 3.14159 / 180.0);
  EXPECT_LT(*r->backward_final_heading_error_rad, 0.5 * 3.14159 / 180.0);
  EXPECT_GT(r->closure_heading_error_rad, 0.0);
  EXPECT_LT(r->closure_heading_error_rad, 2.0 * 3.14159 / 180.0);  // 1.05 deg on this lap, seed 1
  const std::string text = describeClosure(*r);
  EXPECT_NE(text.find("cycle closure heading error"), std::string::npos);
  EXPECT_NE(text.find("final heading error forward"), std::string::npos);
  EXPECT_NE(text.find("tags scored 1 error mean"), std::string::npos);
  // Without ground truth there is no final heading error to report.
  input.true_path.clear();
  auto logged = runClosure(input, SlamOptions{});
  ASSERT_TRUE(logged);
  EXPECT_FALSE(logged->forward_final_heading_error_rad);
  EXPECT_EQ(describeClosure(*logged).find("final heading error"), std::string::npos);
}

TEST(Closure, ReversedReplayComesBackToTheStart) {
  const ClosureInput input = simulated("empty_square", "empty_square");
  auto r = runClosure(input, SlamOptions{});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->readings, input.true_path.size());
  ASSERT_EQ(r->backward.size(), r->forward.size());
  // The backward path is anchored at the forward run's last pose...
  EXPECT_NEAR(r->backward.back().pose.x_m, r->forward.back().pose.x_m, 1e-9);
  EXPECT_NEAR(r->backward.back().pose.y_m, r->forward.back().pose.y_m, 1e-9);
  // ...it is in forward order (same timestamps)...
  EXPECT_EQ(r->backward.front().time_s, r->forward.front().time_s);
  // ...and the reversed replay of a closed lap ends near where the forward run began.
  EXPECT_LT(r->closure_error_m, 0.10);
  ASSERT_TRUE(r->forward_ate);
  EXPECT_LT(r->forward_ate->mean_m, 0.10);
  // The simulated odometry is scored too (the floor SLAM must beat): noisy, so not zero, but not lost either.
  ASSERT_TRUE(r->odometry_ate);
  EXPECT_GT(r->odometry_ate->max_m, 0.0);
  EXPECT_LT(r->odometry_ate->mean_m, 0.5);
  EXPECT_NE(describeClosure(*r).find("odometry ATE"), std::string::npos);
  // The forward run's loop closures are reported, each one checked against the simulator's truth.
  ASSERT_TRUE(r->forward_closures);
  EXPECT_EQ(r->forward_closures->truth_checked, r->forward_closures->accepted);
  EXPECT_LE(r->forward_closures->truth_correct, r->forward_closures->accepted);
  EXPECT_NE(describeClosure(*r).find("loop closures (forward run)"), std::string::npos);
}

// A generated room whose lap starts standing beside a tag and reads it again driving in (gen_room_6, tuning
// split). The reversed replay ends on that read, so a return read placed as if it were a standing one pulls its
// last pose, the closure figure itself, by the field's lead: 96 mm before rfid_landmarks.h's readLead, 22 mm
// after (with tags off: 24 mm).
TEST(Closure, AStartBesideATagDoesNotPullTheReversedReplaysEnd) {
  auto generated = sim::generateWorld(6, sim::WorldKind::Room);
  ASSERT_TRUE(generated);
  sim::SimRunnerOptions sim_options;
  sim_options.seed = 2;
  const sim::SimRecording rec = sim::recordDrive(generated->world, generated->drive, sim_options);
  ASSERT_TRUE(rec.finished);
  ClosureInput input;
  input.measurements = rec.measurements;
  for (const auto& p : rec.true_path) input.true_path.push_back(p.pose);
  auto r = runClosure(input, SlamOptions{});
  ASSERT_TRUE(r);
  EXPECT_LT(r->closure_error_m, 0.05);
  ASSERT_TRUE(r->backward_ate && r->forward_ate);
  EXPECT_LT(r->backward_ate->mean_m, 1.5 * r->forward_ate->mean_m + 0.005);
}

TEST(Closure, ReportsProgressOverBothRunsAndDrawsThePlot) {
  const ClosureInput input = simulated("empty_square", "empty_square");
  std::vector<double> seen;
  auto r = runClosure(input, SlamOptions{}, [&](double f) { seen.push_back(f); return true; });
  ASSERT_TRUE(r);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  // The backward replay reports the second half.
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [](double f) { return f > 0.5 && f < 1.0; }));
  auto png = plotClosurePng(*r, "empty_square", 400);
  ASSERT_TRUE(png);
  EXPECT_EQ(png->substr(1, 3), "PNG");
}

TEST(Closure, CancelledThroughProgressIsAnError) {
  const ClosureInput input = simulated("empty_square", "empty_square");
  int calls = 0;
  auto r = runClosure(input, SlamOptions{}, [&](double f) { ++calls; return f < 0.5; });
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("cancelled"), std::string::npos);
  EXPECT_GT(calls, 1);
}

TEST(Closure, TooFewScansIsAnError) {
  ClosureInput input;
  input.measurements.push_back(LaserScan{});
  EXPECT_FALSE(runClosure(input, SlamOptions{}));
}

}  // namespace
}  // namespace slamr::cli
