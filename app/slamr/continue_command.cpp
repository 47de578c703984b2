#include "app/slamr/continue_command.h"

#include <cstdio>
#include <filesystem>

#include "app/slamr/continue_job.h"

namespace slamr::cli {

namespace {

constexpr int kNotLocalised = 2;  // apart from 1 (bad arguments, unreadable files) for scripts

std::string continueTitle(const std::string& session_path) {
  return std::filesystem::path(session_path).filename().string() + ": SLAM-R map, continued";
}

}  // namespace

int runMapContinue(const std::string& session_path, const std::string& log_path, const std::string& out_dir,
                   const CarmenReadOptions& read, const TagNames& names, const LogSink& log) {
  auto job = runContinueJob(session_path, log_path, read, log);
  if (!job) {
    std::fprintf(stderr, "slamr map: %s\n", job.error().message.c_str());
    return 1;
  }
  const Relocalisation& found = job->relocalisation;
  if (!job->map) {
    std::fprintf(stderr, "slamr map: %s; no map written\n", found.describe().c_str());
    return kNotLocalised;
  }
  std::printf("%s; start %.3f %.3f %.3f in the session's map\n", found.describe().c_str(), found.start_map.x_m,
              found.start_map.y_m, found.start_map.heading_rad);
  if (job->log_time_shift_s > 0.0)
    std::printf("the log's times follow the session's: shifted by %.3f s\n", job->log_time_shift_s);
  if (auto written = writeMapOutputs(out_dir, *job->map, names, continueTitle(session_path)); !written) {
    std::fprintf(stderr, "slamr map: %s\n", written.error().message.c_str());
    return 1;
  }
  return 0;
}

}  // namespace slamr::cli
