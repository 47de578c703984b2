// The rebuild's stream puts each continued run where the live session placed it: the hand-over to the record's
// pose comes after every earlier measurement and before the run's first one, and the rows a run recorded before
// a Retry localised it are skipped, as the live worker dropped them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/workstation/rebuild_stream.h"

namespace slamr {
namespace {

std::vector<Measurement> reads(int count) {
  std::vector<Measurement> out;
  for (int i = 0; i < count; ++i) out.emplace_back(TagRead{static_cast<double>(i), "T" + std::to_string(i), false});
  return out;
}

// What the stream hands on, in order: "0", "1", … for measurements (by time), "@x" for a continuation at x.
std::vector<std::string> drain(std::vector<RelocalisationRecord> records, int count, bool accept = true) {
  std::vector<std::string> events;
  RebuildStream stream(reads(count), std::move(records), [&](const Pose2D& at) {
    events.push_back("@" + std::to_string(static_cast<int>(at.x_m)));
    return accept;
  });
  while (auto m = stream.next()) events.push_back(std::to_string(static_cast<int>(measurementTime_s(*m))));
  EXPECT_DOUBLE_EQ(stream.fraction(), 1.0);
  return events;
}

RelocalisationRecord record(std::uint64_t first, double x_m, std::optional<std::uint64_t> run_first = std::nullopt) {
  return RelocalisationRecord{first, 0.0, Pose2D{x_m, 0.0, 0.0}, 0.9, run_first};
}

using Events = std::vector<std::string>;

TEST(RebuildStream, WithoutRecordsEverythingInOrder) { EXPECT_EQ(drain({}, 3), (Events{"0", "1", "2"})); }

TEST(RebuildStream, ContinuesAtTheRecordBeforeItsFirstMeasurement) {
  EXPECT_EQ(drain({record(2, 7)}, 4), (Events{"0", "1", "@7", "2", "3"}));
}

TEST(RebuildStream, RunsInRowOrderWhateverTheRecordOrder) {
  EXPECT_EQ(drain({record(3, 8), record(1, 5)}, 4), (Events{"0", "@5", "1", "2", "@8", "3"}));
}

// After a Retry the run began at row 1 but was localised from row 3: rows 1 and 2 were never mapped.
TEST(RebuildStream, SkipsWhatTheRunRecordedBeforeItWasLocalised) {
  EXPECT_EQ(drain({record(3, 6, 1)}, 5), (Events{"0", "@6", "3", "4"}));
}

// A v3 record does not know where its run began: nothing is skipped.
TEST(RebuildStream, UnknownRunStartSkipsNothing) {
  EXPECT_EQ(drain({record(3, 6)}, 5), (Events{"0", "1", "2", "@6", "3", "4"}));
}

TEST(RebuildStream, ARecordAtTheStartOrPastTheEndStillApplies) {
  EXPECT_EQ(drain({record(0, 4)}, 2), (Events{"@4", "0", "1"}));
  EXPECT_EQ(drain({record(9, 4, 1)}, 3), (Events{"0", "@4"}));  // the rest was never localised
}

TEST(RebuildStream, CountsTheContinuationsTheEstimatorAccepted) {
  RebuildStream stream(reads(3), {record(1, 2), record(2, 3)}, [](const Pose2D& at) { return at.x_m > 2.5; });
  while (stream.next()) {
  }
  EXPECT_EQ(stream.continued(), 1u);
}

}  // namespace
}  // namespace slamr
