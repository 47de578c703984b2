#include "core/slam/global_localizer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/slam/branch_and_bound_matcher.h"

namespace slamr {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr std::uint16_t kOccupiedBelow = GridSnapshot::kUnknown / 2;  // cells darker than half-unknown are walls

const char* verdictText(LocalizationVerdict v) {
  switch (v) {
    case LocalizationVerdict::kAccepted: return "localised";
    case LocalizationVerdict::kLowScore: return "not localised: no place in the map fits the scan well enough";
    case LocalizationVerdict::kAmbiguous: return "not localised: ambiguous, another place fits almost as well";
    case LocalizationVerdict::kNotFree: return "not localised: the best fit stands in a wall or unseen space";
    case LocalizationVerdict::kNoMap: return "not localised: the saved map has no walls";
    case LocalizationVerdict::kNoPoints: return "not localised: the scan has no hits";
  }
  return "not localised";
}

}  // namespace

std::string GlobalLocalization::describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s (score %.2f, rival %.2f)", verdictText(verdict), score, rival_score);
  return buf;
}

GlobalLocalizer::GlobalLocalizer(const GridSnapshot& map, const GlobalLocalizerOptions& options)
    : m_map(map), m_options(options) {
  std::vector<Point2f> walls;
  for (int row = 0; row < map.height_cells; ++row) {
    for (int col = 0; col < map.width_cells; ++col) {
      if (map.at(col, row) >= kOccupiedBelow) continue;
      walls.push_back({static_cast<float>(map.origin_x_m + (col + 0.5) * map.resolution_m),
                       static_cast<float>(map.origin_y_m + (row + 0.5) * map.resolution_m)});
    }
  }
  if (walls.empty()) return;
  const double margin = 3.0 * options.field_sigma_m;
  m_field.emplace(map.resolution_m, map.origin_x_m - margin, map.origin_y_m - margin,
                  map.origin_x_m + map.width_cells * map.resolution_m + margin,
                  map.origin_y_m + map.height_cells * map.resolution_m + margin);
  m_field->addPoints(Pose2D{}, walls, options.field_sigma_m);
}

// The pose's cell, or most of its 3 × 3 neighbourhood, was seen free: the robot cannot stand in a wall or in
// space the map never saw.
bool GlobalLocalizer::standsOnFree(const Pose2D& pose) const {
  const int col = static_cast<int>(std::floor((pose.x_m - m_map.origin_x_m) / m_map.resolution_m));
  const int row = static_cast<int>(std::floor((pose.y_m - m_map.origin_y_m) / m_map.resolution_m));
  int free = 0, total = 0;
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const int c = col + dc, r = row + dr;
      ++total;
      if (c >= 0 && r >= 0 && c < m_map.width_cells && r < m_map.height_cells &&
          m_map.at(c, r) > GridSnapshot::kUnknown + (GridSnapshot::kFree - GridSnapshot::kUnknown) / 2)
        ++free;
    }
  }
  return free >= m_options.min_free_fraction * total;
}

// Verdict on a search's best pose and its best distinct rival.
GlobalLocalization GlobalLocalizer::judge(const std::vector<Point2f>& hits_robot, const Pose2D& best, double score,
                                          double rival_score) const {
  GlobalLocalization out;
  out.score = score;
  out.rival_score = rival_score;
  out.pose = best;
  if (score < m_options.min_score) {
    out.verdict = LocalizationVerdict::kLowScore;
    return out;
  }
  out.pose = refineOnField(*m_field, hits_robot, best, 10);
  if (rival_score >= m_options.max_rival_ratio * score) {
    out.verdict = LocalizationVerdict::kAmbiguous;
  } else if (!standsOnFree(out.pose)) {
    out.verdict = LocalizationVerdict::kNotFree;
  } else {
    out.verdict = LocalizationVerdict::kAccepted;
  }
  return out;
}

