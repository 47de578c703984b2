#include "core/slam/estimator_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/slam/slam_r_estimator.h"
#include "core/slam/testing/synthetic_room.h"

namespace slamr {
namespace {

// A robot turning on an arc through the synthetic room; odometry is exact and sampled at its own instants
// (a SIP cycle), scans at others, as a base and a laser on two ports are.
Pose2D truePoseAt(double t) { return {0.3 * t, 0.1 * t * t, 0.8 * t}; }

struct LiveData {
  std::vector<LaserScan> scans;          // no odometry, as the laser driver sends them
  std::vector<OdometryReading> odometry;
  std::vector<TagRead> tags;
};

LiveData liveData(double duration_s = 4.0) {
  const auto walls = testing::syntheticRoom();
  LiveData d;
  for (double t = 0.0; t <= duration_s + 0.2; t += 0.1) {
    OdometryReading r;
    r.time_s = t;
    r.pose = truePoseAt(t);
    d.odometry.push_back(r);
  }
  for (double t = 0.043; t <= duration_s; t += 0.1) {
    LaserScan s = testing::scanFrom(walls, truePoseAt(t), t, {});
    s.has_odometry = false;
    d.scans.push_back(s);
  }
  d.tags.push_back({1.512, "4400F1A2B3", false});
  return d;
}

// Hands the data over in an arrival order: each item late by a random delay of up to max_delay_s.
std::vector<Measurement> arrivalOrder(const LiveData& d, unsigned seed, double max_delay_s) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> delay(0.0, max_delay_s);
  std::vector<std::pair<double, Measurement>> items;
  // Each device's stream stays in its own order (one port, one thread): only the interleaving changes.
  double last_scan = 0.0, last_odo = 0.0;
  for (const auto& s : d.scans) items.emplace_back(last_scan = std::max(last_scan, s.time_s + delay(rng)), s);
  for (const auto& o : d.odometry) items.emplace_back(last_odo = std::max(last_odo, o.time_s + delay(rng)), o);
  for (const auto& t : d.tags) items.emplace_back(t.time_s + delay(rng), t);
  std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Measurement> out;
  for (auto& [arrival, m] : items) out.push_back(std::move(m));
  return out;
}

struct RunOutput {
  std::vector<std::pair<double, Pose2D>> trajectory;
  std::vector<LaserScan> fed;  // the scans as the estimator saw them
  std::vector<Landmark> landmarks;
};

RunOutput run(const std::vector<Measurement>& measurements) {
  EstimatorRunner runner(createSlamEstimator(SlamOptions{}));
  RunOutput out;
  runner.setScanObserver([&](const LaserScan& scan, const ScanUpdate&) { out.fed.push_back(scan); });
  for (const auto& m : measurements) runner.push(m);
  runner.finish();
  out.trajectory = runner.trajectory();
  out.landmarks = runner.estimator().landmarks();
  return out;
}

TEST(EstimatorRunner, TheSameDataInAnyInterleavingGivesTheSameTrajectory) {
  const LiveData data = liveData();
  const RunOutput a = run(arrivalOrder(data, 1, 0.03));
  const RunOutput b = run(arrivalOrder(data, 2, 0.15));
  ASSERT_EQ(a.trajectory.size(), data.scans.size());
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].first, b.trajectory[i].first);
    EXPECT_EQ(a.trajectory[i].second, b.trajectory[i].second) << "scan " << i;
  }
  ASSERT_EQ(a.landmarks.size(), 1u);
  ASSERT_EQ(b.landmarks.size(), 1u);
  EXPECT_EQ(a.landmarks[0].x_m, b.landmarks[0].x_m);
}

TEST(EstimatorRunner, AScanGetsTheOdometryOfItsOwnTime) {
  const LiveData data = liveData();
  const RunOutput out = run(arrivalOrder(data, 3, 0.08));
  ASSERT_EQ(out.fed.size(), data.scans.size());
  double worst_heading_rad = 0.0;
  for (const LaserScan& scan : out.fed) {
    ASSERT_TRUE(scan.has_odometry);
    // Linear interpolation of an arc sampled every 0.1 s: the heading (linear in t) is exact.
    worst_heading_rad = std::max(worst_heading_rad,
                                 std::abs(normalizeAngle(scan.odometry_pose.heading_rad - truePoseAt(scan.time_s).heading_rad)));
  }
  EXPECT_LT(worst_heading_rad, 1e-9);
}

