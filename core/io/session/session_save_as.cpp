#include "core/io/session/session_save_as.h"

#include <fcntl.h>
#include <signal.h>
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

// "<dest>.saving-<pid>-<n>" left by a save whose process was killed: the pid no longer runs. A live
// process's temporaries (another workstation saving to the same place) are never touched.
bool isStaleTemporary(const std::string& name, const std::string& prefix) {
  if (!name.starts_with(prefix)) return false;
  const std::string rest = name.substr(prefix.size());
  const auto dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos) return false;
  pid_t pid = 0;
  for (std::size_t i = 0; i < dash; ++i) {
    if (rest[i] < '0' || rest[i] > '9' || pid > 100'000'000) return false;
    pid = pid * 10 + (rest[i] - '0');
  }
  return pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
}

void removeStaleTemporaries(const std::string& dest_path) {
  const fs::path dest(dest_path);
  const fs::path dir = dest.parent_path().empty() ? fs::path(".") : dest.parent_path();
  const std::string prefix = dest.filename().string() + ".saving-";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (isStaleTemporary(name, prefix)) fs::remove(it->path(), ec);
  }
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
  removeStaleTemporaries(dest_path);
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
