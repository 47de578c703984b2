// An insert that SQLite refuses must come back from append as an error naming the file and SQLite's reason,
// and the writer must go on: the message is read from the writer's own connection, not from a moved-from one.
#include <gtest/gtest.h>

#include "core/io/session/session_reader.h"
#include "core/io/session/testing/session_test_util.h"
#include "core/io/session/session_writer.h"
#include "core/io/session/sqlite_db.h"
#include "core/io/testing/test_files.h"

namespace slamr {
namespace {

// A trigger that aborts the insert of the measurement stamped time_s, as a full or broken disk would.
void refuseInsertsAtTime(const std::string& path, double time_s) {
  auto db = SqliteDb::open(path, SqliteOpen::ReadWrite);
  ASSERT_TRUE(db) << db.error().message;
  ASSERT_TRUE(db->exec("CREATE TRIGGER refuse BEFORE INSERT ON measurements WHEN NEW.time_s = " +
                       std::to_string(time_s) + " BEGIN SELECT RAISE(ABORT, 'insert refused by test'); END"));
}

TEST(SessionAppendError, RefusedInsertIsAnErrorNamingTheFileAndTheWriterGoesOn) {
  testing::TempDir dir;
  const std::string path = dir.file("s.slamr");
  const auto stream = testing::sampleStream(3);  // time_s = 100, 101, 102
  ASSERT_TRUE(SessionWriter::create(path));      // an empty session, closed cleanly
  refuseInsertsAtTime(path, 101.0);

  auto writer = SessionWriter::openExisting(path);
  ASSERT_TRUE(writer) << writer.error().message;
  ASSERT_TRUE((*writer)->append(stream[0]));
  auto refused = (*writer)->append(stream[1]);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, path + ": step: insert refused by test");
  ASSERT_TRUE((*writer)->append(stream[2]));
  ASSERT_TRUE((*writer)->close());

  auto data = SessionReader::open(path);
  ASSERT_TRUE(data) << data.error().message;
  ASSERT_EQ(data->measurements.size(), 2u);
  EXPECT_TRUE(testing::sameMeasurement(data->measurements[1], stream[2]));
}

}  // namespace
}  // namespace slamr
