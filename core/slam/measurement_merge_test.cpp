#include "core/slam/measurement_merge.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace slamr {
namespace {

LaserScan scanAt(double t) {
  LaserScan s;
  s.time_s = t;
  return s;
}

TagRead tagAt(double t) {
  TagRead r;
  r.time_s = t;
  r.tag_id = "T" + std::to_string(t);
  return r;
}

std::vector<double> drain(MeasurementMerge& merge, bool all) {
  std::vector<double> out;
  while (const auto* item = all ? merge.peekAny() : merge.peekReleasable()) {
    out.push_back(measurementTime_s(item->measurement));
    merge.pop();
  }
  return out;
}

// The same data, arriving in two interleavings: one order out.
TEST(MeasurementMerge, TheOrderOutDependsOnTheDataNotOnTheArrival) {
  std::vector<double> first, second;
  {
    MeasurementMerge merge;
    for (double t : {0.0, 0.1, 0.2}) merge.push(t, scanAt(t));
    merge.push(0.15, tagAt(0.15));  // the tag read arrives after a later scan
    for (double t : {0.3, 0.4, 0.5, 0.6}) {
      merge.push(t, scanAt(t));
      for (double v : drain(merge, false)) first.push_back(v);
    }
    for (double v : drain(merge, true)) first.push_back(v);
  }
  {
    MeasurementMerge merge;
    merge.push(0.0, scanAt(0.0));
    merge.push(0.1, scanAt(0.1));
    for (double v : drain(merge, false)) second.push_back(v);
    merge.push(0.15, tagAt(0.15));
    for (double t : {0.2, 0.3, 0.4, 0.5, 0.6}) {
      merge.push(t, scanAt(t));
      for (double v : drain(merge, false)) second.push_back(v);
    }
    for (double v : drain(merge, true)) second.push_back(v);
  }
  const std::vector<double> expected{0.0, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6};
  EXPECT_EQ(first, expected);
  EXPECT_EQ(second, expected);
}

TEST(MeasurementMerge, AnItemWaitsUntilTheOtherStreamCannotBeEarlier) {
  MeasurementMerge merge({.scan_latency_s = 0.25, .tag_latency_s = 0.25});
  merge.push(1.0, scanAt(1.0));
  EXPECT_EQ(merge.peekReleasable(), nullptr);  // a tag read of 0.9 could still come
  merge.noteKey(1.2);
  EXPECT_EQ(merge.peekReleasable(), nullptr);
  merge.noteKey(1.25);
  ASSERT_NE(merge.peekReleasable(), nullptr);
}

TEST(MeasurementMerge, OrderedDataComesOutAsItWentInTiesIncluded) {
  MeasurementMerge merge;
  merge.push(1.0, tagAt(1.0));
  merge.push(1.0, scanAt(1.0));
  merge.push(0.9, scanAt(0.9));  // a scan clock running back stays where the stream put it
  const auto* first = merge.peekAny();
  ASSERT_NE(first, nullptr);
  EXPECT_TRUE(std::holds_alternative<TagRead>(first->measurement));
  merge.pop();
  EXPECT_EQ(drain(merge, true), (std::vector<double>{1.0, 0.9}));
  EXPECT_EQ(merge.late(), 0u);
}

TEST(MeasurementMerge, AReadFarLaterThanItsBoundIsCountedAndGivenOutAtOnce) {
  MeasurementMerge merge;
  for (double t : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5}) merge.push(t, scanAt(t));
  EXPECT_EQ(drain(merge, false), (std::vector<double>{0.0, 0.1, 0.2}));
  merge.push(0.05, tagAt(0.05));
  EXPECT_EQ(merge.late(), 1u);
  const auto* item = merge.peekReleasable();
  ASSERT_NE(item, nullptr);
  EXPECT_TRUE(std::holds_alternative<TagRead>(item->measurement));
}

}  // namespace
}  // namespace slamr
