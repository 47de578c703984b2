#include "core/devices/device_time_filter.h"

#include <gtest/gtest.h>

#include <random>

namespace slamr::devices {
namespace {

// A device clock 1000 s behind the host; every message delayed by 2 ms plus jitter of up to 40 ms, as a busy
// machine schedules its device thread.
TEST(DeviceTimeFilter, TakesTheArrivalJitterOut) {
  DeviceTimeFilter filter;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(0.0, 0.040);
  double worst_s = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double device_s = 0.1 * i;
    const double host_true_s = device_s + 1000.0;
    const double stamped = filter.update(device_s, host_true_s + 0.002 + jitter(rng));
    if (i >= 20) worst_s = std::max(worst_s, std::abs(stamped - host_true_s - 0.002));
  }
  // The least delayed message of the window sets the offset: what is left is the jitter's floor.
  EXPECT_LT(worst_s, 0.004);
  EXPECT_NEAR(filter.stats().offset_s, 1000.002, 0.004);
  EXPECT_GT(filter.stats().jitter_rms_s, 0.010);  // what arrival timing alone would have given
}

TEST(DeviceTimeFilter, FollowsAClockThatDriftsWithinItsWindow) {
  DeviceTimeFilter filter({.window_s = 5.0});
  double last_error_s = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double device_s = 0.1 * i;
    const double host_s = device_s * (1.0 + 200e-6) + 5.0;  // 200 ppm fast
    last_error_s = filter.update(device_s, host_s) - host_s;
  }
  EXPECT_LT(std::abs(last_error_s), 0.0015);
}

TEST(DeviceTimeFilter, NeverRunsBackwards) {
  DeviceTimeFilter filter;
  const double a = filter.update(0.0, 10.050);  // the first message was late
  const double b = filter.update(0.001, 10.001);  // the next one shows the true offset
  EXPECT_GE(b, a);
}

TEST(CycleClock, GivesLateAndBunchedSipsTheirOwnCycles) {
  CycleClock clock(0.1);
  // True cycles at 0.0, 0.1, ... ; the SIP of 0.3 arrives 45 ms late, right before the one of 0.4; the one of 0.6
  // is lost to a damaged frame, which the decoder reported.
  const double arrivals[] = {5.000, 5.101, 5.200, 5.345, 5.401, 5.500, 5.700};
  const bool lost_before[] = {false, false, false, false, false, false, true};
  const double expected[] = {5.000, 5.100, 5.200, 5.300, 5.400, 5.500, 5.700};
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(clock.update(arrivals[i], lost_before[i]), expected[i], 0.0015) << "SIP " << i;
}

// The reading thread stalls for 1.2 s (ten cycles of a simulator running ten times faster than real time is only
// 120 ms of wall time): the SIPs wait in the port and come in a burst, each still its own cycle.
TEST(CycleClock, KeepsEachSipItsCycleThroughAStall) {
  CycleClock clock(0.1);
  for (int i = 0; i < 50; ++i) clock.update(10.0 + 0.1 * i + 0.002);
  double last = 0.0;
  for (int i = 50; i < 62; ++i) last = clock.update(16.2 + 0.0002 * (i - 50));  // all delayed, then in a burst
  EXPECT_NEAR(last, 10.0 + 0.1 * 61 + 0.002, 0.003);
  for (int i = 62; i < 70; ++i) last = clock.update(10.0 + 0.1 * i + 0.003);
  EXPECT_NEAR(last, 10.0 + 0.1 * 69 + 0.002, 0.003);
}

TEST(CycleClock, StartsAfreshAfterAReset) {
  CycleClock clock(0.1);
  clock.update(1.0);
  clock.update(1.1);
  clock.reset();
  EXPECT_NEAR(clock.update(50.0), 50.0, 1e-12);
  EXPECT_NEAR(clock.update(50.1), 50.1, 1e-9);
}

}  // namespace
}  // namespace slamr::devices
