#pragma once
// Coming back to a saved map from anywhere: where in the whole map is the robot, from one scan (or a few scans
// merged in the robot frame) and no guess? A multi-resolution branch-and-bound search (branch_and_bound_matcher.h)
// over every position of the map × every heading, scored as loop closure scores (the mean likelihood of the hits).
// A tag read whose tag the saved session knows is a strong prior: the search shrinks to the ring the reader can
// be in around that tag. A result is accepted only above a score AND clearly ahead of the best distinct rival, so
// a symmetric room or a scan of one bare wall is refused rather than localised wrongly. A rival that scores close
// is still ruled out when it puts clearly more hits on floor the map saw free than the winner does (a room that
// is symmetric but for its furniture).
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/branch_and_bound_matcher.h"
#include "core/slam/free_space_contradiction.h"
#include "core/slam/likelihood_field.h"
#include "core/slam/scan_points.h"
#include "core/types/grid_snapshot.h"

namespace slamr {

struct GlobalLocalizerOptions {
  double field_sigma_m = 0.05;          // the walls' spread in the likelihood field (loop closure's)
  double min_score = 0.55;              // mean likelihood a localisation needs at all
  double max_rival_ratio = 0.85;        // the best distinct rival must score below this × the winner
  double exclusion_xy_m = 0.5;          // a rival is distinct farther than this from the winner...
  double exclusion_heading_rad = 0.35;  // ...or turned more than this
  double tag_window_m = 0.6;       // with a tag prior: search ±this around the tag (the robot is 0.25-0.4 m off it)
  double min_free_fraction = 0.5;  // the pose found must stand on a cell the map saw as free (not in a wall)
  // Close rivals (within max_rival_ratio) are ruled out by the hits each puts on seen-free floor
  // (free_space_contradiction.h): when every one puts at least this many more there than the winner, and this
  // fraction of the hits.
  int max_rivals = 5;  // rivals looked for at once; with this many close ones there may be more: ambiguous
  int min_contradicted_more = 10;
  double min_contradicted_more_fraction = 0.015;
  double max_winner_contradicted_fraction = 0.05;  // and the winner itself must contradict almost nothing
  ContradictionOptions contradiction;
};

struct TagPrior {
  TagPrior() = default;
  TagPrior(double tag_x_m, double tag_y_m) : x_m(tag_x_m), y_m(tag_y_m) {}
  double x_m = 0.0;  // where the saved session keeps the read tag (map frame)
  double y_m = 0.0;
  // The side the reader is on: the tag's bearing in the robot frame at the read (the antenna's, -90 degrees for
  // one on the right). With it only poses that put the saved tag on that side, within bearing_tolerance_rad, are
  // searched: a pose with the tagged object on the robot's other side is neither the answer nor a rival.
  std::optional<double> bearing_rad;
  double bearing_tolerance_rad = 1.2;  // the object's centre, not the tag, is saved; passes are oblique
};

enum class LocalizationVerdict { kAccepted, kLowScore, kAmbiguous, kNotFree, kNoMap, kNoPoints };

struct GlobalLocalization {
  LocalizationVerdict verdict = LocalizationVerdict::kNoMap;
  Pose2D pose;  // best pose (map frame), also when refused
  double score = 0.0;
  double rival_score = 0.0;  // best distinct rival (0 when none came near)
  int rivals_ruled_out = 0;  // close places the free space ruled out (0: the scores alone decided)
  bool accepted() const { return verdict == LocalizationVerdict::kAccepted; }
  std::string describe() const;  // "localised (score 0.81, rival 0.52)" / "not localised: ambiguous (…)"
};

class GlobalLocalizer {
 public:
  // Renders the saved map's occupied cells into a likelihood field once; localize() may then run many times.
  GlobalLocalizer(const GridSnapshot& map, const GlobalLocalizerOptions& options = {});

  GlobalLocalization localize(const std::vector<Point2f>& hits_robot,
                              const std::optional<TagPrior>& tag = std::nullopt) const;

 private:
  struct Search {
    bool found = false;
    ScoredPose best;
    std::vector<ScoredPose> rivals;  // best first
  };
  bool standsOnFree(const Pose2D& pose) const;
  bool apart(const Pose2D& a, const Pose2D& b) const;
  bool freeSpaceConfirmsWinner(const std::vector<Point2f>& hits_robot, const std::vector<ScoredPose>& candidates) const;
  GlobalLocalization judge(const std::vector<Point2f>& hits_robot, const Search& search) const;
  Search searchWindow(const std::vector<Point2f>& hits_robot, const Pose2D& centre, double window_xy_m,
                      double window_heading_rad) const;
  GlobalLocalization searchReaderSide(const std::vector<Point2f>& hits_robot, const TagPrior& tag) const;

  GridSnapshot m_map;
  GlobalLocalizerOptions m_options;
  std::optional<LikelihoodField> m_field;  // none for an empty map
};

}  // namespace slamr
