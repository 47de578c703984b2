#include "core/io/session/session_save_as.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/io/session/session_reader.h"
#include "core/io/session/testing/session_test_util.h"
#include "core/io/session/session_writer.h"
#include "core/io/testing/test_files.h"
#include "core/io/testing/write_faults.h"

namespace fs = std::filesystem;

namespace slamr {
namespace {

void writeSession(const std::string& path, int rows) {
  auto writer = SessionWriter::create(path);
  ASSERT_TRUE(writer) << writer.error().message;
  for (int i = 0; i < rows; ++i) ASSERT_TRUE((*writer)->append(testing::sampleMeasurement(i)));
  ASSERT_TRUE((*writer)->close());
}

std::size_t rowsIn(const std::string& path) {
  auto data = SessionReader::open(path);
  return data ? data->measurements.size() : 0;
}

std::size_t entriesIn(const std::string& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// The error text of a save-as run as an unprivileged user: root ignores directory permissions, so a
// root test drops to "nobody" in a child process to meet the read-only directory for real.
std::string failedSaveAsMessage(const std::string& source, const std::string& dest) {
  if (::geteuid() != 0) {
    auto ok = saveSessionAs(source, dest);
    return ok ? std::string("succeeded") : ok.error().message;
  }
  int fds[2];
  if (::pipe(fds) != 0) return "pipe failed";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::string message = "setuid failed";
    if (::setgid(65534) == 0 && ::setuid(65534) == 0) {
      auto ok = saveSessionAs(source, dest);
      message = ok ? std::string("succeeded") : ok.error().message;
    }
    (void)!::write(fds[1], message.data(), message.size());
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string message;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) message.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  ::waitpid(pid, nullptr, 0);
  return message;
}

TEST(SessionSaveAs, CopiesALiveSessionAsACleanOne) {
  testing::TempDir dir;
  auto writer = SessionWriter::create(dir.file("live.slamr"));
  ASSERT_TRUE(writer);
  for (int i = 0; i < 12; ++i) ASSERT_TRUE((*writer)->append(testing::sampleMeasurement(i)));
  ASSERT_TRUE((*writer)->setMap(testing::sampleGrid()));
  const std::string dest = dir.file("copy.slamr");
  auto saved = (*writer)->saveAs(dest);
  ASSERT_TRUE(saved) << saved.error().message;
  ASSERT_TRUE((*writer)->append(testing::sampleMeasurement(12)));  // the writer keeps recording its own file
  auto copy = SessionReader::open(dest);
  ASSERT_TRUE(copy) << copy.error().message;
  EXPECT_TRUE(copy->clean_shutdown);
  EXPECT_EQ(copy->measurements.size(), 12u);
  ASSERT_TRUE(copy->map);
  EXPECT_EQ(copy->map->cells, testing::sampleGrid().cells);
  EXPECT_FALSE(*needsRecovery(dest));
  ASSERT_TRUE((*writer)->close());
  EXPECT_EQ(rowsIn(dir.file("live.slamr")), 13u);
  EXPECT_EQ(entriesIn(dir.file("")), 2u) << "a temp or journal file was left behind";
}

TEST(SessionSaveAs, ReplacesAnExistingDestination) {
  testing::TempDir dir;
  writeSession(dir.file("old.slamr"), 3);
  writeSession(dir.file("new.slamr"), 9);
  auto saved = saveSessionAs(dir.file("new.slamr"), dir.file("old.slamr"));
  ASSERT_TRUE(saved) << saved.error().message;
  EXPECT_EQ(rowsIn(dir.file("old.slamr")), 9u);
}

// A save killed mid-copy leaves "<dest>.saving-<pid>-<n>"; the next save to that place removes it once its
// process is gone, and never a temporary of a process that still runs.
TEST(SessionSaveAs, TemporariesOfKilledSavesAreRemovedByTheNextSave) {
  testing::TempDir dir;
  writeSession(dir.file("live.slamr"), 4);
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);  // reaped: its pid no longer runs
  const std::string dead = dir.file("copy.slamr.saving-" + std::to_string(child) + "-0");
  const std::string dead_journal = dead + "-journal";
  const std::string alive = dir.file("copy.slamr.saving-" + std::to_string(::getppid()) + "-3");
  const std::string other = dir.file("other.slamr.saving-" + std::to_string(child) + "-0");
  for (const auto& path : {dead, dead_journal, alive, other}) std::ofstream(path) << "partial";
  auto saved = saveSessionAs(dir.file("live.slamr"), dir.file("copy.slamr"));
  ASSERT_TRUE(saved) << saved.error().message;
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(dead_journal));
  EXPECT_TRUE(fs::exists(alive)) << "a running process's temporary was removed";
  EXPECT_TRUE(fs::exists(other)) << "another destination's temporary was removed";
  EXPECT_EQ(rowsIn(dir.file("copy.slamr")), 4u);
}

