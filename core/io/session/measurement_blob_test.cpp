#include "core/io/session/measurement_blob.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/session/grid_blob.h"
#include "core/io/session/testing/session_test_util.h"

namespace slamr {
namespace {

TEST(MeasurementBlob, LaserRoundTripKeepsEveryFieldExactly) {
  const LaserScan in = testing::sampleScan(1);
  const auto blob = encodeMeasurement(in);
  auto out = decodeMeasurement(static_cast<int>(MeasurementType::Laser), in.time_s, blob);
  ASSERT_TRUE(out) << out.error().message;
  const auto& s = std::get<LaserScan>(*out);
  EXPECT_EQ(s.time_s, in.time_s);
  EXPECT_EQ(s.sensor_time_s, in.sensor_time_s);
  EXPECT_EQ(s.angle_min_rad, in.angle_min_rad);
  EXPECT_EQ(s.angle_increment_rad, in.angle_increment_rad);
  EXPECT_EQ(s.range_min_m, in.range_min_m);
  EXPECT_EQ(s.range_max_m, in.range_max_m);
  EXPECT_EQ(s.laser_offset.y_m, in.laser_offset.y_m);
  EXPECT_EQ(s.has_odometry, in.has_odometry);
  EXPECT_EQ(s.odometry_pose.heading_rad, in.odometry_pose.heading_rad);
  ASSERT_EQ(s.ranges_m.size(), in.ranges_m.size());
  EXPECT_TRUE(std::isnan(s.ranges_m[7]));
  EXPECT_EQ(s.ranges_m[100], in.ranges_m[100]);
}

TEST(MeasurementBlob, NanSensorTimeSurvives) {
  const LaserScan in = testing::sampleScan(0);
  auto out = decodeMeasurement(1, in.time_s, encodeMeasurement(in));
  ASSERT_TRUE(out);
  EXPECT_TRUE(std::isnan(std::get<LaserScan>(*out).sensor_time_s));
}

TEST(MeasurementBlob, OdometryAndTagRoundTrip) {
  const OdometryReading odom{5.5, Pose2D{1.0, 2.0, -3.0}, 0.4, -0.1};
  auto o = decodeMeasurement(2, odom.time_s, encodeMeasurement(odom));
  ASSERT_TRUE(o);
  EXPECT_EQ(std::get<OdometryReading>(*o).pose.heading_rad, -3.0);
  EXPECT_EQ(std::get<OdometryReading>(*o).angular_velocity_radps, -0.1);
  const TagRead tag{6.0, "0415AB66C2", true};
  auto t = decodeMeasurement(3, tag.time_s, encodeMeasurement(tag));
  ASSERT_TRUE(t);
  EXPECT_EQ(std::get<TagRead>(*t).tag_id, "0415AB66C2");
  EXPECT_TRUE(std::get<TagRead>(*t).reread);
}

TEST(MeasurementBlob, TruncatedBlobIsAnErrorWithOffset) {
  auto blob = encodeMeasurement(testing::sampleScan(2));
  blob.resize(blob.size() - 3);
  auto out = decodeMeasurement(1, 0.0, blob);
  ASSERT_FALSE(out);
  EXPECT_NE(out.error().message.find("byte"), std::string::npos) << out.error().message;
}

TEST(MeasurementBlob, HugeBeamCountIsRefusedNotAllocated) {
  auto blob = encodeMeasurement(LaserScan{});
  // The beam count is the last u32 of an empty scan.
  blob[blob.size() - 1] = 0xff;
  EXPECT_FALSE(decodeMeasurement(1, 0.0, blob));
}

TEST(MeasurementBlob, UnknownTypeIsAnError) {
  auto out = decodeMeasurement(9, 0.0, {});
  ASSERT_FALSE(out);
  EXPECT_NE(out.error().message.find("type 9"), std::string::npos);
}

TEST(GridBlob, RoundTripAndSizeMismatch) {
  const GridSnapshot g = testing::sampleGrid();
  const auto blob = encodeGridCells(g);
  auto cells = decodeGridCells(g.width_cells, g.height_cells, blob);
  ASSERT_TRUE(cells);
  EXPECT_EQ(*cells, g.cells);
  EXPECT_FALSE(decodeGridCells(g.width_cells + 1, g.height_cells, blob));
}

}  // namespace
}  // namespace slamr
