#include "core/io/session/sqlite_db.h"

#include <sqlite3.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace slamr {
namespace {

// SQLite says "disk I/O error" for a write that the OS refused (EFBIG, EIO, ...): add the OS's reason.
std::string withOsError(sqlite3* db, std::string message) {
  const int primary = sqlite3_extended_errcode(db) & 0xff;
  const int os_errno = sqlite3_system_errno(db);
  if ((primary == SQLITE_IOERR || primary == SQLITE_CANTOPEN) && os_errno > 0)
    message += std::string(" (OS error: ") + std::strerror(os_errno) + ")";
  // The unix VFS turns ENOSPC into SQLITE_FULL without recording the errno.
  if (primary == SQLITE_FULL) message += std::string(" (OS error: ") + std::strerror(ENOSPC) + ")";
  return message;
}

// "path: what: sqlite message" from the connection `db`.
std::unexpected<Error> failOn(sqlite3* db, const std::string& path, std::string_view what) {
  if (!db) return makeError(path + ": " + std::string(what) + ": database closed");
  return makeError(withOsError(db, path + ": " + std::string(what) + ": " + sqlite3_errmsg(db)));
}

}  // namespace

Result<SqliteDb> SqliteDb::open(const std::string& path, SqliteOpen mode) {
  int flags = SQLITE_OPEN_READONLY;
  if (mode == SqliteOpen::ReadWrite) flags = SQLITE_OPEN_READWRITE;
  if (mode == SqliteOpen::Create) flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &db, flags | SQLITE_OPEN_FULLMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    std::string message = path + ": cannot open: " + (db ? sqlite3_errmsg(db) : sqlite3_errstr(rc));
    sqlite3_close(db);
    return makeError(std::move(message));
  }
  sqlite3_extended_result_codes(db, 1);
  // A second connection (a reader during a live session) waits briefly for the writer instead of failing.
  sqlite3_busy_timeout(db, 2000);
  return SqliteDb(db, path);
}

SqliteDb::SqliteDb(SqliteDb&& other) noexcept
    : m_db(std::exchange(other.m_db, nullptr)), m_path(std::move(other.m_path)) {}

SqliteDb& SqliteDb::operator=(SqliteDb&& other) noexcept {
  if (this != &other) {
    sqlite3_close(m_db);
    m_db = std::exchange(other.m_db, nullptr);
    m_path = std::move(other.m_path);
  }
  return *this;
}

SqliteDb::~SqliteDb() { sqlite3_close(m_db); }

void SqliteDb::close() {
  sqlite3_close(m_db);
  m_db = nullptr;
}

Result<void> SqliteDb::exec(const std::string& sql) {
  if (!m_db) return makeError(m_path + ": database closed");
  char* err = nullptr;
  if (sqlite3_exec(m_db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string message = withOsError(m_db, m_path + ": " + sql.substr(0, 40) + ": " + (err ? err : sqlite3_errmsg(m_db)));
    sqlite3_free(err);
    return makeError(std::move(message));
  }
  return {};
}

std::unexpected<Error> SqliteDb::fail(std::string_view what) const { return failOn(m_db, m_path, what); }

Result<Statement> Statement::prepare(const SqliteDb& db, const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  if (!db.handle()) return db.fail("prepare");
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    return db.fail("prepare '" + sql.substr(0, 40) + "'");
  }
  return Statement(db.path(), stmt);
}

Statement::Statement(Statement&& other) noexcept
    : m_path(std::move(other.m_path)), m_stmt(std::exchange(other.m_stmt, nullptr)) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(m_stmt);
    m_path = std::move(other.m_path);
    m_stmt = std::exchange(other.m_stmt, nullptr);
  }
  return *this;
}

Statement::~Statement() { sqlite3_finalize(m_stmt); }

void Statement::bind(int index, double value) { sqlite3_bind_double(m_stmt, index, value); }
void Statement::bind(int index, std::int64_t value) { sqlite3_bind_int64(m_stmt, index, value); }
void Statement::bind(int index, std::string_view text) {
  sqlite3_bind_text(m_stmt, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
}
void Statement::bindBlob(int index, std::span<const std::uint8_t> blob) {
  // A zero-length blob must still be a blob, not NULL.
  sqlite3_bind_blob(m_stmt, index, blob.empty() ? "" : static_cast<const void*>(blob.data()),
                    static_cast<int>(blob.size()), SQLITE_TRANSIENT);
}

Result<bool> Statement::step() {
  const int rc = sqlite3_step(m_stmt);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) {
    sqlite3_reset(m_stmt);
    return false;
  }
  auto error = failOn(sqlite3_db_handle(m_stmt), m_path, "step");  // read the message before reset can touch it
  sqlite3_reset(m_stmt);
  return error;
}

void Statement::reset() {
  sqlite3_reset(m_stmt);
  sqlite3_clear_bindings(m_stmt);
}

double Statement::columnDouble(int column) const { return sqlite3_column_double(m_stmt, column); }
std::int64_t Statement::columnInt(int column) const { return sqlite3_column_int64(m_stmt, column); }
std::string Statement::columnText(int column) const {
  const auto* text = sqlite3_column_text(m_stmt, column);
  return text ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(sqlite3_column_bytes(m_stmt, column)))
              : std::string();
}
std::span<const std::uint8_t> Statement::columnBlob(int column) const {
  const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(m_stmt, column));
  return {data, static_cast<std::size_t>(sqlite3_column_bytes(m_stmt, column))};
}

}  // namespace slamr
