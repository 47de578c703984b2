#include "core/slam/global_localizer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/slam/free_space_contradiction.h"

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
  // A close rival that the free space ruled out says why the near tie was not refused.
  if (rivals_ruled_out > 0)
    return std::string(buf) + ", " + std::to_string(rivals_ruled_out) + " close rival" +
           (rivals_ruled_out == 1 ? "" : "s") + " ruled out by hits on open floor";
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
      ++total;
      if (seenFree(m_map, col + dc, row + dr)) ++free;
    }
  }
  return free >= m_options.min_free_fraction * total;
}

// Whether the free space confirms the winner over its close rivals (each polished): the winner puts almost no hits
// on seen-free floor, and every rival clearly more. It only ever confirms the best-scoring place: letting it pick
// a lower-scoring rival took a quarter-turn copy of a near-symmetric room once in 280 random starts (the true
// place's submap, blurred by the drive, contradicted more there).
bool GlobalLocalizer::freeSpaceConfirmsWinner(const std::vector<Point2f>& hits_robot,
                                              const std::vector<ScoredPose>& candidates) const {
  const double n = static_cast<double>(hits_robot.size());
  const auto contradicted = [&](const ScoredPose& c) {
    return contradictedHits(m_map, *m_field, hits_robot, c.pose, m_options.contradiction);
  };
  const int own = contradicted(candidates.front());
  if (own > m_options.max_winner_contradicted_fraction * n) return false;
  const double more = std::max<double>(m_options.min_contradicted_more, m_options.min_contradicted_more_fraction * n);
  return std::all_of(candidates.begin() + 1, candidates.end(),
                     [&](const ScoredPose& rival) { return contradicted(rival) - own >= more; });
}

// Verdict on a search's best pose and its distinct rivals. A rival within the margin makes the result ambiguous
// unless the free space rules every such rival out.
GlobalLocalization GlobalLocalizer::judge(const std::vector<Point2f>& hits_robot, const Search& search) const {
  GlobalLocalization out;
  out.score = search.best.score;
  out.rival_score = search.rivals.empty() ? 0.0 : search.rivals.front().score;
  out.pose = search.best.pose;
  if (out.score < m_options.min_score) {
    out.verdict = LocalizationVerdict::kLowScore;
    return out;
  }
  std::vector<ScoredPose> candidates{{refineOnField(*m_field, hits_robot, search.best.pose, 10), out.score}};
  for (const ScoredPose& rival : search.rivals) {
    if (rival.score >= m_options.max_rival_ratio * out.score)
      candidates.push_back({refineOnField(*m_field, hits_robot, rival.pose, 10), rival.score});
  }
  out.pose = candidates.front().pose;
  const int close = static_cast<int>(candidates.size()) - 1;
  // With max_rivals close ones there may be more the search did not go on to find.
  if (close > 0 && (close >= m_options.max_rivals || !freeSpaceConfirmsWinner(hits_robot, candidates))) {
    out.verdict = LocalizationVerdict::kAmbiguous;
    return out;
  }
  out.verdict = standsOnFree(out.pose) ? LocalizationVerdict::kAccepted : LocalizationVerdict::kNotFree;
  if (out.accepted()) out.rivals_ruled_out = close;
  return out;
}

// One branch-and-bound search of ±window_xy_m × ±window_heading_rad around centre; the pose is not refined.
GlobalLocalizer::Search GlobalLocalizer::searchWindow(const std::vector<Point2f>& hits_robot, const Pose2D& centre,
                                                      double window_xy_m, double window_heading_rad) const {
  BranchAndBoundOptions options;
  options.window_xy_m = window_xy_m;
  options.window_heading_rad = window_heading_rad;
  options.min_score = m_options.min_score;
  options.exclusion_xy_m = m_options.exclusion_xy_m;
  options.exclusion_heading_rad = m_options.exclusion_heading_rad;
  const BranchAndBoundMatcher matcher(*m_field, options);
  // Rivals down to a fraction of the winner are searched for, so the margin is measured, not assumed; after the
  // first, only the close ones (those that could make the result ambiguous) are.
  const BranchAndBoundResult match = matcher.match(hits_robot, centre, 0.5 * m_options.max_rival_ratio,
                                                   m_options.max_rivals, m_options.max_rival_ratio);
  Search out;
  if (!match.found) return out;
  out.found = true;
  out.best = {match.pose, match.score};
  out.rivals = match.rivals;
  return out;
}

// Whether two poses are distinct places by the rival exclusion.
bool GlobalLocalizer::apart(const Pose2D& a, const Pose2D& b) const {
  const Pose2D d = relativePose(a, b);
  return d.translationNorm_m() > m_options.exclusion_xy_m || std::abs(d.heading_rad) > m_options.exclusion_heading_rad;
}

// The tag prior with the reader's side known, as sectors round the saved tag: a robot standing in the sector at
// direction phi from the tag sees it at bearing phi + pi - heading, so each sector's headings are the ones that
// put the tag on the reader's side. The best sector wins; its rivals are its own sector's and the other sectors'
// best and rivals that lie apart from the winner (a neighbouring sector's best is often the winner itself).
GlobalLocalization GlobalLocalizer::searchReaderSide(const std::vector<Point2f>& hits_robot,
                                                     const TagPrior& tag) const {
  constexpr int kSectors = 8;
  const double half_sector = kPi / kSectors;
  const double reach_m = m_options.tag_window_m;
  std::vector<Search> sectors;
  for (int k = 0; k < kSectors; ++k) {
    const double phi = 2.0 * kPi * k / kSectors;
    const Pose2D centre{tag.x_m + 0.5 * reach_m * std::cos(phi), tag.y_m + 0.5 * reach_m * std::sin(phi),
                        normalizeAngle(phi + kPi - *tag.bearing_rad)};
    sectors.push_back(searchWindow(hits_robot, centre, 0.5 * reach_m, tag.bearing_tolerance_rad + half_sector));
  }
  const auto best = std::max_element(sectors.begin(), sectors.end(),
                                     [](const Search& a, const Search& b) { return a.best.score < b.best.score; });
  Search merged = *best;
  for (const Search& other : sectors) {
    if (&other == &*best || !other.found) continue;
    if (apart(best->best.pose, other.best.pose)) merged.rivals.push_back(other.best);
    for (const ScoredPose& rival : other.rivals) {
      if (apart(best->best.pose, rival.pose)) merged.rivals.push_back(rival);
    }
  }
  std::stable_sort(merged.rivals.begin(), merged.rivals.end(),
                   [](const ScoredPose& a, const ScoredPose& b) { return a.score > b.score; });
  // Neighbouring sectors find the same rival place: keep each place once, at its best score.
  std::vector<ScoredPose> places;
  for (const ScoredPose& rival : merged.rivals) {
    if (std::all_of(places.begin(), places.end(), [&](const ScoredPose& kept) { return apart(kept.pose, rival.pose); }))
      places.push_back(rival);
  }
  merged.rivals = std::move(places);
  return judge(hits_robot, merged);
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
  Search found;
  if (tag) {
    found = searchWindow(hits_robot, {tag->x_m, tag->y_m, 0.0}, m_options.tag_window_m, kPi);
  } else {
    const double half_w = 0.5 * m_field->width() * m_field->resolution_m();
    const double half_h = 0.5 * m_field->height() * m_field->resolution_m();
    const Pose2D centre{m_field->originX_m() + half_w, m_field->originY_m() + half_h, 0.0};
    found = searchWindow(hits_robot, centre, std::max(half_w, half_h), kPi);
  }
  return judge(hits_robot, found);
}

}  // namespace slamr
