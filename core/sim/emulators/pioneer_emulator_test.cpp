#include "core/sim/emulators/pioneer_emulator.h"

#include <gtest/gtest.h>

#include <string>

#include "core/devices/protocol/p2os_config.h"

namespace slamr::sim {
namespace {

namespace cmd = p2os::command;
using p2os::Bytes;

World openWorld() {
  World world;
  world.walls = {{{-20, -20}, {20, -20}}, {{20, -20}, {20, 20}}, {{20, 20}, {-20, 20}}, {{-20, 20}, {-20, -20}}};
  return world;
}

std::vector<Bytes> packets(const Bytes& bytes) {
  p2os::PacketDecoder decoder;
  return decoder.feed(bytes);
}

class PioneerFixture : public ::testing::Test {
 protected:
  PioneerFixture() : runner(openWorld(), SimRunnerOptions{}) { pioneer.powerUp(runner.robot()); }

  Bytes send(const Bytes& bytes) { return pioneer.onHostBytes(bytes, runner.robot()); }
  Bytes send(std::uint8_t number) { return send(p2os::encodeCommand(number)); }
  Bytes send(std::uint8_t number, int arg) { return send(p2os::encodeCommand(number, arg)); }

  void connect() {
    send(cmd::kSync0);
    send(cmd::kSync1);
    send(cmd::kSync2);
    send(cmd::kOpen, 1);
    send(cmd::kEnable, 1);
  }

  // Runs the world for `seconds`, collecting the SIPs; `pulse` sends PULSE every 0.5 s.
  std::vector<p2os::StandardSip> run(double seconds, bool pulse) {
    std::vector<p2os::StandardSip> sips;
    for (int step = 0; step < static_cast<int>(seconds * 10.0 + 0.5); ++step) {
      if (pulse && step % 5 == 0) send(cmd::kPulse);
      for (const SimOutput& out : runner.advance(0.1)) {
        const auto* odometry = std::get_if<SimOdometryOutput>(&out);
        if (!odometry) continue;
        for (const Bytes& payload : packets(pioneer.onSipCycle(*odometry))) {
          auto sip = p2os::decodeSip(payload);
          EXPECT_TRUE(sip.has_value());
          if (sip) sips.push_back(*sip);
        }
      }
    }
    return sips;
  }