TEST(SessionSaveAs, ReadOnlyDirectoryIsAClearErrorAndTheOldFileStays) {
  testing::TempDir dir;
  const std::string src_dir = dir.file("src");
  const std::string ro_dir = dir.file("ro");
  fs::create_directory(src_dir);
  fs::create_directory(ro_dir);
  const std::string source = src_dir + "/new.slamr";
  const std::string dest = ro_dir + "/old.slamr";
  writeSession(source, 9);
  writeSession(dest, 3);
  const std::string before = testing::fileBytes(dest);
  // The source side must stay usable by the unprivileged child (it opens it read-write for WAL).
  ::chmod(dir.file("").c_str(), 0755);
  ::chmod(src_dir.c_str(), 0777);
  ::chmod(source.c_str(), 0666);
  ::chmod(dest.c_str(), 0666);  // even a writable file: the directory is what refuses the temp file
  ::chmod(ro_dir.c_str(), 0555);

  const std::string message = failedSaveAsMessage(source, dest);
  ::chmod(ro_dir.c_str(), 0755);
  EXPECT_NE(message.find("failed"), std::string::npos) << message;
  EXPECT_NE(message.find("unchanged"), std::string::npos) << message;
  EXPECT_NE(message.find(dest), std::string::npos) << message;
  EXPECT_NE(message.find(std::strerror(EACCES)), std::string::npos) << "the OS error is named: " << message;
  EXPECT_EQ(rowsIn(dest), 3u) << "the previous file must be intact";
  EXPECT_EQ(testing::fileBytes(dest), before);
  EXPECT_EQ(entriesIn(ro_dir), 1u);
}

// Issue 7: the disk fills during Save As (RLIMIT_FSIZE in a child, SIGXFSZ ignored: the copy's writes fail
// with EFBIG). The error names the destination and the OS error, the previous file is byte-identical, no
// temporary is left (checked in the child, right after the failure), and the live writer goes on: once
// there is room again it records and saves.
TEST(SessionSaveAs, FullDiskIsAClearErrorAndTheOldFileStaysByteIdentical) {
  testing::TempDir dir;
  const std::string live = dir.file("live.slamr");
  const std::string dest = dir.file("old.slamr");
  writeSession(dest, 3);
  const std::string before = testing::fileBytes(dest);
  const auto report = testing::runInChild([&]() -> std::string {
    auto writer = SessionWriter::create(live);
    if (!writer) return "setup: " + writer.error().message;
    for (int i = 0; i < 300; ++i)
      if (!(*writer)->append(testing::sampleMeasurement(i))) return "setup: append failed";
    if (!(*writer)->flush()) return "setup: flush failed";
    if (!testing::limitFileSize(64 * 1024)) return "setup: setrlimit failed";  // the copy is ~300 kB
    auto full = (*writer)->saveAs(dest);
    if (full) return "setup: the save fitted under the limit";
    if (testing::fileBytes(dest) != before) return "the previous file changed: " + full.error().message;
    for (const auto& entry : fs::directory_iterator(dir.file("")))
      if (entry.path().filename().string().starts_with("old.slamr.")) return "a temporary was left: " + entry.path().string();
    if (!testing::limitFileSize(RLIM_INFINITY)) return "setup: cannot lift the limit";
    if (!(*writer)->append(testing::sampleMeasurement(300))) return "the writer broke after the failed save";
    auto again = (*writer)->saveAs(dest);
    return full.error().message + "\n" + (again ? "saved again" : "second save failed: " + again.error().message);
  });
  ASSERT_TRUE(report.has_value()) << "the child died: a full disk must be an error, not a crash";
  ASSERT_FALSE(report->starts_with("setup:")) << *report;
  const std::string message = report->substr(0, report->find('\n'));
  EXPECT_NE(message.find(dest), std::string::npos) << message;
  EXPECT_NE(message.find("unchanged"), std::string::npos) << message;
  EXPECT_NE(message.find(std::strerror(EFBIG)), std::string::npos) << "the OS error is named: " << message;
  EXPECT_TRUE(report->ends_with("saved again")) << *report;
  EXPECT_EQ(rowsIn(dest), 301u) << "the second save, with room again, holds everything";
  EXPECT_EQ(rowsIn(live), 301u);
}

