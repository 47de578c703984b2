#include "core/io/session/session_writer.h"

#include <filesystem>

#include "core/io/session/grid_blob.h"
#include "core/io/session/measurement_blob.h"
#include "core/io/session/session_save_as.h"
#include "core/io/session/session_schema.h"
#include "core/io/session/slam_options_text.h"

namespace slamr {
namespace {

constexpr const char* kInsertMeasurement = "INSERT INTO measurements (type, time_s, data) VALUES (?1, ?2, ?3)";

Result<void> enableWal(SqliteDb& db) {
  if (auto ok = db.exec("PRAGMA journal_mode=WAL"); !ok) return ok;
  return db.exec("PRAGMA synchronous=NORMAL");
}

}  // namespace

SessionWriter::SessionWriter(SqliteDb db, SessionWriterOptions options)
    : m_path(db.path()), m_options(options), m_db(std::move(db)) {}

Result<std::unique_ptr<SessionWriter>> SessionWriter::start(SqliteDb db, SessionWriterOptions options) {
  if (auto ok = enableWal(db); !ok) return std::unexpected(ok.error());
  if (auto ok = writeMeta(db, "clean_shutdown", "0"); !ok) return std::unexpected(ok.error());
  auto insert = Statement::prepare(db, kInsertMeasurement);
  if (!insert) return std::unexpected(insert.error());
  std::unique_ptr<SessionWriter> writer(new SessionWriter(std::move(db), options));
  writer->m_insert_measurement.emplace(std::move(*insert));
  writer->m_committer = std::jthread([w = writer.get()](std::stop_token stop) { w->commitLoop(stop); });
  return writer;
}

Result<std::unique_ptr<SessionWriter>> SessionWriter::create(const std::string& path, SessionWriterOptions options) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return makeError(path + ": already exists; a new session needs a new file");
  auto db = SqliteDb::open(path, SqliteOpen::Create);
  if (!db) return std::unexpected(db.error());
  if (auto ok = createSessionSchema(*db); !ok) return std::unexpected(ok.error());
  return start(std::move(*db), options);
}

Result<std::unique_ptr<SessionWriter>> SessionWriter::openExisting(const std::string& path, SessionWriterOptions options) {
  auto db = SqliteDb::open(path, SqliteOpen::ReadWrite);
  if (!db) return std::unexpected(db.error());
  auto version = checkSession(*db);
  if (!version) return std::unexpected(version.error());
  if (auto ok = migrateSession(*db, *version); !ok) return std::unexpected(ok.error());
  return start(std::move(*db), options);
}

SessionWriter::~SessionWriter() { (void)close(); }

Result<void> SessionWriter::guard() {
  if (m_closed) return makeError(m_path + ": session already closed");
  if (m_deferred_error) return makeError(m_deferred_error->message);
  return {};
}

Result<void> SessionWriter::beginIfNeeded() {
  if (m_in_batch) return {};
  if (auto ok = m_db.exec("BEGIN IMMEDIATE"); !ok) return ok;
  m_in_batch = true;
  m_batch_start = std::chrono::steady_clock::now();
  return {};
}

Result<void> SessionWriter::commitLocked() {
  if (!m_in_batch) return {};
  if (auto ok = m_db.exec("COMMIT"); !ok) return ok;
  m_in_batch = false;
  return {};
}

Result<void> SessionWriter::commitIfDue() {
  const auto age = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_batch_start).count();
  return m_in_batch && age >= m_options.commit_interval_s ? commitLocked() : Result<void>{};
}

// The background half of "at least once per second": a quiet stream must not leave a batch open.
void SessionWriter::commitLoop(std::stop_token stop) {
  const auto tick = std::chrono::duration<double>(m_options.commit_interval_s / 4.0);
  std::unique_lock lock(m_mutex);
  while (!stop.stop_requested()) {
    m_wake.wait_for(lock, stop, std::chrono::duration_cast<std::chrono::steady_clock::duration>(tick),
                    [] { return false; });
    if (m_closed || m_deferred_error) continue;
    if (auto ok = commitIfDue(); !ok) m_deferred_error = ok.error();
  }
}