// One branch-and-bound search of ±window_xy_m × ±window_heading_rad around centre; the pose is not refined.
GlobalLocalization GlobalLocalizer::searchWindow(const std::vector<Point2f>& hits_robot, const Pose2D& centre,
                                                 double window_xy_m, double window_heading_rad) const {
  BranchAndBoundOptions search;
  search.window_xy_m = window_xy_m;
  search.window_heading_rad = window_heading_rad;
  search.min_score = m_options.min_score;
  search.exclusion_xy_m = m_options.exclusion_xy_m;
  search.exclusion_heading_rad = m_options.exclusion_heading_rad;
  const BranchAndBoundMatcher matcher(*m_field, search);
  // Rivals down to a fraction of the winner are searched for, so the margin is measured, not assumed.
  const BranchAndBoundResult match = matcher.match(hits_robot, centre, 0.5 * m_options.max_rival_ratio);
  GlobalLocalization out;
  out.verdict = match.found ? LocalizationVerdict::kAccepted : LocalizationVerdict::kLowScore;
  out.pose = match.pose;
  out.score = match.found ? match.score : 0.0;
  out.rival_score = match.found ? match.rival_score : 0.0;
  return out;
}

// The tag prior with the reader's side known, as sectors round the saved tag: a robot standing in the sector at
// direction phi from the tag sees it at bearing phi + pi - heading, so each sector's headings are the ones that
// put the tag on the reader's side. The best sector wins; the rival is its own sector's, or another sector's best
// when that lies apart from the winner (a neighbouring sector's best is often the winner itself).
GlobalLocalization GlobalLocalizer::searchReaderSide(const std::vector<Point2f>& hits_robot,
                                                     const TagPrior& tag) const {
  constexpr int kSectors = 8;
  const double half_sector = kPi / kSectors;
  const double reach_m = m_options.tag_window_m;
  std::vector<GlobalLocalization> sectors;
  for (int k = 0; k < kSectors; ++k) {
    const double phi = 2.0 * kPi * k / kSectors;
    const Pose2D centre{tag.x_m + 0.5 * reach_m * std::cos(phi), tag.y_m + 0.5 * reach_m * std::sin(phi),
                        normalizeAngle(phi + kPi - *tag.bearing_rad)};
    sectors.push_back(searchWindow(hits_robot, centre, 0.5 * reach_m, tag.bearing_tolerance_rad + half_sector));
  }
  const auto best =
      std::max_element(sectors.begin(), sectors.end(), [](const auto& a, const auto& b) { return a.score < b.score; });
  double rival = best->rival_score;
  for (const GlobalLocalization& other : sectors) {
    const Pose2D apart = relativePose(best->pose, other.pose);
    if (apart.translationNorm_m() > m_options.exclusion_xy_m ||
        std::abs(apart.heading_rad) > m_options.exclusion_heading_rad)
      rival = std::max(rival, other.score);
  }
  return judge(hits_robot, best->pose, best->score, rival);
}

GlobalLocalization GlobalLocalizer::localize(const std::vector<Point2f>& hits_robot,
                                             const std::optional<TagPrior>& tag) const {
  GlobalLocalization out;
  if (!m_field) return out;
  if (hits_robot.empty()) {
    out.verdict = LocalizationVerdict::kNoPoints;
    return out;
  }
  if (tag && tag->bearing_rad) return searchReaderSide(hits_robot, *tag);
  GlobalLocalization found;
  if (tag) {
    found = searchWindow(hits_robot, {tag->x_m, tag->y_m, 0.0}, m_options.tag_window_m, kPi);
  } else {
    const double half_w = 0.5 * m_field->width() * m_field->resolution_m();
    const double half_h = 0.5 * m_field->height() * m_field->resolution_m();
    const Pose2D centre{m_field->originX_m() + half_w, m_field->originY_m() + half_h, 0.0};
    found = searchWindow(hits_robot, centre, std::max(half_w, half_h), kPi);
  }
  return judge(hits_robot, found.pose, found.score, found.rival_score);
}

}  // namespace slamr
