#pragma once
// Thin RAII over the SQLite C API: a connection and a prepared statement whose failures come back as
// Result values carrying the file path and SQLite's own message.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "core/common/result.h"

struct sqlite3;
struct sqlite3_stmt;

namespace slamr {

enum class SqliteOpen { ReadOnly, ReadWrite, Create };

class SqliteDb {
 public:
  static Result<SqliteDb> open(const std::string& path, SqliteOpen mode);
  SqliteDb(SqliteDb&& other) noexcept;
  SqliteDb& operator=(SqliteDb&& other) noexcept;
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;
  ~SqliteDb();

  Result<void> exec(const std::string& sql);
  // Closes now (the last connection to a WAL file removes the -wal and -shm files); later calls fail.
  void close();
  // "path: what: sqlite message"
  std::unexpected<Error> fail(std::string_view what) const;
  sqlite3* handle() const { return m_db; }
  const std::string& path() const { return m_path; }

 private:
  SqliteDb(sqlite3* db, std::string path) : m_db(db), m_path(std::move(path)) {}
  sqlite3* m_db = nullptr;
  std::string m_path;
};

// Borrows the connection itself (sqlite3*, which stays put when its SqliteDb is moved), never the SqliteDb
// object: a statement prepared before its SqliteDb moves into an owner stays valid. Destroy it before the
// connection closes.
class Statement {
 public:
  static Result<Statement> prepare(const SqliteDb& db, const std::string& sql);
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement();

  // Parameters are 1-based, as in SQL.
  void bind(int index, double value);
  void bind(int index, std::int64_t value);
  void bind(int index, std::string_view text);
  void bindBlob(int index, std::span<const std::uint8_t> blob);
  // true: a row is ready; false: done. Resets automatically after done or an error.
  Result<bool> step();
  void reset();

  // Columns are 0-based, as in SQLite.
  double columnDouble(int column) const;
  std::int64_t columnInt(int column) const;
  std::string columnText(int column) const;
  std::span<const std::uint8_t> columnBlob(int column) const;

 private:
  Statement(std::string path, sqlite3_stmt* stmt) : m_path(std::move(path)), m_stmt(stmt) {}
  std::string m_path;  // for messages
  sqlite3_stmt* m_stmt = nullptr;
};

// Runs a query and hands each row to on_row (a callable taking the Statement and returning Result<void>), stopping
// at the first error, the statement's or on_row's: every reader of a table is this loop around its own columns.
template <typename OnRow>
Result<void> forEachRow(const SqliteDb& db, const std::string& sql, OnRow&& on_row) {
  auto stmt = Statement::prepare(db, sql);
  if (!stmt) return std::unexpected(stmt.error());
  for (;;) {
    auto row = stmt->step();
    if (!row) return std::unexpected(row.error());
    if (!*row) return {};
    if (auto ok = on_row(std::as_const(*stmt)); !ok) return ok;
  }
}

}  // namespace slamr
