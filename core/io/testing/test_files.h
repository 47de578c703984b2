#pragma once
// Test helpers for the io tests: a private temporary folder and a LogSink that keeps messages.
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/log_sink.h"

namespace slamr::testing {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (m_path / name).string(); }
  // Writes bytes to name and returns the full path.
  std::string write(const std::string& name, const std::string& bytes) const;

 private:
  std::filesystem::path m_path;
};

struct CollectedLog {
  std::vector<std::string> warnings;  // Warning and Error messages
  std::vector<std::string> all;
  LogSink sink();
  bool anyContains(const std::string& text) const;
};

// Path of a file in SLAMR_DATASETS_DIR, or empty if it does not exist.
std::string datasetPath(const std::string& name);

}  // namespace slamr::testing
