#pragma once
// Loads a whole session file back, and tells whether a session was left open by a crash.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/common/log_sink.h"
#include "core/common/result.h"
#include "core/io/session/relocalisation_record.h"
#include "core/io/session/slam_options_text.h"
#include "core/io/tag_csv.h"
#include "core/io/trajectory_io.h"
#include "core/types/grid_snapshot.h"
#include "core/types/measurements.h"
#include "core/types/slam_options.h"

namespace slamr {

struct SessionData {
  int format_version = 0;
  bool clean_shutdown = true;           // false: the writer never closed it (crash, kill)
  std::vector<Measurement> measurements;  // in recording order
  std::vector<TagRecord> tags;           // ordered by tag ID
  std::vector<TimedPose> trajectory;
  std::vector<RelocalisationRecord> relocalisations;  // (v3) continued runs, in decision order; none before v3
  std::optional<GridSnapshot> map;
  SlamOptions options;                   // from params "slam.*"; defaults for keys not there
  KeyValues params;                      // every other parameter, ordered by key
  std::size_t skipped_rows = 0;          // corrupt measurement rows and bad options, each logged
};

class SessionReader {
 public:
  // Not a database, not a SLAM-R session, or a newer format → an error naming the file.
  static Result<SessionData> open(const std::string& path, const LogSink& log = {});
};

// True when the session was opened for writing and never closed: offer to recover it.
Result<bool> needsRecovery(const std::string& path);

}  // namespace slamr
