#pragma once
// A known RFID tag read again is an unambiguous loop closure (tag IDs are unique, so data association is never in
// doubt). The keyframe of the return is tied to the keyframe of the first read by one condition: both put the tag
// at the same place. One point fixes the position only; the heading about the tag is left to a weak prior, so the
// graph turns the robot about the tag as the other edges want.
#include <map>
#include <optional>
#include <string>

#include "core/common/pose2d.h"
#include "core/types/measurements.h"
#include "core/slam/pose_graph.h"

namespace slamr {

struct TagEdgeOptions {
  double read_sigma_m = 0.03;      // spread of the tag relative to the antenna at one read (two reads per edge)
  double heading_sigma_rad = 0.3;  // weak prior on the relative heading: a point landmark does not observe it
  double min_travel_m = 1.0;       // path since the first read before a read counts as a return
  double max_innovation_m = 2.0;   // a larger disagreement is a wrong estimate to report, not to apply
  // A return whose disagreement the two reads' spread explains (within confirm_within_sigmas of it) says that the
  // path is about right, not where it is wrong: at full weight it pulls a good path towards a noisy read (the
  // front-end edges claim more drift than a short-range front end has). It is weighted as if each read spread
  // confirm_sigma_scale times more. A larger disagreement is drift the tag sees, at full weight. BENCHMARKS.md §2.
  double confirm_within_sigmas = 2.0;
  double confirm_sigma_scale = 4.0;
};

// Where one read puts the tag, in the frame of a keyframe node.
struct TagSighting {
  int node = -1;
  double x_m = 0.0;
  double y_m = 0.0;
};

// The edge first.node → again.node whose measurement is the relative pose that puts the tag at the same place,
// at the relative heading `relative_heading_rad` (the current estimate's). Its information is the read spread
// projected onto the tag's position seen from `again.node`, plus the weak heading prior.
PoseGraphEdge tagRereadEdge(const TagSighting& first, const TagSighting& again, double relative_heading_rad,
                            const TagEdgeOptions& options);

// Remembers each tag's first sighting and turns a return to it into an edge.
class TagEdgeBuilder {
 public:
  explicit TagEdgeBuilder(const TagEdgeOptions& options) : m_options(options) {}

  // node: the newest keyframe; tag_world: where this read places the tag (map frame); path_m: path driven so far.
  // Returns an edge when the read is a return to a known tag; a first read is remembered and gives none.
  std::optional<PoseGraphEdge> observe(const TagRead& read, const PoseGraph& graph, int node, const Pose2D& tag_world,
                                       double path_m);

  // The tag's object moved (tag_consistency.h): this read becomes its first sighting, so later returns close
  // loops against the new place and never against the old one.
  void restartAt(const TagRead& read, const PoseGraph& graph, int node, const Pose2D& tag_world, double path_m);

  int edgesMade() const { return m_edges_made; }
  int rejected() const { return m_rejected; }
  int confirming() const { return m_confirming; }  // edges down-weighted as within the read spread

 private:
  struct FirstRead {
    TagSighting sighting;
    double path_m = 0.0;
  };

  TagEdgeOptions m_options;
  std::map<std::string, FirstRead> m_first;
  int m_edges_made = 0;
  int m_rejected = 0;  // returns whose disagreement exceeded max_innovation_m
  int m_confirming = 0;
};

}  // namespace slamr
