// A recording child process is killed with SIGKILL; the session must reopen with every row committed well
// before the kill, intact, and flagged for recovery.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <thread>

#include <gtest/gtest.h>

#include "core/io/session/session_reader.h"
#include "core/io/session/testing/session_test_util.h"
#include "core/io/session/session_writer.h"
#include "core/io/testing/test_files.h"

namespace slamr {
namespace {

using namespace std::chrono_literals;

// Child side: never returns. Reports progress as int32 counts on `fd`; -1 on failure.
[[noreturn]] void recordInChild(const std::string& path, int fd, int stop_after) {
  auto report = [fd](std::int32_t n) { (void)!::write(fd, &n, sizeof n); };
  auto writer = SessionWriter::create(path);  // default options: commits at least once per second
  if (!writer) {
    report(-1);
    ::_exit(1);
  }
  for (int i = 0;; ++i) {
    if (i == stop_after) {
      report(i);
      for (;;) ::pause();  // a quiet stream: only the background commit can save these rows
    }
    if (!(*writer)->append(testing::sampleMeasurement(i))) {
      report(-1);
      ::_exit(1);
    }
    if ((i + 1) % 20 == 0) report(i + 1);
    std::this_thread::sleep_for(1ms);  // a sensor rate, not a disk-filling loop
  }
}

// Owns the forked recorder. A failed assertion returns from the test early: the child must not outlive it,
// or it keeps the test's output pipe open and ctest waits for the 900 s timeout instead of showing the failure.
struct Child {
  pid_t pid = -1;
  int fd = -1;
  Child() = default;
  Child(pid_t child_pid, int read_fd) : pid(child_pid), fd(read_fd) {}
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
    if (fd >= 0) ::close(fd);
  }
};

Child startChild(const std::string& path, int stop_after) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    recordInChild(path, fds[1], stop_after);
  }
  ::close(fds[1]);
  return {pid, fds[0]};
}

std::int32_t readCount(int fd) {
  std::int32_t n = -1;
  return ::read(fd, &n, sizeof n) == sizeof n ? n : -1;
}

void killChild(Child& child) {
  ::kill(child.pid, SIGKILL);
  int status = 0;
  ::waitpid(child.pid, &status, 0);
  ::close(child.fd);
  child.pid = -1;
  child.fd = -1;
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
}

void expectIntactPrefix(const SessionData& data) {
  EXPECT_EQ(data.skipped_rows, 0u);
  for (std::size_t i = 0; i < data.measurements.size(); ++i) {
    ASSERT_TRUE(testing::sameMeasurement(data.measurements[i], testing::sampleMeasurement(static_cast<int>(i)))) << i;
  }
}

TEST(SessionCrash, KilledWhileStreamingKeepsRowsOlderThanTheCommitInterval) {
  testing::TempDir dir;
  const std::string path = dir.file("crash.slamr");
  Child child = startChild(path, -1);
  ASSERT_GT(child.pid, 0);
  std::int32_t appended = 0;
  while (appended >= 0 && appended < 300) appended = readCount(child.fd);
  ASSERT_GE(appended, 300) << "child failed to record";
  // Everything appended so far is older than the kill by 3 s: three commit intervals of slack.
  std::this_thread::sleep_for(3s);
  killChild(child);

  auto recovery = needsRecovery(path);
  ASSERT_TRUE(recovery) << recovery.error().message;
  EXPECT_TRUE(*recovery);
  auto data = SessionReader::open(path);
  ASSERT_TRUE(data) << data.error().message;
  EXPECT_FALSE(data->clean_shutdown);
  EXPECT_GE(data->measurements.size(), static_cast<std::size_t>(appended));
  expectIntactPrefix(*data);
}

TEST(SessionCrash, QuietStreamIsCommittedByTheBackgroundThread) {
  testing::TempDir dir;
  const std::string path = dir.file("quiet.slamr");
  constexpr int kRows = 25;
  Child child = startChild(path, kRows);
  ASSERT_GT(child.pid, 0);
  std::int32_t n = 0;
  while (n >= 0 && n < kRows) n = readCount(child.fd);
  ASSERT_EQ(n, kRows) << "child failed to record";
  // No further append will come; poll (generously) until the open batch has been committed.
  std::size_t seen = 0;
  for (int attempt = 0; attempt < 200 && seen < kRows; ++attempt) {
    std::this_thread::sleep_for(100ms);
    if (auto data = SessionReader::open(path)) seen = data->measurements.size();
  }
  killChild(child);
  auto data = SessionReader::open(path);
  ASSERT_TRUE(data) << data.error().message;
  EXPECT_EQ(data->measurements.size(), static_cast<std::size_t>(kRows));
  EXPECT_TRUE(*needsRecovery(path));
  expectIntactPrefix(*data);

  // Recovery: continue the session, close it, and the flag clears.
  auto writer = SessionWriter::openExisting(path);
  ASSERT_TRUE(writer) << writer.error().message;
  ASSERT_TRUE((*writer)->close());
  EXPECT_FALSE(*needsRecovery(path));
}

}  // namespace
}  // namespace slamr