  SimWorldRunner runner;
  PioneerEmulator pioneer;
};

TEST_F(PioneerFixture, SyncHandshakeEchoesAndIdentifiesTheRobot) {
  const std::string wms2 = "WMS2\r";  // ARIA's radio-modem greeting comes first
  EXPECT_TRUE(send(Bytes(wms2.begin(), wms2.end())).empty());
  EXPECT_EQ(send(cmd::kSync0), (Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(send(cmd::kSync1), (Bytes{0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01}));
  const auto sync2 = packets(send(cmd::kSync2));
  ASSERT_EQ(sync2.size(), 1u);
  auto identity = p2os::decodeSync2Echo(sync2[0]);
  ASSERT_TRUE(identity.has_value());
  EXPECT_EQ(identity->robot_class, "Pioneer");
  EXPECT_EQ(identity->subclass, "P3AT-SH");
  EXPECT_EQ(pioneer.state(), PioneerEmulator::State::Ready);
  EXPECT_TRUE(send(cmd::kOpen, 1).empty());
  EXPECT_TRUE(pioneer.open());
}

TEST_F(PioneerFixture, SyncOutOfTurnIsNotAnsweredAndSync0Restarts) {
  EXPECT_TRUE(send(cmd::kSync1).empty());
  EXPECT_EQ(pioneer.state(), PioneerEmulator::State::WaitSync0);
  send(cmd::kSync0);
  EXPECT_TRUE(send(cmd::kSync2).empty());  // SYNC1 was expected
  EXPECT_EQ(pioneer.state(), PioneerEmulator::State::WaitSync0);
  EXPECT_FALSE(send(cmd::kSync0).empty());
  EXPECT_EQ(pioneer.state(), PioneerEmulator::State::WaitSync1);
}

TEST_F(PioneerFixture, NoSipsBeforeOpenAndNoneAfterClose) {
  EXPECT_TRUE(run(0.5, false).empty());
  connect();
  EXPECT_EQ(run(1.0, true).size(), 10u);  // every 100 ms of sim time
  send(cmd::kClose, 1);
  EXPECT_EQ(pioneer.state(), PioneerEmulator::State::WaitSync0);
  EXPECT_TRUE(run(0.5, false).empty());
}

TEST_F(PioneerFixture, ConfigRequestAnswersTheConfigPacket) {
  connect();
  const auto reply = packets(send(cmd::kConfig, 1));
  ASSERT_EQ(reply.size(), 1u);
  auto config = p2os::decodeConfig(reply[0]);
  ASSERT_TRUE(config.has_value()) << config.error().message;
  EXPECT_EQ(config->subtype, "p3at-sh");
  EXPECT_EQ(config->trans_vel_top, 1200);
  EXPECT_EQ(config->watchdog, 2000);
}

// Old firmware without CONFIG: the request is taken (it feeds the watchdog) and not answered.
TEST(PioneerConfig, FirmwareWithoutConfigLeavesTheRequestUnanswered) {
  SimWorldRunner runner(openWorld(), SimRunnerOptions{});
  PioneerEmulatorOptions options;
  options.answers_config = false;
  PioneerEmulator pioneer(options);
  pioneer.powerUp(runner.robot());
  for (std::uint8_t number : {cmd::kSync0, cmd::kSync1, cmd::kSync2})
    pioneer.onHostBytes(p2os::encodeCommand(number), runner.robot());
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kOpen), runner.robot());
  ASSERT_TRUE(pioneer.open());
  EXPECT_TRUE(pioneer.onHostBytes(p2os::encodeCommand(cmd::kConfig, 1), runner.robot()).empty());
  EXPECT_EQ(pioneer.openCommands(cmd::kConfig), 1u);
}

// What the client sent in open sessions, by command (the handshake's SYNCs share numbers with PULSE, OPEN and
// CLOSE, and are not counted).
TEST_F(PioneerFixture, CountsEachCommandOfAnOpenSession) {
  connect();
  send(cmd::kPulse);
  send(cmd::kPulse);
  send(cmd::kEStop);
  send(cmd::kClose);
  EXPECT_EQ(pioneer.openCommands(cmd::kPulse), 2u);
  EXPECT_EQ(pioneer.openCommands(cmd::kEStop), 1u);
  EXPECT_EQ(pioneer.openCommands(cmd::kClose), 1u);
  EXPECT_EQ(pioneer.openCommands(cmd::kEnable), 1u);
  EXPECT_EQ(pioneer.openCommands(cmd::kConfig), 0u);
}

TEST_F(PioneerFixture, VelocityCommandsMoveTheRobotAndSipsReportIt) {
  connect();
  send(cmd::kVel, 300);
  const auto sips = run(3.0, true);
  ASSERT_FALSE(sips.empty());
  EXPECT_TRUE(sips.back().moving);
  EXPECT_TRUE(sips.back().motorsEnabled());
  EXPECT_NEAR(p2os::forwardSpeed_mps(sips.back()), 0.3, 0.02);
  EXPECT_GT(sips.back().x_raw, 500);
  EXPECT_GT(runner.robot().truePose().x_m, 0.5);
}

TEST_F(PioneerFixture, RobotWaitsForEnableAfterOpen) {
  send(cmd::kSync0);
  send(cmd::kSync1);
  send(cmd::kSync2);
  send(cmd::kOpen, 1);
  send(cmd::kVel, 300);
  const auto sips = run(1.0, true);
  ASSERT_FALSE(sips.empty());
  EXPECT_FALSE(sips.back().motorsEnabled());
  EXPECT_NEAR(runner.robot().truePose().x_m, 0.0, 1e-9);
}

TEST_F(PioneerFixture, WatchdogStopsTheBaseWhenPulsesStop) {
  connect();
  send(cmd::kVel, 300);
  run(2.0, true);
  EXPECT_GT(runner.robot().linear_mps(), 0.25);
  const auto quiet = run(4.0, false);  // 2 s watchdog, then at most ~1 s of deceleration
  ASSERT_FALSE(quiet.empty());
  EXPECT_FALSE(quiet.back().moving);
  EXPECT_EQ(quiet.back().left_vel_mm_s, 0);
  EXPECT_TRUE(runner.robot().watchdogTripped());
}

TEST_F(PioneerFixture, PulsesKeepTheBaseMoving) {
  connect();
  send(cmd::kVel, 300);
  const auto sips = run(6.0, true);
  EXPECT_TRUE(sips.back().moving);
  EXPECT_FALSE(runner.robot().watchdogTripped());
}

TEST_F(PioneerFixture, RotationVel2AndEmergencyStop) {
  connect();
  send(cmd::kRVel, -30);
  run(2.0, true);
  EXPECT_NEAR(runner.robot().angular_radps(), -30.0 * 3.14159265 / 180.0, 0.01);
  send(p2os::encodeVel2(10, 10));  // 200 mm/s on each wheel
  run(2.0, true);
  EXPECT_NEAR(runner.robot().linear_mps(), 0.2, 0.01);
  EXPECT_NEAR(runner.robot().angular_radps(), 0.0, 0.01);
  send(cmd::kEStop);
  EXPECT_EQ(runner.robot().linear_mps(), 0.0);
}

TEST_F(PioneerFixture, SetVCapsTheSpeedAndSetOResetsOdometry) {
  connect();
  send(cmd::kSetV, 200);
  send(cmd::kVel, 1000);
  run(3.0, true);
  EXPECT_NEAR(runner.robot().linear_mps(), 0.2, 1e-6);
  send(cmd::kSetO);
  const auto sips = run(0.1, true);
  ASSERT_EQ(sips.size(), 1u);
  EXPECT_LT(sips[0].x_raw, 40);  // one SIP cycle of travel since the reset
}

TEST_F(PioneerFixture, Sync0WhileOpenIsAPulseSoSipsKeepComing) {
  connect();
  EXPECT_TRUE(send(cmd::kSync0).empty());  // ARIA sees a SIP instead of the echo and sends CLOSE
  EXPECT_TRUE(pioneer.open());
  send(cmd::kClose, 1);
  EXPECT_FALSE(send(cmd::kSync0).empty());
}

TEST_F(PioneerFixture, BatteryInfoDoesNotEndTheSession) {
  connect();
  send(cmd::kBatteryInfo, 1);
  EXPECT_TRUE(pioneer.open());
  EXPECT_EQ(run(0.3, true).size(), 3u);
}

TEST(PioneerAutopilot, SessionsNeitherStopNorSteerAScriptedRobot) {
  PioneerEmulatorOptions options;
  options.host_drives = false;
  PioneerEmulator pioneer(options);
  DiffDriveRobot robot(pioneer3AtOptions(), {}, 1);
  pioneer.powerUp(robot);
  robot.command(0.3, 0.0);  // the autopilot's command
  for (std::uint8_t c : {cmd::kSync0, cmd::kSync1, cmd::kSync2}) pioneer.onHostBytes(p2os::encodeCommand(c), robot);
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kOpen, 1), robot);
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kEnable, 0), robot);
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kVel, -100), robot);
  for (int i = 0; i < 100; ++i) robot.step(0.01);
  EXPECT_GT(robot.linear_mps(), 0.25);
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kClose, 1), robot);
  EXPECT_FALSE(pioneer.open());
  EXPECT_TRUE(robot.motorsEnabled());
  EXPECT_GT(robot.linear_mps(), 0.25);
}