Result<void> SessionWriter::append(const Measurement& measurement) {
  std::lock_guard lock(m_mutex);
  if (auto ok = guard(); !ok) return ok;
  if (auto ok = beginIfNeeded(); !ok) return ok;
  const auto blob = encodeMeasurement(measurement);
  Statement& insert = *m_insert_measurement;
  insert.bind(1, static_cast<std::int64_t>(measurementType(measurement)));
  insert.bind(2, measurementTime_s(measurement));
  insert.bindBlob(3, blob);
  auto done = insert.step();
  insert.reset();
  if (!done) return std::unexpected(done.error());
  return commitIfDue();
}

Result<void> SessionWriter::execStatement(const std::string& sql, const std::function<void(Statement&)>& bind) {
  auto stmt = Statement::prepare(m_db, sql);
  if (!stmt) return std::unexpected(stmt.error());
  if (bind) bind(*stmt);
  if (auto done = stmt->step(); !done) return std::unexpected(done.error());
  return {};
}

Result<void> SessionWriter::writeTagMoves(const std::vector<TagRecord>& tags) {
  if (auto ok = m_db.exec("DELETE FROM tag_moves"); !ok) return ok;
  for (const TagRecord& t : tags) {
    for (std::size_t k = 0; k < t.moves.size(); ++k) {
      const TagMove& m = t.moves[k];
      auto ok = execStatement(
          "INSERT INTO tag_moves (tag_id, seq, time_s, from_x_m, from_y_m, to_x_m, to_y_m) "
          "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
          [&](Statement& s) {
            s.bind(1, t.tag_id);
            s.bind(2, static_cast<std::int64_t>(k));
            s.bind(3, m.time_s);
            s.bind(4, m.from_x_m);
            s.bind(5, m.from_y_m);
            s.bind(6, m.to_x_m);
            s.bind(7, m.to_y_m);
          });
      if (!ok) return ok;
    }
  }
  return {};
}

Result<void> SessionWriter::addRelocalisation(const RelocalisationRecord& record) {
  std::lock_guard lock(m_mutex);
  if (auto ok = guard(); !ok) return ok;
  if (auto ok = beginIfNeeded(); !ok) return ok;
  auto ok = execStatement(
      "INSERT INTO relocalisations (first_measurement, start_time_s, x_m, y_m, heading_rad, score, "
      "run_first_measurement) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
      [&record](Statement& s) {
        s.bind(1, static_cast<std::int64_t>(record.first_measurement));
        s.bind(2, record.start_time_s);
        s.bind(3, record.start_map.x_m);
        s.bind(4, record.start_map.y_m);
        s.bind(5, record.start_map.heading_rad);
        s.bind(6, record.score);
        s.bind(7, record.run_first_measurement ? static_cast<std::int64_t>(*record.run_first_measurement)
                                               : std::int64_t{-1});
      });
  if (!ok) return ok;
  return commitIfDue();
}

Result<void> SessionWriter::setTags(const std::vector<TagRecord>& tags) {
  std::lock_guard lock(m_mutex);
  if (auto ok = guard(); !ok) return ok;
  if (auto ok = beginIfNeeded(); !ok) return ok;
  if (auto ok = m_db.exec("DELETE FROM tags"); !ok) return ok;
  for (const TagRecord& t : tags) {
    auto ok = execStatement(
        "INSERT OR REPLACE INTO tags (tag_id, name, has_position, x_m, y_m, reads, last_seen_s) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
        [&t](Statement& s) {
          s.bind(1, t.tag_id);
          s.bind(2, t.name);
          s.bind(3, static_cast<std::int64_t>(t.has_position));
          s.bind(4, t.x_m);
          s.bind(5, t.y_m);
          s.bind(6, static_cast<std::int64_t>(t.reads));
          s.bind(7, t.last_seen_s);
        });
    if (!ok) return ok;
  }
  if (auto ok = writeTagMoves(tags); !ok) return ok;
  return commitIfDue();
}

