#pragma once
// The localisation phase of a run that starts somewhere in a saved map: fed the first seconds' scans, odometry
// and tag reads, it maps them with a short local tinySLAM (its frame starts as the odometry frame), merges the
// hits into a submap (scan_submap.h) and searches the whole saved map with it (global_localizer.h) as the robot
// drives: first at once, then each time the robot has moved or turned enough for the submap to hold new
// structure. A read of a tag the saved map knows makes the next search a tag-prior one. It stops at the first
// accepted result, or gives up after a fixed span of data time with the last search's reason. Decided on the
// data alone, never on a clock, so the same run always localises the same way.
#include <optional>
#include <string>
#include <vector>

#include "core/slam/estimator_runner.h"
#include "core/slam/global_localizer.h"
#include "core/slam/scan_submap.h"
#include "core/types/landmark.h"
#include "core/types/slam_options.h"

namespace slamr {

// The whole-map search of a submap accepts a lower mean likelihood than one scan's (global_localizer.h's 0.55):
// the submap reaches farther and holds surfaces the saved run saw from elsewhere or never saw. Measured at the
// true pose in generated worlds (seeds 3, 4, 6), drives' submaps scored 0.50-0.54 after a second of driving, and
// the search refused them as "no place fits" though the best fit was the right one. The rival margin, not the
// score, is what refuses a wrong place.
inline GlobalLocalizerOptions submapSearchOptions() {
  GlobalLocalizerOptions options;
  options.min_score = 0.45;
  return options;
}

struct RelocaliserOptions {
  double give_up_after_s = 10.0;  // data time from the first scan: "within 10 s of driving" (issue 18)
  double retry_travel_m = 0.5;    // a new search once the robot has moved this far since the last one...
  double retry_turn_rad = 0.6;    // ...or turned this much
  double submap_cell_m = 0.08;    // the submap keeps one hit per cell of this size
  GlobalLocalizerOptions search = submapSearchOptions();
};

enum class RelocaliserState { kLocalising, kLocalised, kFailed };

struct Relocalisation {
  RelocaliserState state = RelocaliserState::kLocalising;
  GlobalLocalization last;  // the last search (the accepted one when localised)
  Pose2D map_from_local;    // localised: map pose = map_from_local × local pose (the local frame ≈ odometry's)
  Pose2D start_map;         // localised: where the run's first scan was, in the saved map's frame
  double elapsed_s = 0.0;   // data time from the first scan to the decision
  int searches = 0;
  std::string reason;            // failed: why ("no search was accepted", "the data ended")
  std::string describe() const;  // "localised (score 0.81, rival 0.40) after 3.2 s, 4 searches" / the failure
};

class Relocaliser {
 public:
  Relocaliser(const GridSnapshot& saved_map, std::vector<Landmark> saved_tags, const SlamOptions& local_slam,
              const RelocaliserOptions& options = {});

  void push(const Measurement& measurement);  // arrival order; ignored once decided
  void finish();  // the data ended: what waits is processed; still undecided → failed, saying so
  bool decided() const { return m_result.state != RelocaliserState::kLocalising; }
  const Relocalisation& result() const { return m_result; }

 private:
  struct Prior {
    TagPrior tag;
    std::optional<Pose2D> anchor_local;  // the robot's local pose at the first scan after the read
    double read_time_s = 0.0;
  };

  void onScan(const LaserScan& scan, const ScanUpdate& update);
  void noteTagRead(const TagRead& read);
  bool searchDue(const Pose2D& pose) const;
  void search(const Pose2D& pose_local);
  void accept(const GlobalLocalization& found, const Pose2D& anchor_local);
  void fail(const std::string& why);

  GlobalLocalizer m_localizer;
  std::vector<Landmark> m_saved_tags;
  RelocaliserOptions m_options;
  EstimatorRunner m_local;
  ScanSubmap m_submap;
  double m_read_bearing_rad;  // where a read tag lies from the robot: the reader's side
  std::optional<Prior> m_prior;
  bool m_prior_searched = false;
  std::optional<Pose2D> m_first_local;  // the local pose of the run's first scan
  std::optional<Pose2D> m_last_search_local;
  double m_first_time_s = 0.0;
  Relocalisation m_result;
};

}  // namespace slamr
