// The gate every open goes through: newer versions, foreign and garbage files are refused with a clear message.
#include <gtest/gtest.h>

#include "core/io/session/session_reader.h"
#include "core/io/session/session_schema.h"
#include "core/io/session/session_writer.h"
#include "core/io/testing/test_files.h"

namespace slamr {
namespace {

std::string closedSession(const testing::TempDir& dir) {
  const std::string path = dir.file("s.slamr");
  auto writer = SessionWriter::create(path);
  EXPECT_TRUE(writer);
  EXPECT_TRUE((*writer)->append(TagRead{1.0, "04AA", false}));
  EXPECT_TRUE((*writer)->close());
  return path;
}

void setMeta(const std::string& path, const std::string& key, const std::string& value) {
  auto db = SqliteDb::open(path, SqliteOpen::ReadWrite);
  ASSERT_TRUE(db);
  ASSERT_TRUE(writeMeta(*db, key, value));
}

// The file as an older version wrote it: without the tables that version lacked.
void makeOlderVersion(const std::string& path, const char* drop_tables_sql, const std::string& version) {
  auto db = SqliteDb::open(path, SqliteOpen::ReadWrite);
  ASSERT_TRUE(db);
  ASSERT_TRUE(db->exec(drop_tables_sql));
  ASSERT_TRUE(writeMeta(*db, "format_version", version));
}

TEST(SessionVersion, NewerFormatIsRefusedByReaderWriterAndRecoveryCheck) {
  testing::TempDir dir;
  const std::string path = closedSession(dir);
  setMeta(path, "format_version", std::to_string(kSessionFormatVersion + 1));
  auto data = SessionReader::open(path);
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().message.find("newer"), std::string::npos) << data.error().message;
  EXPECT_NE(data.error().message.find(path), std::string::npos);
  EXPECT_FALSE(SessionWriter::openExisting(path));
  EXPECT_FALSE(needsRecovery(path));
  // Refused, not touched: the version is still the newer one.
  auto db = SqliteDb::open(path, SqliteOpen::ReadOnly);
  ASSERT_TRUE(db);
  EXPECT_EQ(*readMeta(*db, "format_version"), std::to_string(kSessionFormatVersion + 1));
}

TEST(SessionVersion, MetaHoldsVersionAndApplication) {
  testing::TempDir dir;
  const std::string path = closedSession(dir);
  auto db = SqliteDb::open(path, SqliteOpen::ReadOnly);
  ASSERT_TRUE(db);
  EXPECT_EQ(*readMeta(*db, "format_version"), std::to_string(kSessionFormatVersion));
  EXPECT_EQ(*readMeta(*db, "application"), kSessionApplication);
  EXPECT_EQ(*checkSession(*db), kSessionFormatVersion);
}

TEST(SessionVersion, OtherApplicationsFileIsRefused) {
  testing::TempDir dir;
  const std::string path = closedSession(dir);
  setMeta(path, "application", "someone-else");
  auto data = SessionReader::open(path);
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().message.find("someone-else"), std::string::npos);
}

TEST(SessionVersion, NonsenseVersionIsRefused) {
  testing::TempDir dir;
  const std::string path = closedSession(dir);
  setMeta(path, "format_version", "banana");
  auto data = SessionReader::open(path);
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().message.find("banana"), std::string::npos);
}

TEST(SessionVersion, CurrentVersionNeedsNoMigration) {
  testing::TempDir dir;
  auto db = SqliteDb::open(closedSession(dir), SqliteOpen::ReadWrite);
  ASSERT_TRUE(db);
  EXPECT_TRUE(migrateSession(*db, kSessionFormatVersion));
}

