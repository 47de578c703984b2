#pragma once
// Every tunable of the estimator, one plain struct per module, nested as the modules are (as Cartographer's
// trajectory builder options hold the local builder's, which hold the scan matcher's). Each module reads only
// its own part. Defaults are the ones docs/algorithm.md measured. Member names are unique across the parts and
// are the keys of every text form (session, settings, command line), so nesting changed no file format.
#include "core/types/back_end_options.h"
#include "core/types/front_end_options.h"
#include "core/types/tag_options.h"

namespace slamr {

struct SlamOptions {
  FrontEndOptions front_end;  // map, pose search, scan integration (core/slam/local_trajectory_builder.h)
  BackEndOptions back_end;    // keyframes, loop search, optimisation, pruning (core/slam/pose_graph_back_end.h)
  TagOptions tags;            // RFID landmarks (core/slam/rfid_landmarks.h)
};

}  // namespace slamr
