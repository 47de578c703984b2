// Issue 7: the map/export writers (everything goes through AtomicFileSink) on a full disk and in a read-only
// folder: the error names the file and the OS error, the file that was there is byte-identical afterwards, no
// temporary is left, and the writer goes on working once the fault is gone. The faults are made in a forked
// child (write_faults.h); the child reports the error text back.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/io/file_sink.h"
#include "core/io/map_export.h"
#include "core/io/testing/test_files.h"
#include "core/io/testing/write_faults.h"

namespace slamr {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

GridSnapshot someMap() {
  GridSnapshot grid;
  grid.width_cells = 400;
  grid.height_cells = 300;
  grid.resolution_m = 0.05;
  grid.cells.resize(static_cast<std::size_t>(grid.width_cells) * static_cast<std::size_t>(grid.height_cells));
  for (std::size_t i = 0; i < grid.cells.size(); ++i)
    grid.cells[i] = static_cast<std::uint16_t>((i * 2654435761u) >> 16);  // incompressible-ish
  return grid;
}

std::size_t filesIn(const std::string& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// The map export in the child under `fault`; returns its error message ("" when it succeeded).
std::optional<std::string> exportInChild(const std::string& pgm_path, const std::function<std::string()>& fault) {
  return testing::runInChild([&]() -> std::string {
    if (std::string why = fault(); !why.empty()) return why;
    auto written = exportMapPgmYaml(someMap(), pgm_path, diskSinkFactory());
    // Reaching this line at all is the point: the fault is an error value, not a signal or a crash.
    return written ? "succeeded" : written.error().message;
  });
}

TEST(WriteFaults, FullDiskNamesTheFileAndTheOsErrorAndKeepsTheOldFile) {
  TempDir dir;
  const std::string pgm = dir.write("map.pgm", "P5 the previous map, which must survive\n");
  const std::string before = testing::fileBytes(pgm);
  const auto message = exportInChild(pgm, [] { return testing::limitFileSize(4096) ? "" : "setrlimit failed"; });
  ASSERT_TRUE(message.has_value()) << "the child died: a full disk must be an error, not a crash";
  EXPECT_NE(message->find(pgm), std::string::npos) << *message;
  EXPECT_NE(message->find(std::strerror(EFBIG)), std::string::npos) << *message;
  EXPECT_EQ(testing::fileBytes(pgm), before);
  EXPECT_EQ(filesIn(dir.file("")), 1u) << "a temporary file was left behind";
  // Without the limit (this process) the same export works.
  ASSERT_TRUE(exportMapPgmYaml(someMap(), pgm, diskSinkFactory()));
  EXPECT_NE(testing::fileBytes(pgm), before);
}

TEST(WriteFaults, ReadOnlyFolderNamesTheFileAndTheOsErrorAndKeepsTheOldFile) {
  TempDir dir;
  const std::string pgm = dir.write("map.pgm", "P5 the previous map, which must survive\n");
  const std::string before = testing::fileBytes(pgm);
  const std::string folder = dir.file("");
  const auto message = exportInChild(pgm, [&] { return testing::makeReadOnly(folder); });
  ASSERT_TRUE(message.has_value()) << "the child died";
  if (message->starts_with(testing::kCannotMakeReadOnly))
    GTEST_SKIP() << *message << " (root here, and no mount namespace: the same error path is tested by FullDisk)";
  EXPECT_NE(message->find(pgm), std::string::npos) << *message;
  const bool os_error = message->find(std::strerror(EROFS)) != std::string::npos ||
                        message->find(std::strerror(EACCES)) != std::string::npos;
  EXPECT_TRUE(os_error) << *message;
  EXPECT_EQ(testing::fileBytes(pgm), before);
  EXPECT_EQ(filesIn(folder), 1u);
}

}  // namespace
}  // namespace slamr
