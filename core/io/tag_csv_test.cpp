#include "core/io/tag_csv.h"

#include <gtest/gtest.h>

namespace slamr {
namespace {

std::vector<std::string> collect;
const LogSink kLog = [](LogLevel, const std::string& m) { collect.push_back(m); };

TEST(TagCsv, RoundTripKeepsNamesWithCommasAndQuotes) {
  const std::vector<TagRecord> table = {
      {"0C000621A5", "planta", true, 1.25, -0.5, 3, 12.5, {}},
      {"1A00B3C4D5", "caja \"grande\", roja", false, 0, 0, 0, 0, {}},
      {"1A00B3C4D6", "", true, -2.0, 4.0, 1, 99.0, {}},
  };
  auto back = parseTagCsv(formatTagCsv(table), "t.csv", kLog);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, table);
  EXPECT_EQ((*back)[2].label(), "1A00B3C4D6");  // an unnamed tag shows its ID
}

TEST(TagCsv, BadRowIsReportedWithItsLineAndSkipped) {
  collect.clear();
  TagCsvStats stats;
  auto t = parseTagCsv("# slamr tags v1\nid,name,x_m,y_m,reads,last_seen_s\nAA,uno,1,2,3,4\nBB,dos,x,2\nCC,tres\n",
                       "t.csv", kLog, &stats);
  ASSERT_TRUE(t);
  ASSERT_EQ(t->size(), 2u);
  EXPECT_EQ((*t)[1].tag_id, "CC");
  EXPECT_EQ(stats.malformed, 1u);
  ASSERT_EQ(collect.size(), 1u);
  EXPECT_NE(collect[0].find("t.csv:4"), std::string::npos);
}

// A spreadsheet's "CSV UTF-8" (Excel, LibreOffice) starts with a byte-order mark and ends lines with CRLF.
TEST(TagCsv, ByteOrderMarkOfASpreadsheetIsNotPartOfTheFirstRow) {
  collect.clear();
  TagCsvStats stats;
  auto t = parseTagCsv("\xEF\xBB\xBFid,name\r\n0C000621A5,caj\xC3\xB3n\r\n", "excel.csv", kLog, &stats);
  ASSERT_TRUE(t);
  ASSERT_EQ(t->size(), 1u);
  EXPECT_EQ((*t)[0].tag_id, "0C000621A5");
  EXPECT_EQ((*t)[0].name, "caj\xC3\xB3n");
  EXPECT_EQ(stats.rows, 1u);
  // Before our own header too: the version line is still recognised.
  auto ours = parseTagCsv("\xEF\xBB\xBF# slamr tags v9\nAA,uno\n", "t.csv", kLog);
  EXPECT_FALSE(ours);
}

TEST(TagCsv, NewerVersionIsRefused) {
  EXPECT_FALSE(parseTagCsv("# slamr tags v9\nAA,uno\n", "t.csv", kLog));
}

TEST(TagCsv, ShortColumnLineOfAHandWrittenTableIsNotATag) {
  TagCsvStats stats;
  auto t = parseTagCsv("id,name\nAA,uno\n", "t.csv", kLog, &stats);
  ASSERT_TRUE(t);
  ASSERT_EQ(t->size(), 1u);
  EXPECT_EQ((*t)[0].tag_id, "AA");
  EXPECT_EQ(stats.rows, 1u);
}

TEST(TagCsv, HostileBytesNeverCrash) {
  std::string junk;
  for (int i = 0; i < 5000; ++i) junk += static_cast<char>((i * 7919) % 256);
  auto t = parseTagCsv(junk, "junk", nullptr);
  EXPECT_TRUE(t.has_value());  // nothing usable, but a table all the same
}

}  // namespace
}  // namespace slamr
