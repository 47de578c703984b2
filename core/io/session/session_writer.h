#pragma once
// Records a session as data arrives. Rows are batched in one transaction that is committed at least every
// commit_interval_s (by append itself, or by a background thread when the stream goes quiet), so a crash or
// kill -9 loses at most that much. WAL mode with synchronous=NORMAL: a commit is an append to the WAL.
// Opening for write clears meta clean_shutdown; close() sets it again (needsRecovery() looks at it).
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "core/io/session/relocalisation_record.h"
#include "core/io/session/sqlite_db.h"
#include "core/io/tag_csv.h"
#include "core/io/trajectory_io.h"
#include "core/types/grid_snapshot.h"
#include "core/types/measurements.h"
#include "core/types/slam_options.h"

namespace slamr {

struct SessionWriterOptions {
  double commit_interval_s = 1.0;  // the most a crash may lose
};

class SessionWriter {
 public:
  // A new session file; refuses to overwrite an existing one (Save As is the way to replace a file).
  static Result<std::unique_ptr<SessionWriter>> create(const std::string& path, SessionWriterOptions options = {});
  // Continues an existing session (after recovery, or to add to it); migrates an older format first.
  static Result<std::unique_ptr<SessionWriter>> openExisting(const std::string& path, SessionWriterOptions options = {});
  ~SessionWriter();  // close(), errors dropped: call close() to see them
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;

  Result<void> append(const Measurement& measurement);
  // Whole-table replacements; they ride in the current batch like measurements.
  Result<void> setTags(const std::vector<TagRecord>& tags);
  Result<void> setTrajectory(const std::vector<TimedPose>& trajectory);
  Result<void> setMap(const GridSnapshot& map);
  Result<void> setOptions(const SlamOptions& options);            // params keys "slam.<member>"
  Result<void> setParam(const std::string& key, const std::string& value);  // any other parameter
  Result<void> addRelocalisation(const RelocalisationRecord& record);       // a row more, after the others

  Result<void> flush();  // commits the open batch now
  // A consistent copy at `dest_path` (temp file + atomic rename); this writer keeps recording to its own file.
  Result<void> saveAs(const std::string& dest_path);
  Result<void> close();  // flush, set clean_shutdown, checkpoint; further calls fail
  const std::string& path() const { return m_path; }

 private:
  SessionWriter(SqliteDb db, SessionWriterOptions options);
  static Result<std::unique_ptr<SessionWriter>> start(SqliteDb db, SessionWriterOptions options);
  Result<void> beginIfNeeded();
  Result<void> commitLocked();
  Result<void> commitIfDue();
  Result<void> guard();  // closed or a deferred background error
  Result<void> writeTagMoves(const std::vector<TagRecord>& tags);
  Result<void> execStatement(const std::string& sql, const std::function<void(Statement&)>& bind);
  void commitLoop(std::stop_token stop);

  std::string m_path;
  SessionWriterOptions m_options;
  mutable std::mutex m_mutex;
  std::condition_variable_any m_wake;
  SqliteDb m_db;
  std::optional<Statement> m_insert_measurement;
  bool m_in_batch = false;
  bool m_closed = false;
  std::chrono::steady_clock::time_point m_batch_start;
  std::optional<Error> m_deferred_error;  // from a background commit, reported by the next call
  std::jthread m_committer;               // last: it stops and joins before the members it uses go away
};

}  // namespace slamr
