#include "core/sim/emulators/fault_injector.h"

#include <gtest/gtest.h>

#include "core/devices/protocol/scip2_device.h"
#include "core/devices/protocol/scip2_host.h"

namespace slamr::sim {
namespace {

TEST(FaultInjector, InactiveLeavesBytesAlone) {
  FaultInjector faults(FaultOptions{}, 1);
  EXPECT_EQ(faults.apply("QT\n00P\n\n"), "QT\n00P\n\n");
  EXPECT_EQ(faults.corruptedBytes(), 0u);
}

TEST(FaultInjector, CorruptsAboutTheRequestedFraction) {
  FaultInjector faults(FaultOptions{.corrupt_fraction = 0.01}, 7);
  const std::string clean(100000, 'A');
  const std::string out = faults.apply(clean);
  ASSERT_EQ(out.size(), clean.size());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < out.size(); ++i) changed += out[i] != clean[i];
  EXPECT_EQ(changed, faults.corruptedBytes());
  EXPECT_GT(changed, 800u);
  EXPECT_LT(changed, 1200u);
}

TEST(FaultInjector, GarbageGoesInFrontAndIsCounted) {
  FaultInjector faults(FaultOptions{.garbage_probability = 1.0, .garbage_burst_max_bytes = 8}, 3);
  const std::string out = faults.apply("QT\n00P\n\n");
  EXPECT_EQ(out.size(), 8 + faults.garbageBytes());
  EXPECT_TRUE(out.ends_with("QT\n00P\n\n"));
  EXPECT_GE(faults.garbageBytes(), 1u);
}

TEST(FaultInjector, TellsWhatItDidToEachFrame) {
  FaultInjector faults(FaultOptions{.corrupt_fraction = 0.05, .garbage_probability = 0.3}, 5);
  const std::string frame(20, 'A');
  int intact = 0, after_garbage = 0, corrupted = 0;
  for (int i = 0; i < 400; ++i) {
    const std::uint64_t garbage0 = faults.garbageBytes();
    const std::string out = faults.apply(frame);
    const bool garbage = faults.garbageBytes() > garbage0;
    const bool changed = !out.ends_with(frame);
    switch (faults.lastFate()) {
      case FrameFate::Intact:
        EXPECT_EQ(out, frame);
        ++intact;
        break;
      case FrameFate::AfterGarbage:
        EXPECT_TRUE(garbage && !changed);
        ++after_garbage;
        break;
      case FrameFate::Corrupted:
        EXPECT_TRUE(changed);
        ++corrupted;
        break;
    }
  }
  EXPECT_GT(intact, 0);
  EXPECT_GT(after_garbage, 0);
  EXPECT_GT(corrupted, 0);
  EXPECT_EQ(faults.apply(std::string_view{}), "");
  EXPECT_EQ(faults.lastFate(), FrameFate::Intact);
}

TEST(FaultInjector, HostCodecSeesTheDamageButKeepsMostScans) {
  FaultInjector faults(FaultOptions{.corrupt_fraction = 0.0002}, 11);
  scip2::HostParser host;
  std::vector<std::uint32_t> ranges(682, 1500);
  int good = 0;
  for (int i = 0; i < 50; ++i) {
    const std::string reply = scip2::replyScan("MD0044072501000", "99", scip2::ScanCommand::MD, 100 * i, ranges);
    for (const auto& r : host.feed(faults.apply(reply))) good += scip2::parseScan(r).has_value();
  }
  ASSERT_GT(faults.corruptedBytes(), 0u);
  EXPECT_GT(host.counters().bad_checksum + host.counters().skipped_bytes + host.counters().malformed, 0u);
  EXPECT_LT(good, 50);
  EXPECT_GT(good, 20);
}

}  // namespace
}  // namespace slamr::sim
