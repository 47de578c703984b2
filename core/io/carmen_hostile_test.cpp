// The reader against files that are broken or not logs at all: it must refuse or skip, never crash,
// and never hand out a scan that breaks LaserScan's invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/io/carmen_reader.h"
#include "core/io/testing/test_files.h"

namespace slamr {
namespace {

using testing::CollectedLog;
using testing::TempDir;

const std::string kGoodLog =
    "# SLAMR-CARMEN 1\n"
    "PARAM robot_frontlaser_offset 0.0 nohost 0\n"
    "ODOM 0.000000 0.000000 -0.002458 0.000000 0.000000 0.000000 976052857.337284 nohost 0.000000\n"
    "FLASER 4 1.07 1.07 81.83 1.08 0.0 0.0 -0.002458 0.0 0.0 -0.002458 976052857.337530 nohost 0.000246\n"
    "RFID 0415D7C3A1 1 976052857.400000 nohost 0.062716\n"
    "ROBOTLASER1 0 -1.570796 3.141593 0.017453 81.900000 0.010000 0 2 10.970 11.150 0 0.220000 0.0 0.0 0.0 0.0 0.0 "
    "0.0 0.0 0.0 0.0 0.0 976052857.5 zoidberg2 0.2\n"
    "ODOM 0.100000 0.000000 -0.002458 0.000000 0.000000 0.000000 976052857.6 nohost 0.3\n";

// Everything a consumer relies on.
void expectSane(const Measurement& m) {
  if (const auto* scan = std::get_if<LaserScan>(&m)) {
    EXPECT_FALSE(scan->ranges_m.empty());
    for (float r : scan->ranges_m) EXPECT_TRUE(std::isfinite(r));
    EXPECT_TRUE(std::isfinite(scan->time_s));
    EXPECT_TRUE(std::isfinite(scan->angle_min_rad) && std::isfinite(scan->angle_increment_rad));
    EXPECT_GT(scan->range_max_m, 0.0f);
    EXPECT_TRUE(std::isfinite(scan->odometry_pose.x_m) && std::isfinite(scan->laser_offset.x_m));
  }
  EXPECT_TRUE(std::isfinite(measurementTime_s(m)));
}

TEST(CarmenHostile, EmptyFileIsRefused) {
  TempDir dir;
  auto reader = CarmenReader::open(dir.write("empty.clf", ""), {}, {});
  ASSERT_FALSE(reader);
  EXPECT_NE(reader.error().message.find("empty"), std::string::npos);
}

TEST(CarmenHostile, MissingFileAndDirectoryAreRefused) {
  TempDir dir;
  EXPECT_FALSE(CarmenReader::open(dir.file("nope.clf"), {}, {}));
  EXPECT_FALSE(CarmenReader::open(dir.file(""), {}, {}));
}

TEST(CarmenHostile, RandomBytesAreRefusedAsBinary) {
  TempDir dir;
  std::mt19937 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    std::string bytes(1000 + trial * 997, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
    auto reader = CarmenReader::open(dir.write("random.bin", bytes), {}, {});
    ASSERT_FALSE(reader);
    EXPECT_NE(reader.error().message.find("binary"), std::string::npos) << reader.error().message;
  }
}

TEST(CarmenHostile, TextThatIsNotALogIsRefused) {
  TempDir dir;
  std::string text;
  for (int i = 0; i < 300; ++i) text += "the quick brown fox " + std::to_string(i) + "\n";
  auto reader = CarmenReader::open(dir.write("prose.txt", text), {}, {});
  ASSERT_FALSE(reader);
  EXPECT_NE(reader.error().message.find("not a CARMEN log"), std::string::npos);
  EXPECT_FALSE(CarmenReader::open(dir.write("comments.clf", "# just\n# comments\n"), {}, {}));
}

TEST(CarmenHostile, LogWithoutScansFailsWholeRead) {
  TempDir dir;
  const std::string path = dir.write("odom_only.clf", "ODOM 0 0 0 0 0 0 1.0 h 0\nODOM 0 0 0 0 0 0 2.0 h 1\n");
  EXPECT_TRUE(CarmenReader::open(path, {}, {}));  // streaming is fine; there is simply no scan
  auto log = readCarmenLog(path, {}, {});
  ASSERT_FALSE(log);
  EXPECT_NE(log.error().message.find("no valid laser scan"), std::string::npos);
}

TEST(CarmenHostile, HugeBeamCountDoesNotAllocate) {
  TempDir dir;
  CollectedLog messages;
  const std::string log = "FLASER 2147483647 1 2 3\nFLASER 99999999999999999999 1\n" + kGoodLog;
  auto result = readCarmenLog(dir.write("huge.clf", log), {}, messages.sink());
  ASSERT_TRUE(result);
  EXPECT_EQ(result->stats.malformed, 2u);
  EXPECT_EQ(result->stats.scans(), 2u);
  EXPECT_TRUE(messages.anyContains("huge.clf:1:"));
  EXPECT_TRUE(messages.anyContains("huge.clf:2:"));
}

TEST(CarmenHostile, OverlongLineIsSkipped) {
  TempDir dir;
  CarmenReadOptions options;
  options.max_line_bytes = 4096;
  const std::string log = kGoodLog + "FLASER 5000 " + std::string(100000, '1') + "\n" + kGoodLog;
  auto result = readCarmenLog(dir.write("long.clf", log), options, {});
  ASSERT_TRUE(result);
  EXPECT_EQ(result->stats.malformed, 1u);
  EXPECT_EQ(result->stats.scans(), 4u);
}

TEST(CarmenHostile, TruncatedAtEveryByteNeverCrashes) {
  TempDir dir;
  for (std::size_t cut = 1; cut < kGoodLog.size(); cut += 3) {
    const std::string path = dir.write("cut.clf", kGoodLog.substr(0, cut));
    auto reader = CarmenReader::open(path, {}, {});
    if (!reader) continue;  // e.g. only the comment survived
    while (auto m = reader->next()) expectSane(*m);
    EXPECT_LE(reader->stats().scans(), 2u);
  }
}

TEST(CarmenHostile, RandomMutationsNeverCrashOrLeakGarbage) {
  TempDir dir;
  std::mt19937 rng(7);
  const std::string alphabet = "0123456789.-+eE naNinf\t#FLASERODOM\n";
  std::size_t total_malformed = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string log = kGoodLog + kGoodLog;
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % log.size();
      switch (rng() % 3) {
        case 0: log[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: log.erase(at, 1 + rng() % 12); break;
        default: log.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
      }
    }
    auto reader = CarmenReader::open(dir.write("mut.clf", log), {}, {});
    if (!reader) continue;
    while (auto m = reader->next()) expectSane(*m);
    total_malformed += reader->stats().malformed;
  }
  EXPECT_GT(total_malformed, 0u);  // the mutations did hit, and were caught
}

}  // namespace
}  // namespace slamr
