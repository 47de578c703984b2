// SCIP 2.0 under hostile input: fragmentation, garbage, corruption, random bytes, endless lines.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/devices/protocol/testing/protocol_test_support.h"
#include "core/devices/protocol/scip2_device.h"
#include "core/devices/protocol/scip2_host.h"

namespace slamr::scip2 {
namespace {

using protocol::testing::corrupt;
using protocol::testing::fragments;
using protocol::testing::intact;
using protocol::testing::randomBytes;

struct Stream {
  std::string bytes;
  std::vector<std::pair<std::size_t, std::size_t>> spans;  // [begin, end) of each reply
  std::vector<std::uint32_t> timestamps;                   // identifies each scan reply
};

// `n` MD scans of random width (1..max_steps steps from step 44, error codes included), each with a
// distinct timestamp.
Stream scanStream(int n, std::mt19937& rng, int max_steps = 682) {
  std::uniform_int_distribution<std::uint32_t> range(0, 5600);
  std::uniform_int_distribution<int> steps(1, max_steps);
  Stream s;
  for (int i = 0; i < n; ++i) {
    const int k = max_steps == 682 ? 682 : steps(rng);
    std::vector<std::uint32_t> ranges(static_cast<std::size_t>(k));
    for (auto& r : ranges) r = range(rng);
    const auto t = static_cast<std::uint32_t>(1000 + i * 100);
    const ScanRequest request{ScanCommand::MD, 44, 44 + k - 1, 1, 0, 0};
    const std::size_t begin = s.bytes.size();
    s.bytes += replyScan(scanEcho(request), "99", ScanCommand::MD, t, ranges);
    s.spans.emplace_back(begin, s.bytes.size());
    s.timestamps.push_back(t);
  }
  return s;
}

std::vector<Reply> feedPieces(HostParser& parser, std::string_view bytes, std::size_t max_piece,
                              std::mt19937& rng) {
  std::vector<Reply> all;
  for (const auto& piece : fragments(bytes, max_piece, rng)) {
    for (auto& r : parser.feed(piece)) all.push_back(std::move(r));
    EXPECT_LE(parser.bufferedBytes(), HostParser::kMaxReplyLines * (kMaxLineLength + 1) + kMaxLineLength);
  }
  return all;
}

TEST(Scip2Hostile, EveryReplyInOneBytePiecesAndRandomPieces) {
  std::mt19937 rng(1);
  const std::vector<std::uint32_t> ranges(682, 2500);
  const std::string stream = replyStatus("QT", "00") + replyVersion("VV", {"a", "b", "c", "d", "e"}) +
                             replyParameters("PP", urg04lxParameters()) + replyStatusInfo("II", {}) +
                             replyTimestamp("TM1", 5) + replyStatus("MD0044072501000", "00") +
                             replyScan("MD0044072501000", "99", ScanCommand::MD, 9, ranges) +
                             "SCIP2.0\n0\n\n";
  for (const std::size_t max_piece : {1u, 7u, 100u}) {
    HostParser parser;
    const auto replies = feedPieces(parser, stream, max_piece, rng);
    ASSERT_EQ(replies.size(), 8u) << "pieces up to " << max_piece;
    EXPECT_EQ(parseScan(replies[6])->ranges_mm, ranges);
    EXPECT_EQ(parser.counters().good, 8u);
    EXPECT_EQ(parser.counters().skipped_bytes, 0u);
  }
}

TEST(Scip2Hostile, GarbageBeforeAndBetweenReplies) {
  std::mt19937 rng(2);
  Stream s = scanStream(3, rng);
  // Garbage with and without terminators before, between and after the replies.
  const std::string garbage = "\x01\xff junk\nmore junk\r\n";
  std::string stream = garbage + "xx\n\n";
  for (std::size_t i = 0; i < s.spans.size(); ++i) {
    stream += s.bytes.substr(s.spans[i].first, s.spans[i].second - s.spans[i].first);
    stream += i == 0 ? "\n\n\n" : garbage + "\n";
  }
  HostParser parser;
  const auto replies = feedPieces(parser, stream, 13, rng);
  ASSERT_EQ(replies.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(parseScan(replies[i])->timestamp_ms, s.timestamps[i]);
  EXPECT_GT(parser.counters().skipped_bytes, 0u);
}

TEST(Scip2Hostile, OnePercentCorruptionKeepsEveryIntactReply) {
  std::mt19937 rng(3);
  Stream s = scanStream(2000, rng, 40);  // short replies, so that many survive 1 % corruption
  std::string bytes = s.bytes;
  const auto corrupted = corrupt(bytes, 0.01, rng);
  ASSERT_FALSE(corrupted.empty());

  HostParser parser;
  std::map<std::uint32_t, Scan> decoded;
  for (const auto& reply : feedPieces(parser, bytes, 64, rng)) {
    if (auto scan = parseScan(reply)) decoded.emplace(scan->timestamp_ms, std::move(*scan));
  }
  int intact_count = 0;
  for (std::size_t i = 0; i < s.spans.size(); ++i) {
    // Intact: its own bytes and the previous reply's final LF LF are untouched.
    const std::size_t begin = s.spans[i].first >= 2 ? s.spans[i].first - 2 : 0;
    if (!intact(corrupted, begin, s.spans[i].second)) continue;
    ++intact_count;
    EXPECT_TRUE(decoded.contains(s.timestamps[i])) << "intact reply " << i << " lost";
  }
  EXPECT_GT(intact_count, 200);
  EXPECT_LT(intact_count, 1800);  // and many were damaged
  EXPECT_GT(parser.counters().bad_checksum, 0u);
}

TEST(Scip2Hostile, TruncatedReplyThenAGoodOne) {
  std::mt19937 rng(4);
  Stream s = scanStream(2, rng);
  const std::string first = s.bytes.substr(0, s.spans[0].second - 100);  // cut inside a data line
  HostParser parser;
  const auto replies = parser.feed(first + s.bytes.substr(s.spans[1].first));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(parseScan(replies[0])->timestamp_ms, s.timestamps[1]);
}

TEST(Scip2Hostile, RandomBytesNeverCrashAndStayBounded) {
  std::mt19937 rng(5);
  HostParser host;
  DeviceParser device;
  for (int round = 0; round < 20; ++round) {
    const std::string noise = randomBytes(50000, rng);
    for (const auto& piece : fragments(noise, 300, rng)) {
      for (const auto& r : host.feed(piece)) (void)parseScan(r);
      (void)device.feed(piece);
      ASSERT_LE(host.bufferedBytes(), HostParser::kMaxReplyLines * (kMaxLineLength + 1) + kMaxLineLength);
    }
  }
  // Still works afterwards.
  host.feed("\n\n");
  const auto replies = host.feed("GD0044004601\n00P\n030il\n0?X0O@1GP>\n\n");
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_TRUE(parseScan(replies[0]));
}

TEST(Scip2Hostile, EndlessLineAndEndlessReply) {
  HostParser parser;
  const std::string chunk(10000, '5');
  for (int i = 0; i < 100; ++i) {
    EXPECT_TRUE(parser.feed(chunk).empty());
    ASSERT_LE(parser.bufferedBytes(), kMaxLineLength);
  }
  // Many short lines and never an empty one: the reply is dropped at the line bound.
  for (int i = 0; i < 1000; ++i) EXPECT_TRUE(parser.feed("abcdef\n").empty());
  EXPECT_LE(parser.bufferedBytes(), HostParser::kMaxReplyLines * 8);
  EXPECT_GE(parser.counters().overflows, 2u);
  const auto replies = parser.feed("\nGD0044004601\n00P\n030il\n0?X0O@1GP>\n\n");
  ASSERT_EQ(replies.size(), 1u);

  DeviceParser device;
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(device.feed(chunk).empty());
  const auto commands = device.feed("\nQT\n");
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(device.counters().overflows, 1u);
}

TEST(Scip2Hostile, DeviceCommandsInOneBytePieces) {
  std::mt19937 rng(6);
  const std::string stream = "\nQT\r\nGD0044072501;a\rMD0044072501000\nBM\n";
  DeviceParser parser;
  std::vector<Command> commands;
  for (const auto& piece : fragments(stream, 1, rng)) {
    for (auto& c : parser.feed(piece)) commands.push_back(std::move(c));
  }
  ASSERT_EQ(commands.size(), 4u);
  EXPECT_EQ(commands[1].tag, "a");
  EXPECT_EQ(commands[2].scan.command, ScanCommand::MD);
}

}  // namespace
}  // namespace slamr::scip2
