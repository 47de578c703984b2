#pragma once
// `slamr map --continue SESSION LOG`: a saved session continued by a log that starts anywhere in its mapped area.
// The session's measurements rebuild its estimator (the same grid, graph and tags, with the session's own SLAM
// options), the log's first seconds relocalise it (core/slam/relocaliser.h), and only then does the log go on
// into that one estimator from the pose found, so the map is continued, never copied. Qt-free.
#include <optional>
#include <string>

#include "app/slamr/map_job.h"
#include "core/slam/relocaliser.h"

namespace slamr::cli {

struct ContinueJobResult {
  Relocalisation relocalisation;
  std::optional<MapJobResult> map;  // only when localised: the session and the log, in the session's frame
  double log_time_shift_s = 0.0;    // added to the log's times so that they follow the session's
};

// An error for a session or log that cannot be read; a failed localisation is a result (map empty).
Result<ContinueJobResult> runContinueJob(const std::string& session_path, const std::string& log_path,
                                         const CarmenReadOptions& read, const LogSink& log,
                                         const RelocaliserOptions& relocaliser = {});

}  // namespace slamr::cli