// The same with a real ENOSPC: a 128 kB tmpfs over the destination folder (root in a mount namespace; skipped
// elsewhere, where the RLIMIT_FSIZE test above covers the path). The previous file is written into the tmpfs
// first, so the copy is what does not fit.
TEST(SessionSaveAs, NoSpaceLeftIsAClearErrorAndTheOldFileStaysByteIdentical) {
  testing::TempDir dir;
  const std::string source = dir.file("big.slamr"), small = dir.file("small.slamr");
  const std::string dest_dir = dir.file("full");
  fs::create_directory(dest_dir);
  writeSession(source, 300);  // ~300 kB
  writeSession(small, 3);
  const std::string previous = testing::fileBytes(small);
  const std::string dest = dest_dir + "/old.slamr";
  const auto message = testing::runInChild([&]() -> std::string {
    if (std::string why = testing::mountSmallTmpfs(dest_dir, 128 * 1024); !why.empty()) return why;
    {
      std::ofstream out(dest, std::ios::binary);
      out << previous;
    }
    if (testing::fileBytes(dest) != previous) return "setup: cannot write the previous file";
    auto saved = saveSessionAs(source, dest);
    if (saved) return "setup: the copy fitted";
    if (testing::fileBytes(dest) != previous) return "the previous file changed: " + saved.error().message;
    if (entriesIn(dest_dir) != 1) return "a temporary was left: " + saved.error().message;
    return saved.error().message;
  });
  ASSERT_TRUE(message.has_value()) << "the child died";
  if (message->starts_with(testing::kCannotMountTmpfs)) GTEST_SKIP() << *message;
  EXPECT_FALSE(message->starts_with("setup:")) << *message;
  EXPECT_NE(message->find(dest), std::string::npos) << *message;
  EXPECT_NE(message->find("unchanged"), std::string::npos) << *message;
  EXPECT_NE(message->find(std::strerror(ENOSPC)), std::string::npos) << "the OS error is named: " << *message;
}

TEST(SessionSaveAs, MissingDirectoryIsAClearError) {
  testing::TempDir dir;
  writeSession(dir.file("s.slamr"), 2);
  auto saved = saveSessionAs(dir.file("s.slamr"), dir.file("no/such/dir/s.slamr"));
  ASSERT_FALSE(saved);
  EXPECT_NE(saved.error().message.find("no/such/dir/s.slamr"), std::string::npos) << saved.error().message;
}

TEST(SessionSaveAs, GarbageSourceIsRefusedAndNothingIsWritten) {
  testing::TempDir dir;
  const std::string junk = dir.write("junk.slamr", std::string(4096, 'x'));
  auto saved = saveSessionAs(junk, dir.file("out.slamr"));
  ASSERT_FALSE(saved);
  EXPECT_NE(saved.error().message.find("not a SLAM-R session"), std::string::npos) << saved.error().message;
  EXPECT_FALSE(fs::exists(dir.file("out.slamr")));
}

TEST(SessionSaveAs, SavingOntoItselfKeepsTheFile) {
  testing::TempDir dir;
  writeSession(dir.file("s.slamr"), 4);
  EXPECT_TRUE(saveSessionAs(dir.file("s.slamr"), dir.file("s.slamr")));
  EXPECT_EQ(rowsIn(dir.file("s.slamr")), 4u);
}

}  // namespace
}  // namespace slamr
