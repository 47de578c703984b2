#include "core/sim/id12_model.h"

#include <cmath>

namespace slamr::sim {

Id12Model::Id12Model(const Id12Options& options, std::uint64_t seed)
    : m_options(options), m_rng(seed), m_pass_rng(seed ^ 0x1D12BADC0FFEE000ull) {}

bool Id12Model::passMissed(const PlacedTag& tag) {
  if (tag.id != m_pass_tag) {
    m_pass_tag = tag.id;
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    m_pass_missed = m_options.pass_miss_probability > 0.0 && uniform(m_pass_rng) < m_options.pass_miss_probability;
  }
  return m_pass_missed;
}

Vec2 Id12Model::readerPosition(const Pose2D& robot_pose) const {
  Vec2 p;
  robot_pose.transformPoint(m_options.mount.x_m, m_options.mount.y_m, p.x_m, p.y_m);
  return p;
}

const PlacedTag* Id12Model::tagInField(const WorldGeometry& world, Vec2 reader) const {
  const PlacedTag* nearest = nullptr;
  double best = m_options.read_range_m;
  for (const PlacedTag& tag : world.tags()) {
    const double d = std::hypot(tag.position.x_m - reader.x_m, tag.position.y_m - reader.y_m);
    if (d <= best) {
      best = d;
      nearest = &tag;
    }
  }
  return nearest;
}

std::optional<TagDetection> Id12Model::update(const WorldGeometry& world, const Pose2D& robot_pose, double time_s) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const bool missed = uniform(m_rng) < m_options.miss_probability;  // drawn every poll: stable sequences
  const PlacedTag* tag = tagInField(world, readerPosition(robot_pose));
  if (!tag) {
    m_in_field.clear();
    m_pass_tag.clear();
    return std::nullopt;
  }
  if (passMissed(*tag) || missed) return std::nullopt;
  const double since = m_last_report_s ? time_s - *m_last_report_s : std::numeric_limits<double>::infinity();
  if (tag->id == m_in_field) {
    if (!m_options.repeat_while_in_field || since < m_options.repeat_interval_s) return std::nullopt;
    m_last_report_s = time_s;
    return TagDetection{time_s, tag->id, true, tag->position};
  }
  if (since < m_options.min_gap_between_tags_s) return std::nullopt;  // tried again at the next poll
  m_in_field = tag->id;
  m_last_report_s = time_s;
  return TagDetection{time_s, tag->id, false, tag->position};
}

}  // namespace slamr::sim
