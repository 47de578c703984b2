#pragma once
// Test helpers for write faults (issue 7): run a piece of code in a forked child whose writes hit a full disk
// (RLIMIT_FSIZE with SIGXFSZ ignored, so write() fails with EFBIG instead of killing the process) or a
// read-only folder. The child reports a string back; the parent checks the files it left. Forking keeps the
// limits and the mount namespace out of the test process.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace slamr::testing {

// Runs `body` in a forked child and returns what it returned, or nullopt if the child died (signal, crash).
// Keep `body` to plain writes: the child of a threaded process may only do so much.
std::optional<std::string> runInChild(const std::function<std::string()>& body);

// In the child: writes past `bytes` fail with EFBIG (the process is not signalled).
bool limitFileSize(std::uint64_t bytes);

// In the child: makes `dir` read-only for this process. Not root: chmod 0555. Root (whom chmod does not stop):
// a private mount namespace with `dir` bind-mounted read-only. Empty on success, else why it cannot be done.
std::string makeReadOnly(const std::string& dir);

// In the child, root only: a private mount namespace with a tmpfs of `bytes` on `dir` (a real ENOSPC).
// Empty on success, else why it cannot be done, prefixed with kCannotMountTmpfs.
std::string mountSmallTmpfs(const std::string& dir, std::uint64_t bytes);
inline constexpr const char* kCannotMountTmpfs = "cannot mount a tmpfs: ";

// The prefix a child returns when makeReadOnly was impossible (the test then skips that case).
inline constexpr const char* kCannotMakeReadOnly = "cannot make read-only: ";

std::string fileBytes(const std::string& path);  // empty when unreadable

}  // namespace slamr::testing
