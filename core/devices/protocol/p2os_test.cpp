#include "core/devices/protocol/p2os.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/devices/protocol/testing/protocol_test_support.h"

namespace slamr::p2os {
namespace {

using protocol::testing::asBytes;
using protocol::testing::asString;
using protocol::testing::corrupt;
using protocol::testing::fragments;
using protocol::testing::intact;
using protocol::testing::randomBytes;

TEST(P2osGolden, CommandByteVectors) {
  EXPECT_EQ(encodeCommand(command::kPulse), (Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(encodeCommand(command::kSync0), (Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(encodeCommand(command::kOpen), (Bytes{0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01}));
  EXPECT_EQ(encodeCommand(command::kClose), (Bytes{0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02}));
  EXPECT_EQ(encodeCommand(command::kEnable, 1), (Bytes{0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x01, 0x00, 0x05, 0x3B}));
  EXPECT_EQ(encodeCommand(command::kVel, 200), (Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xC8, 0x00, 0xD3, 0x3B}));
  EXPECT_EQ(encodeCommand(command::kRVel, -30), (Bytes{0xFA, 0xFB, 0x06, 0x15, 0x1B, 0x1E, 0x00, 0x33, 0x1B}));
  // ARIA's OPEN carries an integer argument.
  EXPECT_EQ(encodeCommand(command::kOpen, 1), (Bytes{0xFA, 0xFB, 0x06, 0x01, 0x3B, 0x01, 0x00, 0x02, 0x3B}));
}

TEST(P2osChecksum, OddLengthXorsTheLastByte) {
  const Bytes payload{0x12, 0x34, 0x56};
  EXPECT_EQ(checksum(payload), 0x1234 ^ 0x56);
  const Bytes wrap{0xFF, 0xFF, 0x00, 0x02};
  EXPECT_EQ(checksum(wrap), 0x0001);  // masked to 16 bits
}

TEST(P2osFraming, PayloadBounds) {
  EXPECT_FALSE(framePacket(Bytes{}));
  EXPECT_FALSE(framePacket(Bytes(199, 1)));
  const auto max = framePacket(Bytes(198, 1));
  ASSERT_TRUE(max);
  EXPECT_EQ((*max)[2], 200);
}

TEST(P2osCommands, ClientCommandsRoundTrip) {
  const std::vector<ClientCommand> commands{
      {command::kSync0, ClientCommand::ArgType::None, 0, ""},
      {command::kOpen, ClientCommand::ArgType::Int, 1, ""},
      {command::kEnable, ClientCommand::ArgType::Int, 1, ""},
      {command::kVel, ClientCommand::ArgType::Int, -350, ""},
      {command::kRVel, ClientCommand::ArgType::Int, 45, ""},
      {command::kSetV, ClientCommand::ArgType::Int, 1200, ""},
      {command::kSetRV, ClientCommand::ArgType::Int, 300, ""},
      {command::kSetA, ClientCommand::ArgType::Int, -300, ""},
      {command::kSetO, ClientCommand::ArgType::None, 0, ""},
      {command::kEStop, ClientCommand::ArgType::None, 0, ""},
      {command::kHostBaud, ClientCommand::ArgType::Int, 4, ""},
      {command::kConfig, ClientCommand::ArgType::Int, 1, ""},
      {command::kBatteryInfo, ClientCommand::ArgType::None, 0, ""},
      {command::kClose, ClientCommand::ArgType::None, 0, ""},
      {99, ClientCommand::ArgType::String, 0, "hello"},
  };
  std::string stream = "WMS2\r";  // ARIA's raw preamble
  for (const auto& c : commands) stream += asString(encodeCommand(c));
  PacketDecoder decoder;
  const auto payloads = decoder.feed(asBytes(stream));
  ASSERT_EQ(payloads.size(), commands.size());
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const auto decoded = decodeClientCommand(payloads[i]);
    ASSERT_TRUE(decoded) << decoded.error().message;
    EXPECT_EQ(*decoded, commands[i]) << "command " << i;
  }
  EXPECT_EQ(decoder.counters().skipped_bytes, 5u);
}

TEST(P2osCommands, Vel2PacksLeftHighRightLow) {
  const Bytes packet = encodeVel2(10, -5);
  PacketDecoder decoder;
  const auto payloads = decoder.feed(packet);
  ASSERT_EQ(payloads.size(), 1u);
  const auto c = decodeClientCommand(payloads[0]);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->number, command::kVel2);
  EXPECT_EQ(payloads[0][2], 0xFB);  // right = -5, low byte first
  EXPECT_EQ(payloads[0][3], 10);
  EXPECT_EQ(vel2Wheels(c->int_arg), std::make_pair(10, -5));
}

TEST(P2osCommands, MalformedArguments) {
  EXPECT_FALSE(decodeClientCommand(Bytes{}));
  EXPECT_FALSE(decodeClientCommand(Bytes{11, 0x3B, 0x01}));
  EXPECT_FALSE(decodeClientCommand(Bytes{11, 0x2B, 5, 'a'}));
  EXPECT_FALSE(decodeClientCommand(Bytes{11, 0x77, 0, 0}));
}

TEST(P2osRobot, SyncEchoesAndIdentity) {
  const RobotIdentity id{"Pioneer3", "Pioneer", "P3AT-SH"};
  std::string stream = asString(encodeSyncEcho(0)) + asString(encodeSyncEcho(1)) + asString(encodeSync2Echo(id));
  PacketDecoder decoder;
  const auto payloads = decoder.feed(asBytes(stream));
  ASSERT_EQ(payloads.size(), 3u);
  EXPECT_EQ(classifyRobotPacket(payloads[0]), RobotPacketType::Sync0);
  EXPECT_EQ(classifyRobotPacket(payloads[1]), RobotPacketType::Sync1);
  EXPECT_EQ(classifyRobotPacket(payloads[2]), RobotPacketType::Sync2);
  EXPECT_EQ(encodeSyncEcho(0), (Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(decodeSync2Echo(payloads[2]), id);
  EXPECT_FALSE(decodeSync2Echo(Bytes{2, 'a', 0, 'b'}));
  EXPECT_EQ(classifyRobotPacket(Bytes{0xFF}), RobotPacketType::Reset);
  EXPECT_EQ(classifyRobotPacket(Bytes{0x20, 1}), RobotPacketType::Config);
}

StandardSip sampleSip() {
  StandardSip s;
  s.moving = true;
  s.x_raw = 0x7FF0;
  s.y_raw = 12;
  s.th_raw = -1024;
  s.left_vel_mm_s = 150;
  s.right_vel_mm_s = 250;
  s.battery_dv = 128;
  s.stall_bumpers = 0x0101;
  s.control = 100;
  s.flags = 0x21;
  s.compass = 90;
  s.sonars = {{0, 500}, {7, 4999}};
  s.digin = 0x10;
  s.battery_x10 = 128;
  s.charge_state = 1;
  s.rot_vel_ddeg_s = -300;
  s.fault_flags = 2;
  return s;
}

TEST(P2osSip, RoundTripAndAccessors) {
  const StandardSip s = sampleSip();
  PacketDecoder decoder;
  const auto payloads = decoder.feed(encodeSip(s));
  ASSERT_EQ(payloads.size(), 1u);
  EXPECT_EQ(classifyRobotPacket(payloads[0]), RobotPacketType::StandardSip);
  const auto d = decodeSip(payloads[0]);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(*d, s);
  EXPECT_TRUE(d->motorsEnabled());
  EXPECT_TRUE(d->stopButton());
  EXPECT_TRUE(d->leftStall());
  EXPECT_TRUE(d->rightStall());
  EXPECT_NEAR(headingToRad(d->th_raw), -std::numbers::pi / 2, 1e-9);
  EXPECT_DOUBLE_EQ(forwardSpeed_mps(*d), 0.2);
  EXPECT_DOUBLE_EQ(batteryVolts(d->battery_dv), 12.8);
}

// Fuzz finding F9 (docs/hardening.md): a SIP announcing more sonars than a robot has decoded, but could not be
// re-encoded with its tail in one packet.
TEST(P2osSip, MoreSonarsThanARobotHasIsRefusedAndTheMostRoundTrip) {
  StandardSip s = sampleSip();
  s.sonars.clear();
  for (std::uint8_t i = 0; i < kMaxSonars; ++i) s.sonars.push_back({i, static_cast<std::uint16_t>(300 + i)});
  PacketDecoder decoder;
  auto payloads = decoder.feed(encodeSip(s));
  ASSERT_EQ(payloads.size(), 1u);
  const auto d = decodeSip(payloads[0]);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(*d, s);

  Bytes payload = payloads[0];
  payload[19] = static_cast<std::uint8_t>(kMaxSonars + 1);  // the sonar count byte
  payload.resize(20 + 3 * (kMaxSonars + 1), 0);
  const auto refused = decodeSip(payload);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("at most 32"), std::string::npos) << refused.error().message;
}

TEST(P2osSip, KnownLayoutOfTheFirstBytes) {
  StandardSip s;
  s.x_raw = 0x0102;
  s.battery_dv = 0x7F;
  const Bytes packet = encodeSip(s);
  // FA FB count | 0x32 | XPOS lo hi | YPOS | THPOS | LVEL | RVEL | BATTERY ...
  EXPECT_EQ(packet[3], 0x32);
  EXPECT_EQ(packet[4], 0x02);
  EXPECT_EQ(packet[5], 0x01);
  EXPECT_EQ(packet[3 + 11], 0x7F);
}

TEST(P2osSip, OlderFirmwareWithoutTheTailAndNewerWithMore) {
  Bytes payload = {0x32, 10, 0, 20, 0, 0, 0, 0, 0, 0, 0, 120, 0, 0, 0, 0, 1, 0, 0, 1, 3, 0x10, 0x27};
  auto s = decodeSip(payload);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->x_raw, 10);
  EXPECT_EQ(s->battery_dv, 120);
  ASSERT_EQ(s->sonars.size(), 1u);
  EXPECT_EQ(s->sonars[0].number, 3);
  EXPECT_EQ(s->sonars[0].range_mm, 10000);
  EXPECT_EQ(s->battery_x10, 0);
  payload.insert(payload.end(), 40, 0x55);  // unknown newer fields are ignored
  EXPECT_TRUE(decodeSip(payload));
  payload[19] = 20;  // more sonars announced than bytes present
  payload.resize(30);
  EXPECT_FALSE(decodeSip(payload));
  EXPECT_FALSE(decodeSip(Bytes{0x32, 1, 2}));
}

TEST(P2osUnits, HeadingConversions) {
  EXPECT_EQ(headingFromRad(std::numbers::pi / 2), 1024);
  EXPECT_EQ(headingFromRad(-std::numbers::pi / 2), -1024);
  EXPECT_EQ(headingFromRad(2 * std::numbers::pi + 0.01), headingFromRad(0.01));
  EXPECT_NEAR(kAngleUnit_rad, 0.001534, 1e-6);
  EXPECT_DOUBLE_EQ(mmToM(1500), 1.5);
}

TEST(P2osUnwrap, FifteenBitWrapBothWays) {
  PositionUnwrapper x(15);
  EXPECT_EQ(x.update(32700), 32700);
  EXPECT_EQ(x.update(32767), 32767);
  EXPECT_EQ(x.update(10), 32768 + 10);  // wrapped forward
  EXPECT_EQ(x.update(32760), 32760);    // and back
  EXPECT_EQ(x.update(0x8000 | 32761), 32761);  // bit 15 is ignored at 15 bits
  PositionUnwrapper y(16);
  EXPECT_EQ(y.update(5), 5);
  EXPECT_EQ(y.update(65530), -6);
}

TEST(P2osHostile, OneBytePiecesRandomPiecesAndGarbage) {
  std::mt19937 rng(21);
  std::string stream = "WMS2\r" + asString(encodeSyncEcho(0));
  for (int i = 0; i < 50; ++i) {
    stream += "\xFA\x01garbage\xFA";  // a lone header byte and noise between packets
    stream += asString(encodeSip(sampleSip()));
  }
  for (const std::size_t max_piece : {1u, 9u, 300u}) {
    PacketDecoder decoder;
    std::size_t count = 0;
    for (const auto& piece : fragments(stream, max_piece, rng)) {
      for (const auto& p : decoder.feed(asBytes(piece))) {
        ++count;
        if (count > 1) {
          EXPECT_EQ(decodeSip(p), sampleSip());
        }
      }
      EXPECT_LT(decoder.bufferedBytes(), 3 + kMaxCount);
    }
    EXPECT_EQ(count, 51u);
  }
}

TEST(P2osHostile, OversizeCountAndTruncatedPacket) {
  const Bytes good = encodeCommand(command::kVel, 100);
  Bytes stream{0xFA, 0xFB, 0xFF, 1, 2, 3};                 // count above 200
  stream.insert(stream.end(), {0xFA, 0xFB, 0x02, 9});       // count below 3
  stream.insert(stream.end(), {0xFA, 0xFB, 0x06, 0x0B});    // truncated: the next packet follows
  stream.insert(stream.end(), good.begin(), good.end());
  PacketDecoder decoder;
  const auto payloads = decoder.feed(stream);
  ASSERT_EQ(payloads.size(), 1u);
  EXPECT_EQ(decodeClientCommand(payloads[0])->int_arg, 100);
  EXPECT_EQ(decoder.counters().malformed, 2u);
  EXPECT_EQ(decoder.counters().bad_checksum, 1u);  // the truncated one swallowed bytes and failed
}

TEST(P2osHostile, OnePercentCorruptionKeepsEveryIntactPacket) {
  std::mt19937 rng(22);
  std::string stream;
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  std::uniform_int_distribution<int> speed(-1200, 1200);
  std::vector<int> speeds;
  for (int i = 0; i < 5000; ++i) {
    speeds.push_back(speed(rng));
    const std::size_t begin = stream.size();
    stream += asString(i % 2 ? encodeCommand(command::kVel, speeds.back()) : encodeSip(sampleSip()));
    spans.emplace_back(begin, stream.size());
  }
  const auto corrupted = corrupt(stream, 0.01, rng);
  PacketDecoder decoder;
  std::vector<Bytes> payloads;
  for (const auto& piece : fragments(stream, 64, rng)) {
    for (auto& p : decoder.feed(asBytes(piece))) payloads.push_back(std::move(p));
  }
  std::size_t next = 0;
  int intact_count = 0;
  for (std::size_t i = 0; i < spans.size(); ++i) {
    if (!intact(corrupted, spans[i].first, spans[i].second)) continue;
    ++intact_count;
    const Bytes expected = i % 2 ? encodeCommand(command::kVel, speeds[i]) : encodeSip(sampleSip());
    const Bytes expected_payload(expected.begin() + 3, expected.end() - 2);
    while (next < payloads.size() && payloads[next] != expected_payload) ++next;
    ASSERT_LT(next, payloads.size()) << "intact packet " << i << " lost";
    ++next;
  }
  EXPECT_GT(intact_count, 2500);
  EXPECT_GT(decoder.counters().bad_checksum, 100u);
}

TEST(P2osHostile, RandomBytesNeverCrash) {
  std::mt19937 rng(23);
  PacketDecoder decoder;
  for (int i = 0; i < 20; ++i) {
    const std::string noise = randomBytes(100000, rng);
    for (const auto& p : decoder.feed(asBytes(noise))) {
      (void)decodeSip(p);
      (void)decodeClientCommand(p);
      (void)decodeSync2Echo(p);
    }
    ASSERT_LT(decoder.bufferedBytes(), 3 + kMaxCount);
  }
}

}  // namespace
}  // namespace slamr::p2os
