#include "app/slamr/navigate_measure.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/nav/truth_measures.h"

namespace slamr::cli {

std::string resultLine(const NavigateMeasures& m) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << "result " << (m.reached ? "reached" : "failed " + m.reason) << " time_s " << m.time_s << " path_m " << m.path_m
      << " min_clearance_m " << m.min_clearance_m << " contacts " << m.contacts;
  if (m.shortest_m) out << " shortest_m " << *m.shortest_m;
  if (m.coverage) out << " coverage " << *m.coverage;
  if (m.goal_error_m) out << " goal_error_m " << *m.goal_error_m;
  if (m.goal_error_deg) out << " goal_error_deg " << *m.goal_error_deg;
  return out.str();
}

TruthMonitor::TruthMonitor(const sim::WorldGeometry& geometry, double body_radius_m)
    : m_geometry(geometry), m_radius_m(body_radius_m) {}

void TruthMonitor::add(const Pose2D& true_pose, bool stalled) {
  if (m_last) m_path_m += std::hypot(true_pose.x_m - m_last->x_m, true_pose.y_m - m_last->y_m);
  if (!m_first) m_first = true_pose;
  m_last = true_pose;
  const double clearance = m_geometry.clearance_m({true_pose.x_m, true_pose.y_m}) - m_radius_m;
  m_min_clearance_m = std::min(m_min_clearance_m, clearance);
  const bool touching = stalled || clearance < kContact_m;
  if (touching && !m_in_contact) ++m_contacts;
  m_in_contact = touching;
}

void measureEnd(NavigateMeasures& m, const TruthMonitor& monitor, const GridSnapshot& true_grid, double body_radius_m,
                const std::optional<Pose2D>& target_world, bool with_heading) {
  m.path_m = monitor.path_m();
  m.min_clearance_m = monitor.minClearance_m();
  m.contacts = monitor.contacts();
  const auto first = monitor.first(), last = monitor.last();
  if (!first || !last) return;
  m.shortest_m = nav::shortestPathLength_m(true_grid, first->x_m, first->y_m, last->x_m, last->y_m, body_radius_m);
  if (!target_world) return;
  m.goal_error_m = std::hypot(last->x_m - target_world->x_m, last->y_m - target_world->y_m);
  if (with_heading)
    m.goal_error_deg =
        std::abs(normalizeAngle(last->heading_rad - target_world->heading_rad)) * 180.0 / std::numbers::pi;
}

double exploreCoverage(const GridSnapshot& true_grid, const Pose2D& world_start, const Pose2D& world_from_map,
                       const GridSnapshot& map) {
  return nav::reachableCoverage(true_grid, world_start.x_m, world_start.y_m, map, world_from_map).fraction();
}

}  // namespace slamr::cli
