#include "core/devices/protocol/scip2_device.h"

#include <gtest/gtest.h>

#include "core/devices/protocol/scip2_host.h"

namespace slamr::scip2 {
namespace {

Command parse(std::string_view line) { return parseCommandLine(line, urg04lxParameters()); }

TEST(Scip2DeviceReplies, WorkedExampleIsByteExact) {
  const std::uint32_t ranges[] = {1000, 2000, 5600};
  EXPECT_EQ(replyScan("GD0044004601", "00", ScanCommand::GD, 12345, ranges),
            "GD0044004601\n00P\n030il\n0?X0O@1GP>\n\n");
}

TEST(Scip2DeviceReplies, StatusForms) {
  EXPECT_EQ(replyStatus("QT", "00"), "QT\n00P\n\n");
  EXPECT_EQ(replyStatus("SCIP2.0", "0E"), "SCIP2.0\n0Ee\n\n");
  EXPECT_EQ(replyStatus("SCIP2.0", "0"), "SCIP2.0\n0\n\n");  // SCIP 1.1: no sum
}

TEST(Scip2DeviceReplies, ParameterLinesUseTheSemicolonSumForm) {
  const std::string pp = replyParameters("PP", urg04lxParameters());
  EXPECT_NE(pp.find("\nDMIN:20;4\n"), std::string::npos);
  EXPECT_NE(pp.find("\nAMIN:44;7\n"), std::string::npos);
  EXPECT_TRUE(pp.starts_with("PP\n00P\nMODL:"));
  EXPECT_TRUE(pp.ends_with("\n\n"));
}

TEST(Scip2DeviceParser, EveryCommand) {
  EXPECT_EQ(parse("SCIP2.0").type, CommandType::Scip20);
  EXPECT_EQ(parse("VV").type, CommandType::Version);
  EXPECT_EQ(parse("PP").type, CommandType::Parameters);
  EXPECT_EQ(parse("II").type, CommandType::Status);
  EXPECT_EQ(parse("BM").type, CommandType::LaserOn);
  EXPECT_EQ(parse("QT").type, CommandType::LaserOff);
  EXPECT_EQ(parse("RS").type, CommandType::Reset);
  const Command gd = parse("GD0044004601");
  EXPECT_EQ(gd.type, CommandType::Scan);
  EXPECT_TRUE(gd.ok());
  EXPECT_EQ(gd.scan, (ScanRequest{ScanCommand::GD, 44, 46, 1, 0, 0}));
  const Command md = parse("MD0044072502903;abc");
  EXPECT_TRUE(md.ok()) << md.error;
  EXPECT_EQ(md.scan, (ScanRequest{ScanCommand::MD, 44, 725, 2, 9, 3}));
  EXPECT_EQ(md.tag, "abc");
  EXPECT_EQ(md.echo, "MD0044072502903;abc");
  const Command ss = parse("SS115200");
  EXPECT_EQ(ss.type, CommandType::BitRate);
  EXPECT_EQ(ss.bit_rate, 115200);
  const Command cr = parse("CR05");
  EXPECT_EQ(cr.type, CommandType::MotorSpeed);
  EXPECT_EQ(cr.motor_speed, 5);
  for (int mode = 0; mode <= 2; ++mode) {
    const Command tm = parse("TM" + std::to_string(mode));
    EXPECT_EQ(tm.type, CommandType::TimeSync);
    EXPECT_TRUE(tm.ok());
    EXPECT_EQ(tm.time_mode, mode);
  }
}

TEST(Scip2DeviceParser, ErrorStatuses) {
  EXPECT_EQ(parse("GD0044072601").error, "04");  // end past AMAX
  EXPECT_EQ(parse("GD0300020001").error, "05");  // end before start
  EXPECT_EQ(parse("GD00440046").error, "0C");
  EXPECT_EQ(parse("GDabcd004601").error, "01");
  EXPECT_EQ(parse("ME0044072501000").error, "0E");  // not on the URG-04LX
  EXPECT_EQ(parse("ND").error, "0E");
  EXPECT_EQ(parse("VV1").error, "0C");
  EXPECT_EQ(parse("SS123456").error, "01");
  EXPECT_EQ(parse("SS12").error, "0C");
  EXPECT_EQ(parse("TM3").error, "01");
  EXPECT_EQ(parse("BM;0123456789abcdefg").error, "0G");
  EXPECT_EQ(parse("GS0100020002;ab\xE3").error, "0G") << "a tag the host cannot read back (fuzz finding F1)";
  EXPECT_TRUE(parse("GS0100020002;a b").ok()) << "a blank is printable";
  EXPECT_EQ(parse("x").type, CommandType::Unknown);
}

TEST(Scip2DeviceParser, LineEndingsAndEmptyLines) {
  DeviceParser parser;
  const auto commands = parser.feed("\nQT\n\rBM\rVV\r\nPP\r\n\r\n\n");
  ASSERT_EQ(commands.size(), 4u);
  EXPECT_EQ(commands[0].type, CommandType::LaserOff);
  EXPECT_EQ(commands[1].type, CommandType::LaserOn);
  EXPECT_EQ(commands[2].type, CommandType::Version);
  EXPECT_EQ(commands[3].type, CommandType::Parameters);
  EXPECT_EQ(parser.counters().good, 4u);
}

TEST(Scip2DeviceParser, CountsMalformedCommands) {
  DeviceParser parser;
  const auto commands = parser.feed("GD9999999901\nQT\n");
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_FALSE(commands[0].ok());
  EXPECT_EQ(parser.counters().malformed, 1u);
  EXPECT_EQ(parser.counters().good, 1u);
}

TEST(Scip2DeviceParser, HostCommandsRoundTrip) {
  DeviceParser parser;
  const std::string all = commandScip20() + commandVersion() + commandParameters() + commandStatus() +
                          commandLaserOn() + commandLaserOff() + commandReset() +
                          commandScan({ScanCommand::GS, 100, 200, 5}) +
                          commandScan({ScanCommand::MD, 44, 725, 1, 1, 0}, "tag") +
                          commandBitRate(57600) + commandMotorSpeed(99) + commandTimeSync(2);
  const auto commands = parser.feed(all);
  ASSERT_EQ(commands.size(), 12u);
  for (const auto& c : commands) EXPECT_TRUE(c.ok()) << c.echo << " -> " << c.error;
  EXPECT_EQ(commands[7].scan, (ScanRequest{ScanCommand::GS, 100, 200, 5, 0, 0}));
  EXPECT_EQ(commands[8].tag, "tag");
  EXPECT_EQ(commands[9].bit_rate, 57600);
  EXPECT_EQ(commands[10].motor_speed, 99);
}

TEST(Scip2DeviceReplies, EveryReplyParsesOnTheHost) {
  const std::vector<std::uint32_t> ranges(682, 1234);
  std::vector<std::uint32_t> short_ranges(341, 4095);
  const std::string stream =
      replyStatus("BM", "00") + replyVersion("VV", {"v", "p", "f", "SCIP 2.0", "s"}) +
      replyParameters("PP", urg04lxParameters()) + replyStatusInfo("II", {}) + replyTimestamp("TM1", 42) +
      replyScan("GD0044072501", "00", ScanCommand::GD, 77, ranges) +
      replyScan("GS0044072502", "00", ScanCommand::GS, 78, short_ranges);
  HostParser host;
  const auto replies = host.feed(stream);
  ASSERT_EQ(replies.size(), 7u);
  EXPECT_EQ(host.counters().bad_checksum, 0u);
  EXPECT_EQ(host.counters().skipped_bytes, 0u);
  EXPECT_TRUE(parseVersion(replies[1]));
  EXPECT_TRUE(parseParameters(replies[2]));
  EXPECT_TRUE(parseStatusInfo(replies[3]));
  EXPECT_EQ(parseTimestamp(replies[4]), 42u);
  EXPECT_EQ(parseScan(replies[5])->ranges_mm, ranges);
  EXPECT_EQ(parseScan(replies[6])->ranges_mm, short_ranges);
}

}  // namespace
}  // namespace slamr::scip2