// A version 1 file (no tag_moves table) is migrated when opened for writing: its tags come back with no moves,
// and moves written afterwards are kept.
TEST(SessionVersion, Version1IsMigratedToTagMoves) {
  testing::TempDir dir;
  const std::string path = closedSession(dir);
  makeOlderVersion(path, "DROP TABLE tag_moves; DROP TABLE relocalisations", "1");
  {
    auto as_it_is = SessionReader::open(path);  // a reader reads a v1 file as it is, never migrating it
    ASSERT_TRUE(as_it_is) << as_it_is.error().message;
    EXPECT_EQ(as_it_is->format_version, 1);
    EXPECT_EQ(as_it_is->measurements.size(), 1u);
  }
  {
    auto writer = SessionWriter::openExisting(path);
    ASSERT_TRUE(writer) << writer.error().message;
    ASSERT_TRUE((*writer)->setTags({{"04AA", "pot", true, 1.0, 2.0, 2, 3.0, {{2.0, 0.0, 2.0, 1.0, 2.0}}}}));
    ASSERT_TRUE((*writer)->close());
  }
  auto data = SessionReader::open(path);
  ASSERT_TRUE(data) << data.error().message;
  EXPECT_EQ(data->format_version, kSessionFormatVersion);
  EXPECT_TRUE(data->relocalisations.empty());
  ASSERT_EQ(data->tags.size(), 1u);
  ASSERT_EQ(data->tags[0].moves.size(), 1u);
  EXPECT_DOUBLE_EQ(data->tags[0].moves[0].distance_m(), 1.0);
}

// A version 2 file (no relocalisations table) never continued a run in its map: migrated, it has none, and a
// relocalisation written afterwards comes back.
TEST(SessionVersion, Version2IsMigratedToRelocalisations) {
  testing::TempDir dir;
  const std::string path = closedSession(dir);
  makeOlderVersion(path, "DROP TABLE relocalisations", "2");
  {
    auto as_it_is = SessionReader::open(path);  // read as it is: no relocalisations, the file still v2
    ASSERT_TRUE(as_it_is) << as_it_is.error().message;
    EXPECT_EQ(as_it_is->format_version, 2);
    EXPECT_TRUE(as_it_is->relocalisations.empty());
    auto db = SqliteDb::open(path, SqliteOpen::ReadWrite);
    ASSERT_TRUE(db);
    EXPECT_EQ(*readMeta(*db, "format_version"), "2");
  }
  {
    auto writer = SessionWriter::openExisting(path);
    ASSERT_TRUE(writer) << writer.error().message;
    auto migrated = SessionReader::open(path);
    ASSERT_TRUE(migrated) << migrated.error().message;
    EXPECT_TRUE(migrated->relocalisations.empty());
    EXPECT_EQ(migrated->measurements.size(), 1u);
    ASSERT_TRUE((*writer)->addRelocalisation({1, 0.25, Pose2D{1.5, -2.0, 0.5}, 0.8, std::nullopt}));
    ASSERT_TRUE((*writer)->close());
  }
  auto data = SessionReader::open(path);
  ASSERT_TRUE(data) << data.error().message;
  EXPECT_EQ(data->format_version, kSessionFormatVersion);
  ASSERT_EQ(data->relocalisations.size(), 1u);
  EXPECT_EQ(data->relocalisations[0].first_measurement, 1u);
  EXPECT_DOUBLE_EQ(data->relocalisations[0].start_map.y_m, -2.0);
}