// After the script: the robot is the client's, so its velocity commands drive it again.
TEST(PioneerAutopilot, AfterTheHandOverTheClientDrives) {
  PioneerEmulatorOptions options;
  options.host_drives = false;
  PioneerEmulator pioneer(options);
  DiffDriveRobot robot(pioneer3AtOptions(), {}, 1);
  pioneer.powerUp(robot);
  for (std::uint8_t c : {cmd::kSync0, cmd::kSync1, cmd::kSync2}) pioneer.onHostBytes(p2os::encodeCommand(c), robot);
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kOpen, 1), robot);
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kVel, 200), robot);
  for (int i = 0; i < 100; ++i) robot.step(0.01);
  EXPECT_EQ(robot.linear_mps(), 0.0);  // the script still drives: ignored
  pioneer.handOverToHost();
  EXPECT_TRUE(pioneer.hostDrives());
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kVel, 200), robot);
  for (int i = 0; i < 100; ++i) robot.step(0.01);
  EXPECT_NEAR(robot.linear_mps(), 0.2, 0.02);
}

TEST(PioneerSip, PositionsWrapAtFifteenBits) {
  SimOdometryOutput odometry;
  odometry.sip.x_mm = 40000;  // beyond 32767
  odometry.sip.y_mm = -5;
  odometry.sip.heading_units = 3072;  // 270° = -90°
  const auto sip = makeSip(odometry, 130, 15);
  EXPECT_EQ(sip.x_raw, 40000 - 32768);
  EXPECT_EQ(sip.y_raw, 32768 - 5);
  EXPECT_EQ(sip.th_raw, -1024);
  // A client unwrapping 15-bit positions sees the robot cross 32.767 m continuously.
  p2os::PositionUnwrapper unwrap(15);
  odometry.sip.x_mm = 32000;
  const std::int64_t before = unwrap.update(makeSip(odometry, 130, 15).x_raw);
  odometry.sip.x_mm = 33000;
  EXPECT_EQ(unwrap.update(makeSip(odometry, 130, 15).x_raw) - before, 1000);
}

TEST(PioneerModel, P3dxIdentifiesItself) {
  PioneerEmulator pioneer(pioneerEmulatorOptions(RobotModel::P3DX));
  DiffDriveRobot robot(robotDriveOptions(RobotModel::P3DX), {}, 1);
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kSync0), robot);
  pioneer.onHostBytes(p2os::encodeCommand(cmd::kSync1), robot);
  p2os::PacketDecoder decoder;
  const auto reply = decoder.feed(pioneer.onHostBytes(p2os::encodeCommand(cmd::kSync2), robot));
  ASSERT_EQ(reply.size(), 1u);
  EXPECT_EQ(p2os::decodeSync2Echo(reply[0])->subclass, "P3DX-SH");
}

}  // namespace
}  // namespace slamr::sim
