#pragma once
// ID Innovations ID-12 as a sensor model: which tag (if any) is within read range of the reader's mount
// point, with the reader's minimum gap between two different tags. Deterministic for a fixed seed.
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "core/common/pose2d.h"
#include "core/sim/world_geometry.h"

namespace slamr::sim {

struct Id12Options {
  double read_range_m = 0.12;             // ID-12LA with an ISO card
  Pose2D mount{0.0, -0.25, -std::numbers::pi / 2};  // on the robot's right side, facing out
  double min_gap_between_tags_s = 0.13;   // the reader's fastest switch from one tag to another
  bool repeat_while_in_field = false;     // some firmware re-sends a tag that stays in the field
  double repeat_interval_s = 0.5;
  double miss_probability = 0.0;          // chance that a poll misses a tag in range
  // Chance that a whole pass goes unread (realistic profile; the paper: "at times, the reader could not detect
  // the label"): drawn once when a tag enters the field, on a stream of its own.
  double pass_miss_probability = 0.0;
};

struct TagDetection {
  double time_s = 0.0;
  std::string tag_id;
  bool reread = false;  // the same tag, still in the field, reported again
  Vec2 tag_position;    // ground truth, for tests and evaluation
};

class Id12Model {
 public:
  Id12Model(const Id12Options& options, std::uint64_t seed);

  // Poll the field at time_s with the robot at robot_pose; returns a read when the reader would send one.
  std::optional<TagDetection> update(const WorldGeometry& world, const Pose2D& robot_pose, double time_s);

  // The reader's antenna in the world frame.
  Vec2 readerPosition(const Pose2D& robot_pose) const;

  const Id12Options& options() const { return m_options; }

 private:
  const PlacedTag* tagInField(const WorldGeometry& world, Vec2 reader) const;

  Id12Options m_options;
  bool passMissed(const PlacedTag& tag);

  std::mt19937_64 m_rng;
  std::mt19937_64 m_pass_rng;
  std::string m_pass_tag;  // the tag in the field at the last poll, read or not
  bool m_pass_missed = false;
  std::string m_in_field;  // the tag last reported and still in the field; empty when none
  std::optional<double> m_last_report_s;
};

}  // namespace slamr::sim