// A version 3 file's relocalisations do not say where their runs began: read as it is, or migrated, the run start
// is unknown (a rebuild then takes first_measurement); a record written after the migration keeps its own.
TEST(SessionVersion, Version3IsMigratedToRunFirstMeasurement) {
  testing::TempDir dir;
  const std::string path = closedSession(dir);
  {
    auto writer = SessionWriter::openExisting(path);
    ASSERT_TRUE(writer) << writer.error().message;
    ASSERT_TRUE((*writer)->addRelocalisation({1, 0.25, Pose2D{1.5, -2.0, 0.5}, 0.8, std::nullopt}));
    ASSERT_TRUE((*writer)->close());
  }
  makeOlderVersion(path, "ALTER TABLE relocalisations DROP COLUMN run_first_measurement", "3");
  {
    auto as_it_is = SessionReader::open(path);
    ASSERT_TRUE(as_it_is) << as_it_is.error().message;
    EXPECT_EQ(as_it_is->format_version, 3);
    ASSERT_EQ(as_it_is->relocalisations.size(), 1u);
    EXPECT_EQ(as_it_is->relocalisations[0].first_measurement, 1u);
    EXPECT_FALSE(as_it_is->relocalisations[0].run_first_measurement);
    EXPECT_EQ(as_it_is->relocalisations[0].runStart(), 1u);
  }
  {
    auto writer = SessionWriter::openExisting(path);
    ASSERT_TRUE(writer) << writer.error().message;
    ASSERT_TRUE((*writer)->addRelocalisation({5, 2.5, Pose2D{0.5, 1.0, -0.5}, 0.9, 3}));
    ASSERT_TRUE((*writer)->close());
  }
  auto data = SessionReader::open(path);
  ASSERT_TRUE(data) << data.error().message;
  EXPECT_EQ(data->format_version, 4);
  ASSERT_EQ(data->relocalisations.size(), 2u);
  EXPECT_FALSE(data->relocalisations[0].run_first_measurement);
  EXPECT_DOUBLE_EQ(data->relocalisations[0].start_map.y_m, -2.0);
  ASSERT_TRUE(data->relocalisations[1].run_first_measurement);
  EXPECT_EQ(*data->relocalisations[1].run_first_measurement, 3u);
  EXPECT_EQ(data->relocalisations[1].first_measurement, 5u);
}

// A run cannot begin after the row it was localised at: the file is refused, naming the table.
TEST(SessionVersion, RunStartAfterItsLocalisationIsRefused) {
  testing::TempDir dir;
  const std::string path = closedSession(dir);
  {
    auto writer = SessionWriter::openExisting(path);
    ASSERT_TRUE(writer) << writer.error().message;
    ASSERT_TRUE((*writer)->addRelocalisation({1, 0.25, Pose2D{}, 0.8, 2}));
    ASSERT_TRUE((*writer)->close());
  }
  auto data = SessionReader::open(path);
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().message.find("relocalisations: run_first_measurement 2 > first_measurement 1"),
            std::string::npos)
      << data.error().message;
}

TEST(SessionVersion, GarbageFileIsNotASession) {
  testing::TempDir dir;
  const std::string path = dir.write("junk.slamr", std::string(5000, '\x5a') + "not sqlite at all");
  auto data = SessionReader::open(path);
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().message.find("not a SLAM-R session"), std::string::npos) << data.error().message;
  EXPECT_NE(data.error().message.find(path), std::string::npos);
  EXPECT_FALSE(needsRecovery(path));
  EXPECT_FALSE(SessionWriter::openExisting(path));
}

TEST(SessionVersion, EmptyAndForeignSqliteFilesAreNotSessions) {
  testing::TempDir dir;
  const std::string empty = dir.write("empty.slamr", "");
  EXPECT_FALSE(SessionReader::open(empty));
  const std::string foreign = dir.file("foreign.db");
  {
    auto db = SqliteDb::open(foreign, SqliteOpen::Create);
    ASSERT_TRUE(db);
    ASSERT_TRUE(db->exec("CREATE TABLE t (x INTEGER)"));
  }
  auto data = SessionReader::open(foreign);
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().message.find("meta"), std::string::npos) << data.error().message;
}

TEST(SessionVersion, MissingFileIsAClearError) {
  testing::TempDir dir;
  auto data = SessionReader::open(dir.file("nope.slamr"));
  ASSERT_FALSE(data);
  EXPECT_NE(data.error().message.find("nope.slamr"), std::string::npos);
}

TEST(SessionVersion, CorruptMeasurementRowIsLoggedAndSkipped) {
  testing::TempDir dir;
  const std::string path = closedSession(dir);
  {
    auto db = SqliteDb::open(path, SqliteOpen::ReadWrite);
    ASSERT_TRUE(db);
    ASSERT_TRUE(db->exec("INSERT INTO measurements (type, time_s, data) VALUES (1, 2.0, x'0102')"));
  }
  testing::CollectedLog log;
  auto data = SessionReader::open(path, log.sink());
  ASSERT_TRUE(data);
  EXPECT_EQ(data->measurements.size(), 1u);
  EXPECT_EQ(data->skipped_rows, 1u);
  EXPECT_TRUE(log.anyContains("measurement row 2"));
}

}  // namespace
}  // namespace slamr
