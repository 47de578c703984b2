#include "core/io/session/session_reader.h"

#include "core/io/session/grid_blob.h"
#include "core/io/session/measurement_blob.h"
#include "core/io/session/session_schema.h"
#include "core/io/session/sqlite_db.h"

namespace slamr {
namespace {

// Read-write (never create) so SQLite can replay a crashed writer's WAL; it silently falls back to
// read-only for a write-protected file.
Result<SqliteDb> openChecked(const std::string& path, int* version) {
  auto db = SqliteDb::open(path, SqliteOpen::ReadWrite);
  if (!db) return db;
  auto v = checkSession(*db);
  if (!v) return std::unexpected(v.error());
  *version = *v;  // older versions are read as they are (the tables they lack are read as empty), never migrated
  return db;
}

Result<void> readMeasurements(const SqliteDb& db, SessionData& out, const LogSink& log) {
  return forEachRow(db, "SELECT seq, type, time_s, data FROM measurements ORDER BY seq",
                    [&](const Statement& row) -> Result<void> {
                      auto m =
                          decodeMeasurement(static_cast<int>(row.columnInt(1)), row.columnDouble(2), row.columnBlob(3));
                      if (m) {
                        out.measurements.push_back(std::move(*m));
                        return {};
                      }
                      ++out.skipped_rows;
                      logTo(log, LogLevel::Warning,
                            db.path() + ": measurement row " + std::to_string(row.columnInt(0)) + ": " +
                                m.error().message + ", skipped");
                      return {};
                    });
}

Result<void> readTags(const SqliteDb& db, SessionData& out) {
  return forEachRow(db, "SELECT tag_id, name, has_position, x_m, y_m, reads, last_seen_s FROM tags ORDER BY tag_id",
                    [&](const Statement& row) -> Result<void> {
                      out.tags.push_back(TagRecord{row.columnText(0),
                                                   row.columnText(1),
                                                   row.columnInt(2) != 0,
                                                   row.columnDouble(3),
                                                   row.columnDouble(4),
                                                   static_cast<int>(row.columnInt(5)),
                                                   row.columnDouble(6),
                                                   {}});
                      return {};
                    });
}

// Version 2's relocations, onto the tags read above (a move of a tag the table lacks is dropped).
Result<void> readTagMoves(const SqliteDb& db, SessionData& out) {
  if (out.format_version < 2) return {};  // a v1 file knows of no moved tag
  return forEachRow(db, "SELECT tag_id, time_s, from_x_m, from_y_m, to_x_m, to_y_m FROM tag_moves ORDER BY tag_id, seq",
                    [&](const Statement& row) -> Result<void> {
                      const std::string id = row.columnText(0);
                      for (TagRecord& t : out.tags) {
                        if (t.tag_id != id) continue;
                        t.moves.push_back({row.columnDouble(1), row.columnDouble(2), row.columnDouble(3),
                                           row.columnDouble(4), row.columnDouble(5)});
                      }
                      return {};
                    });
}

// Version 3's continued runs, with version 4's run start; a file migrated from v2 has the table, empty.
Result<void> readRelocalisations(const SqliteDb& db, SessionData& out) {
  if (out.format_version < 3) return {};  // a v2 file never continued a run in its map
  const bool has_run_start = out.format_version >= 4;
  const char* sql = has_run_start ? "SELECT first_measurement, start_time_s, x_m, y_m, heading_rad, score, "
                                    "run_first_measurement FROM relocalisations ORDER BY seq"
                                  : "SELECT first_measurement, start_time_s, x_m, y_m, heading_rad, score "
                                    "FROM relocalisations ORDER BY seq";
  return forEachRow(db, sql, [&](const Statement& row) -> Result<void> {
    const std::int64_t first = row.columnInt(0);
    if (first < 0)
      return makeError(db.path() + ": relocalisations: first_measurement " + std::to_string(first) + " < 0");
    RelocalisationRecord record{static_cast<std::uint64_t>(first), row.columnDouble(1),
                                Pose2D{row.columnDouble(2), row.columnDouble(3), row.columnDouble(4)},
                                row.columnDouble(5), std::nullopt};
    // -1 is a record migrated from v3, which did not know where its run began; past first_measurement is nonsense.
    const std::int64_t run_first = has_run_start ? row.columnInt(6) : -1;
    if (run_first > first)
      return makeError(db.path() + ": relocalisations: run_first_measurement " + std::to_string(run_first) +
                       " > first_measurement " + std::to_string(first));
    if (run_first >= 0) record.run_first_measurement = static_cast<std::uint64_t>(run_first);
    out.relocalisations.push_back(record);
    return {};
  });
}

Result<void> readTrajectory(const SqliteDb& db, SessionData& out) {
  return forEachRow(db, "SELECT time_s, x_m, y_m, heading_rad FROM trajectory ORDER BY seq",
                    [&](const Statement& row) -> Result<void> {
                      out.trajectory.push_back(
                          TimedPose{row.columnDouble(0),
                                    Pose2D{row.columnDouble(1), row.columnDouble(2), row.columnDouble(3)}});
                      return {};
                    });
}

Result<void> readMap(const SqliteDb& db, SessionData& out) {
  auto stmt = Statement::prepare(
      db, "SELECT width_cells, height_cells, resolution_m, origin_x_m, origin_y_m, encoding, cells FROM map WHERE id = 1");
  if (!stmt) return std::unexpected(stmt.error());
  auto row = stmt->step();
  if (!row) return std::unexpected(row.error());
  if (!*row) return {};
  GridSnapshot grid;
  grid.width_cells = static_cast<int>(stmt->columnInt(0));
  grid.height_cells = static_cast<int>(stmt->columnInt(1));
  grid.resolution_m = stmt->columnDouble(2);
  grid.origin_x_m = stmt->columnDouble(3);
  grid.origin_y_m = stmt->columnDouble(4);
  if (const auto encoding = stmt->columnText(5); encoding != "u16le") {
    return makeError(db.path() + ": map encoding '" + encoding + "' unknown");
  }
  auto cells = decodeGridCells(grid.width_cells, grid.height_cells, stmt->columnBlob(6));
  if (!cells) return makeError(db.path() + ": " + cells.error().message);
  grid.cells = std::move(*cells);
  out.map = std::move(grid);
  return {};
}

Result<void> readParams(const SqliteDb& db, SessionData& out, const LogSink& log) {
  KeyValues slam;
  auto ok = forEachRow(db, "SELECT key, value FROM params ORDER BY key", [&](const Statement& row) -> Result<void> {
    std::string key = row.columnText(0);
    if (key.starts_with("slam.")) {
      slam.emplace_back(key.substr(5), row.columnText(1));
    } else {
      out.params.emplace_back(std::move(key), row.columnText(1));
    }
    return {};
  });
  if (!ok) return ok;
  std::size_t skipped = 0;
  out.options = slamOptionsFromKeyValues(slam, db.path() + " params", log, &skipped);
  out.skipped_rows += skipped;
  return {};
}

}  // namespace

Result<SessionData> SessionReader::open(const std::string& path, const LogSink& log) {
  SessionData out;
  auto db = openChecked(path, &out.format_version);
  if (!db) return std::unexpected(db.error());
  // One read transaction: a live writer's later commits cannot tear the picture.
  if (auto ok = db->exec("BEGIN"); !ok) return std::unexpected(ok.error());
  auto clean = readMeta(*db, "clean_shutdown");
  if (!clean) return std::unexpected(clean.error());
  out.clean_shutdown = *clean == "1";
  for (auto ok :
       {readMeasurements(*db, out, log), readTags(*db, out), readTagMoves(*db, out), readRelocalisations(*db, out),
        readTrajectory(*db, out), readMap(*db, out), readParams(*db, out, log)}) {
    if (!ok) return std::unexpected(ok.error());
  }
  (void)db->exec("COMMIT");
  return out;
}

Result<bool> needsRecovery(const std::string& path) {
  int version = 0;
  auto db = openChecked(path, &version);
  if (!db) return std::unexpected(db.error());
  auto clean = readMeta(*db, "clean_shutdown");
  if (!clean) return std::unexpected(clean.error());
  return *clean != "1";
}

}  // namespace slamr
