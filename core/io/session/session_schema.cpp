#include "core/io/session/session_schema.h"

#include <array>
#include <functional>

#include "core/io/text_parse.h"

namespace slamr {
namespace {

constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE measurements (seq INTEGER PRIMARY KEY, type INTEGER NOT NULL, time_s REAL NOT NULL, data BLOB NOT NULL);
CREATE TABLE tags (tag_id TEXT PRIMARY KEY, name TEXT NOT NULL, has_position INTEGER NOT NULL,
                   x_m REAL NOT NULL, y_m REAL NOT NULL, reads INTEGER NOT NULL, last_seen_s REAL NOT NULL);
CREATE TABLE trajectory (seq INTEGER PRIMARY KEY, time_s REAL NOT NULL, x_m REAL NOT NULL, y_m REAL NOT NULL,
                         heading_rad REAL NOT NULL);
CREATE TABLE map (id INTEGER PRIMARY KEY CHECK (id = 1), width_cells INTEGER NOT NULL, height_cells INTEGER NOT NULL,
                  resolution_m REAL NOT NULL, origin_x_m REAL NOT NULL, origin_y_m REAL NOT NULL,
                  encoding TEXT NOT NULL, cells BLOB NOT NULL);
CREATE TABLE params (key TEXT PRIMARY KEY, value TEXT NOT NULL);
)sql";

// Version 2: each tag's relocations (a moved object), oldest first (seq within the tag).
constexpr const char* kTagMovesV2 = R"sql(
CREATE TABLE tag_moves (tag_id TEXT NOT NULL, seq INTEGER NOT NULL, time_s REAL NOT NULL, from_x_m REAL NOT NULL,
                        from_y_m REAL NOT NULL, to_x_m REAL NOT NULL, to_y_m REAL NOT NULL,
                        PRIMARY KEY (tag_id, seq));
)sql";

// Version 3: where each continued run was relocalised in the map (relocalisation_record.h), in decision order.
constexpr const char* kRelocalisationsV3 = R"sql(
CREATE TABLE relocalisations (seq INTEGER PRIMARY KEY, first_measurement INTEGER NOT NULL, start_time_s REAL NOT NULL,
                              x_m REAL NOT NULL, y_m REAL NOT NULL, heading_rad REAL NOT NULL, score REAL NOT NULL);
)sql";

// Version 4: the row where each continued run began (before first_measurement after a Retry); -1 for a record
// written by v3, which did not know it.
constexpr const char* kRunFirstMeasurementV4 = R"sql(
ALTER TABLE relocalisations ADD COLUMN run_first_measurement INTEGER NOT NULL DEFAULT -1;
)sql";

// migrations[v - 1] turns a version-v file into version v + 1. 1 → 2: a v1 file has no moved tags, so the new
// table starts empty. 2 → 3: a v2 file never continued a run in its map, so it has no relocalisations. 3 → 4: a v3
// record does not say where its run began (-1: unknown, read as its first_measurement).
using Migration = std::function<Result<void>(SqliteDb&)>;
const std::array<Migration, kSessionFormatVersion - 1>& migrations() {
  static const std::array<Migration, kSessionFormatVersion - 1> steps{
      [](SqliteDb& db) { return db.exec(kTagMovesV2); }, [](SqliteDb& db) { return db.exec(kRelocalisationsV3); },
      [](SqliteDb& db) { return db.exec(kRunFirstMeasurementV4); }};
  return steps;
}

}  // namespace

Result<void> createSessionSchema(SqliteDb& db) {
  if (auto ok = db.exec(std::string("BEGIN;") + kSchemaV1 + kTagMovesV2 + kRelocalisationsV3 + kRunFirstMeasurementV4);
      !ok) {
    (void)db.exec("ROLLBACK");
    return ok;
  }
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"format_version", std::to_string(kSessionFormatVersion)},
                                   {"application", kSessionApplication},
                                   {"clean_shutdown", "1"}}) {
    if (auto ok = writeMeta(db, key, value); !ok) {
      (void)db.exec("ROLLBACK");
      return ok;
    }
  }
  return db.exec("COMMIT");
}

Result<std::string> readMeta(const SqliteDb& db, const std::string& key) {
  auto stmt = Statement::prepare(db, "SELECT value FROM meta WHERE key = ?1");
  if (!stmt) return std::unexpected(stmt.error());
  stmt->bind(1, key);
  auto row = stmt->step();
  if (!row) return std::unexpected(row.error());
  if (!*row) return makeError(db.path() + ": meta has no '" + key + "'");
  return stmt->columnText(0);
}

Result<void> writeMeta(SqliteDb& db, const std::string& key, const std::string& value) {
  auto stmt = Statement::prepare(db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)");
  if (!stmt) return std::unexpected(stmt.error());
  stmt->bind(1, key);
  stmt->bind(2, value);
  if (auto done = stmt->step(); !done) return std::unexpected(done.error());
  return {};
}

Result<int> checkSession(const SqliteDb& db) {
  // The first read of a non-SQLite file is where SQLite notices ("file is not a database").
  auto has_meta = Statement::prepare(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'meta'");
  if (!has_meta) return makeError(db.path() + ": not a SLAM-R session file (" + has_meta.error().message + ")");
  auto found = has_meta->step();
  if (!found) return makeError(db.path() + ": not a SLAM-R session file (" + found.error().message + ")");
  if (!*found) return makeError(db.path() + ": not a SLAM-R session file (SQLite database without a meta table)");
  auto app = readMeta(db, "application");
  if (!app) return std::unexpected(app.error());
  if (*app != kSessionApplication) return makeError(db.path() + ": session written by '" + *app + "', not " + kSessionApplication);
  auto text = readMeta(db, "format_version");
  if (!text) return std::unexpected(text.error());
  const auto version = parseInteger(*text);
  if (!version || *version < 1) return makeError(db.path() + ": meta format_version '" + *text + "' is not a version number");
  if (*version > kSessionFormatVersion) {
    return makeError(db.path() + ": session format version " + *text + " is newer than this build supports (" +
                     std::to_string(kSessionFormatVersion) + "); open it with a newer SLAM-R Workstation");
  }
  return static_cast<int>(*version);
}

Result<void> migrateSession(SqliteDb& db, int from_version) {
  if (from_version == kSessionFormatVersion) return {};
  if (auto ok = db.exec("BEGIN IMMEDIATE"); !ok) return ok;
  for (int v = from_version; v < kSessionFormatVersion; ++v) {
    const auto& step = migrations()[static_cast<std::size_t>(v - 1)];
    auto ok = step ? step(db) : makeError(db.path() + ": no migration from format version " + std::to_string(v));
    if (!ok) {
      (void)db.exec("ROLLBACK");
      return ok;
    }
  }
  if (auto ok = writeMeta(db, "format_version", std::to_string(kSessionFormatVersion)); !ok) {
    (void)db.exec("ROLLBACK");
    return ok;
  }
  return db.exec("COMMIT");
}

}  // namespace slamr
