#pragma once
// The session file's tables, its meta rows (format version, application, clean_shutdown) and the gate every
// open goes through: not a database / not ours / newer version → a clear refusal; older → the migration hook.
#include <string>

#include "core/common/result.h"
#include "core/io/session/sqlite_db.h"

namespace slamr {

// 2 added tag_moves, 3 relocalisations, 4 their run_first_measurement (docs/session_format.md)
inline constexpr int kSessionFormatVersion = 4;
inline constexpr const char* kSessionApplication = "slamr-workstation";

// On a fresh, empty database: every table plus meta (clean_shutdown = 1 until a writer opens it).
Result<void> createSessionSchema(SqliteDb& db);
// Checks the meta table; returns the file's format version (<= kSessionFormatVersion).
Result<int> checkSession(const SqliteDb& db);
// Brings a file of `from_version` up to kSessionFormatVersion, one step per version, in one transaction.
// The hook is explicit so a v2 build adds its step here; v1 has no older format to migrate from.
Result<void> migrateSession(SqliteDb& db, int from_version);

Result<std::string> readMeta(const SqliteDb& db, const std::string& key);
Result<void> writeMeta(SqliteDb& db, const std::string& key, const std::string& value);

}  // namespace slamr