// What the runner hands the estimator is what a recording stores: feeding those scans (odometry attached) in
// order gives the very same trajectory, as `slamr map` of a recording must.
TEST(EstimatorRunner, ItsPairedScansReplayedInOrderGiveTheSameTrajectory) {
  const LiveData data = liveData();
  const RunOutput live = run(arrivalOrder(data, 4, 0.1));
  std::vector<Measurement> recording;
  std::size_t tag = 0;
  for (const LaserScan& scan : live.fed) {
    while (tag < data.tags.size() && data.tags[tag].time_s < scan.time_s) recording.push_back(data.tags[tag++]);
    recording.push_back(scan);
  }
  const RunOutput replay = run(recording);
  ASSERT_EQ(live.trajectory.size(), replay.trajectory.size());
  for (std::size_t i = 0; i < live.trajectory.size(); ++i) EXPECT_EQ(live.trajectory[i].second, replay.trajectory[i].second);
}

// The counter-test: the newest-reading pairing that the live path used before depends on the arrival order.
TEST(EstimatorRunner, WithoutTheRunnerTheNewestReadingPairingDependsOnArrival) {
  const LiveData data = liveData();
  const auto feedDirect = [](const std::vector<Measurement>& ms) {
    SlamREstimator estimator{SlamOptions{}};
    std::vector<Pose2D> poses;
    for (const auto& m : ms) {
      if (const auto* s = std::get_if<LaserScan>(&m)) poses.push_back(estimator.addScan(*s).pose);
      if (const auto* o = std::get_if<OdometryReading>(&m)) estimator.addOdometry(*o);
    }
    return poses;
  };
  const auto a = feedDirect(arrivalOrder(data, 1, 0.03));
  const auto b = feedDirect(arrivalOrder(data, 2, 0.15));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NE(a, b);
}

// What a recorder writes: one stream in time order, odometry included, whatever the interleaving on arrival.
TEST(MeasurementPairing, HandsOnOneTimeOrderOdometryIncluded) {
  const LiveData data = liveData();
  for (unsigned seed : {5u, 6u}) {
    std::vector<Measurement> out;
    MeasurementPairing pairing([&](const Measurement& m) { out.push_back(m); });
    for (const auto& m : arrivalOrder(data, seed, 0.12)) pairing.push(m);
    pairing.finish();
    ASSERT_EQ(out.size(), data.scans.size() + data.odometry.size() + data.tags.size());
    for (std::size_t i = 1; i < out.size(); ++i)
      ASSERT_LE(measurementTime_s(out[i - 1]), measurementTime_s(out[i])) << "item " << i << ", seed " << seed;
  }
}

TEST(EstimatorRunner, ALaserWithoutABaseIsNotHeldBack) {
  const LiveData data = liveData(1.0);
  EstimatorRunner runner(createSlamEstimator(SlamOptions{}));
  std::size_t seen = 0;
  runner.setScanObserver([&](const LaserScan& scan, const ScanUpdate&) {
    EXPECT_FALSE(scan.has_odometry);
    ++seen;
  });
  for (const auto& s : data.scans) runner.push(s);
  EXPECT_GE(seen + 6, data.scans.size());  // all but the last scans within the wait for a first odometry reading
  runner.finish();
  EXPECT_EQ(seen, data.scans.size());
}

TEST(EstimatorRunner, AReversedReplayGoesThroughInItsOwnOrder) {
  const auto walls = testing::syntheticRoom();
  std::vector<Measurement> backwards;
  for (double t = 2.0; t >= 0.0; t -= 0.1) backwards.push_back(testing::scanFrom(walls, truePoseAt(t), t, truePoseAt(t)));
  EstimatorRunnerOptions options;
  options.reversed = true;
  EstimatorRunner runner(createSlamEstimator(SlamOptions{}), options);
  SlamREstimator direct{SlamOptions{}};
  std::vector<Pose2D> expected;
  for (const auto& m : backwards) {
    runner.push(m);
    expected.push_back(direct.addScan(std::get<LaserScan>(m)).pose);
  }
  runner.finish();
  ASSERT_EQ(runner.onlinePoses().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(runner.onlinePoses()[i].second, expected[i]);
}

}  // namespace
}  // namespace slamr
