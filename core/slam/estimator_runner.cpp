#include "core/slam/estimator_runner.h"

namespace slamr {

EstimatorRunner::EstimatorRunner(std::unique_ptr<SlamEstimator> estimator, const EstimatorRunnerOptions& options)
    : m_estimator(std::move(estimator)),
      m_options(options),
      m_pairing([this](const Measurement& m) { process(m); }, options) {}

bool EstimatorRunner::continueAt(const Pose2D& map_pose) {
  m_pairing.finish();
  if (!m_estimator->continueAt(map_pose)) return false;
  m_pairing = MeasurementPairing([this](const Measurement& m) { process(m); }, m_options);
  return true;
}

void EstimatorRunner::process(const Measurement& measurement) {
  if (const auto* odometry = std::get_if<OdometryReading>(&measurement)) return m_estimator->addOdometry(*odometry);
  if (const auto* read = std::get_if<TagRead>(&measurement)) return m_estimator->addTagRead(*read);
  const auto& scan = std::get<LaserScan>(measurement);
  const ScanUpdate update = m_estimator->addScan(scan);
  if (update.rejected) return;  // not in the estimator's trajectory either
  m_online.emplace_back(update.time_s, update.pose);
  if (m_observer) m_observer(scan, update);
}

std::vector<std::pair<double, Pose2D>> EstimatorRunner::trajectory() const {
  auto corrected = m_estimator->trajectory();
  if (corrected.size() == m_online.size()) return corrected;
  return m_online;
}

}  // namespace slamr
