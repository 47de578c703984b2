#include "core/io/testing/test_files.h"

#include <fstream>
#include <random>

namespace slamr::testing {

TempDir::TempDir() {
  std::random_device rd;
  const auto base = std::filesystem::temp_directory_path();
  for (;;) {
    m_path = base / ("slamr_io_test_" + std::to_string(rd()) + std::to_string(rd()));
    if (std::filesystem::create_directory(m_path)) break;
  }
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(m_path, ec);
}

std::string TempDir::write(const std::string& name, const std::string& bytes) const {
  const std::string path = file(name);
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

LogSink CollectedLog::sink() {
  return [this](LogLevel level, const std::string& message) {
    all.push_back(message);
    if (level == LogLevel::Warning || level == LogLevel::Error) warnings.push_back(message);
  };
}

bool CollectedLog::anyContains(const std::string& text) const {
  for (const auto& m : all)
    if (m.find(text) != std::string::npos) return true;
  return false;
}

std::string datasetPath(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(SLAMR_DATASETS_DIR) / name;
  return std::filesystem::exists(path) ? path.string() : std::string();
}

}  // namespace slamr::testing
