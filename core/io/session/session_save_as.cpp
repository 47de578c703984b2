#include "core/io/session/session_save_as.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/io/session/session_schema.h"

namespace fs = std::filesystem;

namespace slamr {
namespace {

std::string tempPathFor(const std::string& dest_path) {
  static std::atomic<unsigned> counter{0};
  return dest_path + ".saving-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// Durability of the rename needs the data and then the directory entry on disk.
bool fsyncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

// The copy is a finished session: closed cleanly, rollback journal (one file, no -wal beside it).
Result<void> finishCopy(const std::string& temp_path) {
  auto copy = SqliteDb::open(temp_path, SqliteOpen::ReadWrite);
  if (!copy) return std::unexpected(copy.error());
  if (auto ok = copy->exec("PRAGMA journal_mode=DELETE"); !ok) return ok;
  if (auto ok = writeMeta(*copy, "clean_shutdown", "1"); !ok) return ok;
  return {};
}

// Made by us first (VACUUM INTO accepts an empty file): SQLite's own open retries read-only when the
// folder refuses the file and then reports that retry's error, so the real reason (read-only, permission,
// no space for the entry) would be lost.
Result<void> createEmpty(const std::string& temp_path) {
  const int fd = ::open(temp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return makeError(temp_path + ": cannot create the copy: " + std::strerror(errno));
  ::close(fd);
  return {};
}

Result<void> copyToTemp(SqliteDb& source, const std::string& temp_path) {
  if (auto created = createEmpty(temp_path); !created) return created;
  auto vacuum = Statement::prepare(source, "VACUUM INTO ?1");
  if (!vacuum) return std::unexpected(vacuum.error());
  vacuum->bind(1, temp_path);
  if (auto done = vacuum->step(); !done) return std::unexpected(done.error());
  if (auto ok = finishCopy(temp_path); !ok) return ok;
  if (!fsyncPath(temp_path, O_RDONLY)) return makeError(temp_path + ": fsync failed");
  return {};
}

}  // namespace

Result<void> copySessionTo(SqliteDb& source, const std::string& dest_path) {
  std::error_code ec;
  if (fs::exists(dest_path, ec) && fs::equivalent(source.path(), dest_path, ec)) return {};
  const std::string temp_path = tempPathFor(dest_path);
  auto ok = copyToTemp(source, temp_path);
  if (ok) {
    fs::rename(temp_path, dest_path, ec);
    if (ec) ok = makeError(dest_path + ": rename failed: " + ec.message());
  }
  if (!ok) {
    fs::remove(temp_path, ec);
    fs::remove(temp_path + "-journal", ec);
    return makeError("save as " + dest_path + " failed (the previous file there is unchanged): " + ok.error().message);
  }
  const fs::path dir = fs::path(dest_path).parent_path();
  (void)fsyncPath(dir.empty() ? "." : dir.string(), O_RDONLY | O_DIRECTORY);
  return {};
}

Result<void> saveSessionAs(const std::string& source_path, const std::string& dest_path) {
  auto db = SqliteDb::open(source_path, SqliteOpen::ReadWrite);
  if (!db) return std::unexpected(db.error());
  if (auto version = checkSession(*db); !version) return std::unexpected(version.error());
  return copySessionTo(*db, dest_path);
}

}  // namespace slamr