Result<void> SessionWriter::setTrajectory(const std::vector<TimedPose>& trajectory) {
  std::lock_guard lock(m_mutex);
  if (auto ok = guard(); !ok) return ok;
  if (auto ok = beginIfNeeded(); !ok) return ok;
  if (auto ok = m_db.exec("DELETE FROM trajectory"); !ok) return ok;
  auto stmt = Statement::prepare(m_db, "INSERT INTO trajectory (time_s, x_m, y_m, heading_rad) VALUES (?1, ?2, ?3, ?4)");
  if (!stmt) return std::unexpected(stmt.error());
  for (const TimedPose& p : trajectory) {
    stmt->bind(1, p.time_s);
    stmt->bind(2, p.pose.x_m);
    stmt->bind(3, p.pose.y_m);
    stmt->bind(4, p.pose.heading_rad);
    if (auto done = stmt->step(); !done) return std::unexpected(done.error());
  }
  return commitIfDue();
}

Result<void> SessionWriter::setMap(const GridSnapshot& map) {
  std::lock_guard lock(m_mutex);
  if (auto ok = guard(); !ok) return ok;
  if (map.cells.size() != static_cast<std::size_t>(map.width_cells) * static_cast<std::size_t>(map.height_cells)) {
    return makeError(m_path + ": map has " + std::to_string(map.cells.size()) + " cells, not width * height");
  }
  if (auto ok = beginIfNeeded(); !ok) return ok;
  const auto blob = encodeGridCells(map);
  auto ok = execStatement(
      "INSERT OR REPLACE INTO map (id, width_cells, height_cells, resolution_m, origin_x_m, origin_y_m, encoding, cells) "
      "VALUES (1, ?1, ?2, ?3, ?4, ?5, 'u16le', ?6)",
      [&](Statement& s) {
        s.bind(1, static_cast<std::int64_t>(map.width_cells));
        s.bind(2, static_cast<std::int64_t>(map.height_cells));
        s.bind(3, map.resolution_m);
        s.bind(4, map.origin_x_m);
        s.bind(5, map.origin_y_m);
        s.bindBlob(6, blob);
      });
  if (!ok) return ok;
  return commitIfDue();
}

Result<void> SessionWriter::setParam(const std::string& key, const std::string& value) {
  std::lock_guard lock(m_mutex);
  if (auto ok = guard(); !ok) return ok;
  if (auto ok = beginIfNeeded(); !ok) return ok;
  auto ok = execStatement("INSERT OR REPLACE INTO params (key, value) VALUES (?1, ?2)", [&](Statement& s) {
    s.bind(1, key);
    s.bind(2, value);
  });
  if (!ok) return ok;
  return commitIfDue();
}

Result<void> SessionWriter::setOptions(const SlamOptions& options) {
  for (const auto& [key, value] : slamOptionsToKeyValues(options)) {
    if (auto ok = setParam("slam." + key, value); !ok) return ok;
  }
  return {};
}

Result<void> SessionWriter::flush() {
  std::lock_guard lock(m_mutex);
  if (auto ok = guard(); !ok) return ok;
  return commitLocked();
}

Result<void> SessionWriter::saveAs(const std::string& dest_path) {
  std::lock_guard lock(m_mutex);
  if (auto ok = guard(); !ok) return ok;
  if (auto ok = commitLocked(); !ok) return ok;
  return copySessionTo(m_db, dest_path);
}

Result<void> SessionWriter::close() {
  std::unique_lock lock(m_mutex);
  if (m_closed) return makeError(m_path + ": session already closed");
  Result<void> result = m_deferred_error ? makeError(m_deferred_error->message) : commitLocked();
  if (!result && m_in_batch) (void)m_db.exec("ROLLBACK");
  if (result) result = writeMeta(m_db, "clean_shutdown", "1");
  m_closed = true;
  m_insert_measurement.reset();
  lock.unlock();
  m_committer.request_stop();
  if (m_committer.joinable()) m_committer.join();
  // Fold the WAL back into the file so a closed session is a single file again.
  if (result) result = m_db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  m_db.close();
  return result;
}

}  // namespace slamr
