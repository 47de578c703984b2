#include "core/slam/relocaliser.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "core/slam/estimator_factory.h"

namespace slamr {

namespace {

// The local map only has to hold together for a few metres: no loop search, nothing the saved map's options
// decide beyond the front end's.
SlamOptions localMappingOptions(SlamOptions options) {
  options.back_end.use_loop_closure = false;
  return options;
}

// The tag's bearing from the robot at a read: the antenna's read point, mount ⊕ (mean read range, 0).
double readBearing_rad(const TagOptions& tags) {
  const double x = tags.rfid_mount_x_m + std::cos(tags.rfid_mount_heading_rad) * tags.rfid_mean_read_range_m;
  const double y = tags.rfid_mount_y_m + std::sin(tags.rfid_mount_heading_rad) * tags.rfid_mean_read_range_m;
  return std::atan2(y, x);
}

// "ambiguous, another place fits almost as well (score 0.70, rival 0.66)": the search's reason without its prefix.
std::string searchReason(const GlobalLocalization& search) {
  const std::string text = search.describe();
  const std::string prefix = "not localised: ";
  return text.starts_with(prefix) ? text.substr(prefix.size()) : text;
}

}  // namespace

std::string Relocalisation::describe() const {
  char head[160];
  if (state == RelocaliserState::kLocalised) {
    std::snprintf(head, sizeof head, "localised (score %.2f, rival %.2f) after %.1f s of driving, %d search%s",
                  last.score, last.rival_score, elapsed_s, searches, searches == 1 ? "" : "es");
    return head;
  }
  if (state == RelocaliserState::kLocalising) return "localising…";
  std::snprintf(head, sizeof head, "not localised: %s after %.1f s of driving, %d search%s", reason.c_str(), elapsed_s,
                searches, searches == 1 ? "" : "es");
  return searches > 0 ? std::string(head) + "; the last: " + searchReason(last) : std::string(head);
}

Relocaliser::Relocaliser(const GridSnapshot& saved_map, std::vector<Landmark> saved_tags, const SlamOptions& local_slam,
                         const RelocaliserOptions& options)
    : m_localizer(saved_map, options.search),
      m_saved_tags(std::move(saved_tags)),
      m_options(options),
      m_local(createSlamEstimator(localMappingOptions(local_slam))),
      m_submap(options.submap_cell_m),
      m_read_bearing_rad(readBearing_rad(local_slam.tags)) {
  m_local.setScanObserver([this](const LaserScan& scan, const ScanUpdate& update) { onScan(scan, update); });
}

void Relocaliser::push(const Measurement& measurement) {
  if (decided()) return;
  if (const auto* read = std::get_if<TagRead>(&measurement)) noteTagRead(*read);
  m_local.push(measurement);
}

void Relocaliser::finish() {
  if (decided()) return;
  m_local.finish();
  if (!decided()) fail(m_first_local ? "the data ended" : "the data has no laser scans");
}

// A tag the saved map knows: the next search is around it (a newer known tag replaces an older prior).
void Relocaliser::noteTagRead(const TagRead& read) {
  for (const Landmark& tag : m_saved_tags) {
    if (tag.tag_id != read.tag_id) continue;
    if (m_prior && m_prior->tag.x_m == tag.x_m && m_prior->tag.y_m == tag.y_m) return;  // the same one again
    TagPrior prior(tag.x_m, tag.y_m);
    prior.bearing_rad = m_read_bearing_rad;
    m_prior = Prior{prior, std::nullopt, read.time_s};
    m_prior_searched = false;
    return;
  }
}

void Relocaliser::onScan(const LaserScan& scan, const ScanUpdate& update) {
  if (decided()) return;
  if (!m_first_local) {
    m_first_local = update.pose;
    m_first_time_s = scan.time_s;
  }
  m_submap.addScan(update.pose, makeScanPoints(scan, ScanPointOptions{}).hits_robot);
  // The reader sees the tag from about where the robot is at the first scan after the read.
  if (m_prior && !m_prior->anchor_local && scan.time_s >= m_prior->read_time_s) m_prior->anchor_local = update.pose;
  m_result.elapsed_s = scan.time_s - m_first_time_s;
  if (m_result.elapsed_s > m_options.give_up_after_s) return fail("no search was accepted");
  if (searchDue(update.pose)) search(update.pose);
}

bool Relocaliser::searchDue(const Pose2D& pose) const {
  if (m_prior && m_prior->anchor_local && !m_prior_searched) return true;
  if (!m_last_search_local) return true;
  const Pose2D moved = relativePose(*m_last_search_local, pose);
  return moved.translationNorm_m() >= m_options.retry_travel_m ||
         std::abs(moved.heading_rad) >= m_options.retry_turn_rad;
}

// With a prior the submap is seen from where the robot read the tag, so the prior's window stays right however
// far it has driven since.
void Relocaliser::search(const Pose2D& pose_local) {
  const bool with_prior = m_prior && m_prior->anchor_local;
  const Pose2D anchor = with_prior ? *m_prior->anchor_local : pose_local;
  if (with_prior) m_prior_searched = true;
  m_last_search_local = pose_local;
  ++m_result.searches;
  m_result.last = m_localizer.localize(m_submap.pointsFrom(anchor),
                                       with_prior ? std::optional<TagPrior>(m_prior->tag) : std::nullopt);
  if (m_result.last.accepted()) accept(m_result.last, anchor);
}

void Relocaliser::accept(const GlobalLocalization& found, const Pose2D& anchor_local) {
  m_result.state = RelocaliserState::kLocalised;
  m_result.map_from_local = found.pose * anchor_local.inverse();
  m_result.start_map = m_result.map_from_local * *m_first_local;
}

void Relocaliser::fail(const std::string& why) {
  m_result.state = RelocaliserState::kFailed;
  m_result.reason = why;
}

}  // namespace slamr
