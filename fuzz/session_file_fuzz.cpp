// A whole session file as it could arrive from another machine or a damaged disk. SQLite checks its own pages;
// what this target reaches is our side: the schema check, the format version, the measurement/map/tag rows and
// the options text. Invariants: never a crash, and a file that opens gives counts that add up.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/io/session/session_reader.h"
#include "fuzz/fuzz_support.h"

namespace {

std::string scratchPath() {
  return "/tmp/slamr_fuzz_session_" + std::to_string(::getpid()) + ".slamr";
}

void removeWithSidecars(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) std::remove((path + suffix).c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = scratchPath();
  removeWithSidecars(path);
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const slamr::LogSink log = [](slamr::LogLevel, const std::string& message) { SLAMR_FUZZ_CHECK(!message.empty()); };
  const auto session = slamr::SessionReader::open(path, log);
  if (session) {
    SLAMR_FUZZ_CHECK(session->format_version >= 1);
    if (session->map) {
      const auto& map = *session->map;
      SLAMR_FUZZ_CHECK(map.cells.size() == static_cast<std::size_t>(map.width_cells) * map.height_cells);
    }
  } else {
    SLAMR_FUZZ_CHECK(!session.error().message.empty());
  }
  (void)slamr::needsRecovery(path);
  removeWithSidecars(path);
  return 0;
}
