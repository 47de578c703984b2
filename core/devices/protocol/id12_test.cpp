#include "core/devices/protocol/id12.h"

#include <gtest/gtest.h>

#include <random>

#include "core/devices/protocol/testing/protocol_test_support.h"

namespace slamr::id12 {
namespace {

using protocol::testing::corrupt;
using protocol::testing::fragments;
using protocol::testing::intact;
using protocol::testing::randomBytes;

const std::string kGolden = std::string("\x02") + "0C000621A58E\r\n\x03";

TEST(Id12, DatasheetChecksum) {
  EXPECT_EQ(checksum("0C000621A5"), 0x8E);
  EXPECT_EQ(checksum("0c000621a5"), 0x8E);
  EXPECT_FALSE(checksum("0C000621A"));
  EXPECT_FALSE(checksum("0C000621AG"));
}

TEST(Id12, EncodeGoldenFrame) {
  const auto frame = encodeFrame("0C000621A5");
  ASSERT_TRUE(frame);
  EXPECT_EQ(*frame, kGolden);
  EXPECT_EQ(frame->size(), kFrameBytes);
  EXPECT_EQ(*encodeFrame("0c000621a5"), kGolden);
  EXPECT_FALSE(encodeFrame("12345"));
}

TEST(Id12, DecodeGoldenFrame) {
  Decoder decoder;
  const auto frames = decoder.feed(kGolden);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].tag_id, "0C000621A5");
  EXPECT_TRUE(frames[0].ok);
  EXPECT_EQ(decoder.counters().good, 1u);
  EXPECT_EQ(decoder.counters().skipped_bytes, 0u);
}

TEST(Id12, FramesWithoutCrLfOrWithOnlyOneAreAccepted) {
  Decoder decoder;
  const auto frames = decoder.feed(std::string("\x02") + "0C000621A58E\x03" + "\x02" + "0C000621A58E\r\x03" +
                                   "\x02" + "0c000621a58e\n\x03");
  ASSERT_EQ(frames.size(), 3u);
  for (const auto& f : frames) {
    EXPECT_TRUE(f.ok);
    EXPECT_EQ(f.tag_id, "0C000621A5");
  }
}

TEST(Id12, BadChecksumIsReportedAndCounted) {
  Decoder decoder;
  const auto frames = decoder.feed(std::string("\x02") + "0C000621A58F\r\n\x03" + kGolden);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_FALSE(frames[0].ok);
  EXPECT_TRUE(frames[1].ok);
  EXPECT_EQ(decoder.counters().bad_checksum, 1u);
  EXPECT_EQ(decoder.counters().good, 1u);
}

TEST(Id12, OneBytePiecesAndGarbage) {
  std::mt19937 rng(11);
  const std::string stream = "noise\r\n\x03" + kGolden + "\x02" + "12" + kGolden + "zz" + *encodeFrame("4400ABCDEF");
  for (const std::size_t max_piece : {1u, 5u}) {
    Decoder decoder;
    std::vector<TagFrame> frames;
    for (const auto& piece : fragments(stream, max_piece, rng)) {
      for (auto& f : decoder.feed(piece)) frames.push_back(std::move(f));
      EXPECT_LE(decoder.bufferedBytes(), 14u);
    }
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames[2].tag_id, "4400ABCDEF");
    EXPECT_EQ(decoder.counters().malformed, 1u);  // the frame cut short by the next STX
    EXPECT_GT(decoder.counters().skipped_bytes, 8u);
  }
}

TEST(Id12, TruncatedAndBrokenFrames) {
  Decoder decoder;
  EXPECT_TRUE(decoder.feed(std::string("\x02") + "0C0006").empty());
  EXPECT_TRUE(decoder.feed("\r").empty());  // CR inside the hex part breaks the frame
  EXPECT_TRUE(decoder.feed(std::string("\x02") + "0C000621A58E\r\r\x03").empty());
  EXPECT_EQ(decoder.counters().malformed, 2u);
  EXPECT_EQ(decoder.feed(kGolden).size(), 1u);
}

TEST(Id12, OnePercentCorruptionKeepsEveryIntactFrame) {
  std::mt19937 rng(12);
  std::string stream;
  std::vector<std::pair<std::size_t, std::string>> sent;
  std::uniform_int_distribution<int> hex(0, 15);
  for (int i = 0; i < 3000; ++i) {
    std::string id;
    for (int k = 0; k < 10; ++k) id.push_back("0123456789ABCDEF"[hex(rng)]);
    sent.emplace_back(stream.size(), id);
    stream += *encodeFrame(id);
  }
  const auto corrupted = corrupt(stream, 0.01, rng);
  Decoder decoder;
  std::vector<TagFrame> frames;
  for (const auto& piece : fragments(stream, 50, rng)) {
    for (auto& f : decoder.feed(piece)) frames.push_back(std::move(f));
  }
  std::size_t next = 0;
  int intact_count = 0;
  for (const auto& [begin, id] : sent) {
    if (!intact(corrupted, begin, begin + kFrameBytes)) continue;
    ++intact_count;
    // Frames come out in order: find this one after the previous match.
    while (next < frames.size() && !(frames[next].ok && frames[next].tag_id == id)) ++next;
    ASSERT_LT(next, frames.size()) << "intact frame " << id << " lost";
  }
  EXPECT_GT(intact_count, 2000);
  EXPECT_GT(decoder.counters().bad_checksum + decoder.counters().malformed, 100u);
}

TEST(Id12, RandomBytesNeverCrash) {
  std::mt19937 rng(13);
  Decoder decoder;
  for (int i = 0; i < 20; ++i) {
    for (const auto& f : decoder.feed(randomBytes(50000, rng))) EXPECT_EQ(f.tag_id.size(), kTagChars);
    ASSERT_LE(decoder.bufferedBytes(), 14u);
  }
  decoder.reset();
  EXPECT_EQ(decoder.feed(kGolden).size(), 1u);
}

}  // namespace
}  // namespace slamr::id12

#include "core/devices/protocol/id12_reread_filter.h"

namespace slamr::id12 {
namespace {

TEST(Id12RereadFilter, RepeatsWithinTheHoldAreRereads) {
  RereadFilter filter(0.5);
  EXPECT_FALSE(filter.isReread("0C000621A5", 10.0));
  EXPECT_TRUE(filter.isReread("0C000621A5", 10.2));
  EXPECT_TRUE(filter.isReread("0C000621A5", 10.6));  // the hold runs from the previous read
  EXPECT_FALSE(filter.isReread("4400ABCDEF", 10.7));  // another tag
  EXPECT_FALSE(filter.isReread("0C000621A5", 10.8));  // back to the first: a new sighting
  EXPECT_FALSE(filter.isReread("0C000621A5", 12.0));  // left the field and came back
  EXPECT_FALSE(filter.isReread("0C000621A5", 11.0));  // clock went backwards: not a repeat
}

}  // namespace
}  // namespace slamr::id12
