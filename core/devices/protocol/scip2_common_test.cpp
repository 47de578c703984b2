#include "core/devices/protocol/scip2_common.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace slamr::scip2 {
namespace {

TEST(Scip2Checksum, StatusLinesFromTheSpec) {
  EXPECT_EQ(checksum("00"), 'P');
  EXPECT_EQ(checksum("99"), 'b');
  EXPECT_EQ(withSum("0E"), "0Ee");
}

TEST(Scip2Checksum, ParameterLinesUseTheTextBeforeTheSemicolon) {
  EXPECT_EQ(checksum("DMIN:20"), '4');
  EXPECT_EQ(checksum("AMIN:44"), '7');
  EXPECT_TRUE(lineSumMatches("DMIN:20;4"));
  EXPECT_TRUE(lineSumMatches("AMIN:44;7"));
  EXPECT_FALSE(lineSumMatches("AMIN:45;7"));
  // The form with the ';' inside the sum is accepted too (some firmware computes it that way).
  EXPECT_TRUE(lineSumMatches(std::string("AMIN:44;") + checksum("AMIN:44;")));
  EXPECT_FALSE(lineSumMatches("P"));
  EXPECT_FALSE(lineSumMatches(""));
}

TEST(Scip2Encoding, GoldenValues) {
  EXPECT_EQ(encodeValue(1234, 2), "CB");
  EXPECT_EQ(encodeValue(5432, 3), "1Dh");
  EXPECT_EQ(encodeValue(16000000, 4), "m2@0");
  EXPECT_EQ(decodeValue("CB"), 1234u);
  EXPECT_EQ(decodeValue("1Dh"), 5432u);
  EXPECT_EQ(decodeValue("m2@0"), 16000000u);
  EXPECT_EQ(encodeValue(12345, 4), "030i");
}

TEST(Scip2Encoding, RejectsCharactersOutsideTheAlphabet) {
  EXPECT_FALSE(decodeValue(""));
  EXPECT_FALSE(decodeValue("/0"));   // 0x2F below '0'
  EXPECT_FALSE(decodeValue("0p"));   // 0x70 above 'o'
  EXPECT_FALSE(decodeValue("00000"));
  EXPECT_EQ(decodeValue("oo"), 4095u);
}

TEST(Scip2Encoding, RoundTripsEveryWidth) {
  for (int chars = 1; chars <= 4; ++chars) {
    const std::uint32_t max = (1u << (6 * chars)) - 1;
    for (std::uint32_t v : {0u, 1u, 19u, 20u, max / 3, max}) {
      EXPECT_EQ(decodeValue(encodeValue(v, chars)), v) << chars << " chars, value " << v;
    }
  }
}

TEST(Scip2Encoding, RangesAreClampedNotWrapped) {
  const std::uint32_t ranges[] = {5000, 100};
  EXPECT_EQ(encodeRanges(ranges, 2), "oo" + encodeValue(100, 2));
}

TEST(Scip2Ranges, ErrorCodesStayDistinguishable) {
  EXPECT_TRUE(isRangeError(0));
  EXPECT_TRUE(isRangeError(19));
  EXPECT_FALSE(isRangeError(20));
  // An error code is LaserScan's no return (0), never NaN: NaN is a bad value the estimator warns about.
  EXPECT_EQ(rangeToMeters(7), 0.0f);
  EXPECT_EQ(rangeToMeters(0), 0.0f);
  EXPECT_EQ(rangeToMeters(19), 0.0f);
  EXPECT_FLOAT_EQ(rangeToMeters(1500), 1.5f);
}

TEST(Scip2DataLines, FullUrg04lxScanIs31LinesOf64AndOneOf62) {
  std::vector<std::uint32_t> ranges(682, 1000);
  const std::string block = splitDataLines(encodeRanges(ranges, 3));
  std::vector<std::size_t> lengths;
  std::size_t start = 0;
  for (std::size_t pos = block.find('\n'); pos != std::string::npos; pos = block.find('\n', start)) {
    lengths.push_back(pos - start);
    EXPECT_TRUE(lineSumMatches(std::string_view(block).substr(start, pos - start)));
    start = pos + 1;
  }
  ASSERT_EQ(lengths.size(), 32u);
  for (std::size_t i = 0; i < 31; ++i) EXPECT_EQ(lengths[i], 65u);  // 64 + sum
  EXPECT_EQ(lengths[31], 63u);                                       // 62 + sum
}

TEST(Scip2Parameters, StepAngles) {
  const SensorParameters p = urg04lxParameters();
  EXPECT_DOUBLE_EQ(p.stepAngle_rad(384), 0.0);
  EXPECT_NEAR(p.stepAngle_rad(640), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(p.stepAngle_rad(44), -340 * 2 * std::numbers::pi / 1024, 1e-12);
}

TEST(Scip2ScanRequest, EchoAndParseRoundTrip) {
  ScanRequest md{ScanCommand::MD, 44, 725, 1, 0, 5};
  EXPECT_EQ(scanEcho(md), "MD0044072501005");
  EXPECT_EQ(parseScanRequest("MD0044072501005"), md);
  ScanRequest gs{ScanCommand::GS, 0, 768, 3, 0, 0};
  EXPECT_EQ(scanEcho(gs), "GS0000076803");
  EXPECT_EQ(parseScanRequest("GS0000076803"), gs);
  EXPECT_EQ(gs.valueCount(), 257);
}

TEST(Scip2ScanRequest, ErrorStatuses) {
  EXPECT_EQ(parseScanRequest("GD004400460").error(), "0C");
  EXPECT_EQ(parseScanRequest("GDx04400460 1").error(), "0C");
  EXPECT_EQ(parseScanRequest("GDx04400461").error(), "0C");
  EXPECT_EQ(parseScanRequest("GDx044004601").error(), "01");
  EXPECT_EQ(parseScanRequest("GD0044-04601").error(), "02");
  EXPECT_EQ(parseScanRequest("GD004400460a").error(), "03");
  EXPECT_EQ(parseScanRequest("MD00440046010x1").error(), "07");
  EXPECT_EQ(parseScanRequest("MD0044004601x01").error(), "06");
  EXPECT_EQ(parseScanRequest("XX0044004601").error(), "0E");
  const SensorParameters p = urg04lxParameters();
  EXPECT_EQ(validateScanRange({ScanCommand::GD, 44, 726, 1}, p), "04");
  EXPECT_EQ(validateScanRange({ScanCommand::GD, 43, 100, 1}, p), "04");
  EXPECT_EQ(validateScanRange({ScanCommand::GD, 100, 99, 1}, p), "05");
  EXPECT_EQ(validateScanRange({ScanCommand::GD, 44, 725, 1}, p), "");
}

std::vector<std::string> splitAll(std::string_view bytes) {
  LineSplitter splitter;
  std::vector<LineSplitter::Event> events;
  splitter.feed(bytes, events);
  std::vector<std::string> lines;
  for (const auto& e : events) lines.push_back(e.overlong ? "<overlong>" : e.line);
  return lines;
}

TEST(Scip2LineSplitter, AcceptsLfCrAndCrlf) {
  const std::vector<std::string> expected{"a", "b", "", "c", ""};
  EXPECT_EQ(splitAll("a\nb\n\nc\n\n"), expected);
  EXPECT_EQ(splitAll("a\rb\r\rc\r\r"), expected);
  EXPECT_EQ(splitAll("a\r\nb\r\n\r\nc\r\n\r\n"), expected);
}

TEST(Scip2LineSplitter, CrlfSplitAcrossFeedsIsOneEnding) {
  LineSplitter splitter;
  std::vector<LineSplitter::Event> events;
  splitter.feed("abc\r", events);
  splitter.feed("\ndef\n", events);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].line, "def");
}

TEST(Scip2LineSplitter, OverlongLineIsDroppedWithBoundedMemory) {
  LineSplitter splitter;
  std::vector<LineSplitter::Event> events;
  const std::string chunk(4096, 'A');
  for (int i = 0; i < 256; ++i) {  // 1 MiB without a terminator
    splitter.feed(chunk, events);
    ASSERT_LE(splitter.bufferedBytes(), kMaxLineLength);
  }
  EXPECT_TRUE(events.empty());
  splitter.feed("\nok\n", events);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_TRUE(events[0].overlong);
  EXPECT_EQ(events[0].dropped, 256u * 4096u);
  EXPECT_EQ(events[1].line, "ok");
}

}  // namespace
}  // namespace slamr::scip2
