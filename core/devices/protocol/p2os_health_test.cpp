#include "core/devices/protocol/p2os_health.h"

#include <gtest/gtest.h>

namespace slamr::p2os {
namespace {

// The SIP as the driver sees it: encoded, framed, split out again and decoded.
StandardSip roundTrip(const StandardSip& sip) {
  PacketDecoder decoder;
  const auto payloads = decoder.feed(encodeSip(sip));
  EXPECT_EQ(payloads.size(), 1u);
  return *decodeSip(payloads.at(0));
}

TEST(BaseHealth, ReadsTheBatteryFromTheSip) {
  StandardSip sip;
  sip.battery_dv = 128;
  const BaseHealth health = baseHealth(roundTrip(sip));
  EXPECT_DOUBLE_EQ(health.battery_v, 12.8);
  EXPECT_FALSE(health.low_battery);
  EXPECT_FALSE(health.stalled());
}

TEST(BaseHealth, PrefersTheWideBatteryField) {
  StandardSip sip;
  sip.battery_dv = 255;   // BATTERY saturates at 25.5 V
  sip.battery_x10 = 262;  // a 24 V pack at 26.2 V
  EXPECT_DOUBLE_EQ(baseHealth(roundTrip(sip)).battery_v, 26.2);
}

TEST(BaseHealth, WarnsBelowTheThreshold) {
  StandardSip sip;
  sip.battery_dv = 112;
  EXPECT_TRUE(baseHealth(roundTrip(sip)).low_battery);
  sip.battery_dv = 115;
  EXPECT_FALSE(baseHealth(roundTrip(sip)).low_battery);  // at the threshold is not below it
  EXPECT_TRUE(baseHealth(roundTrip(sip), 12.0).low_battery);
}

TEST(BaseHealth, NoReadingIsNotALowBattery) { EXPECT_FALSE(baseHealth(StandardSip{}).low_battery); }

TEST(BaseHealth, TellsWhichWheelStalls) {
  StandardSip sip;
  sip.battery_dv = 125;
  sip.stall_bumpers = 0x0001 | 0x0002;  // left stall, and a rear bumper that is not a stall
  BaseHealth health = baseHealth(roundTrip(sip));
  EXPECT_TRUE(health.left_stall);
  EXPECT_FALSE(health.right_stall);
  sip.stall_bumpers = 0x0100 | 0x0200;  // right stall, and a front bumper
  health = baseHealth(roundTrip(sip));
  EXPECT_FALSE(health.left_stall);
  EXPECT_TRUE(health.right_stall);
  EXPECT_TRUE(health.stalled());
}

}  // namespace
}  // namespace slamr::p2os
