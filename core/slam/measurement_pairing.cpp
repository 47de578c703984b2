#include "core/slam/measurement_pairing.h"

#include <algorithm>
#include <cmath>

namespace slamr {

namespace {

bool finitePose(const Pose2D& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.heading_rad); }

}  // namespace

MeasurementPairing::MeasurementPairing(Sink sink, const MeasurementPairingOptions& options)
    : m_sink(std::move(sink)), m_options(options), m_merge(options.merge), m_odometry(options.odometry) {}

void MeasurementPairing::push(const Measurement& measurement) {
  if (const auto* odometry = std::get_if<OdometryReading>(&measurement)) {
    addOdometry(*odometry);
  } else {
    const double time_s = measurementTime_s(measurement);
    // Nothing without a time can be ordered: it goes straight on (the estimator's input guard refuses it).
    if (!std::isfinite(time_s)) return m_sink(measurement);
    m_merge.push(keyOf(time_s), measurement);
  }
  release(false);
}

void MeasurementPairing::finish() { release(true); }

void MeasurementPairing::addOdometry(const OdometryReading& reading) {
  // A bad reading goes straight on (the estimator's guard counts and reports it); good ones are paired at once
  // and handed on in time order.
  if (!std::isfinite(reading.time_s) || !finitePose(reading.pose)) return m_sink(reading);
  const double key = keyOf(reading.time_s);
  if (!m_odometry.add(key, reading)) {
    ++m_stats.odometry_out_of_order;
    return handOnOdometry(reading, key);
  }
  m_merge.noteKey(key);
  m_pending_odometry.emplace_back(key, reading);
}

// `next` is the scan or tag read that goes on now (nothing earlier can still arrive), or null.
void MeasurementPairing::releaseOdometry(bool end_of_data, const KeyedMeasurement* next) {
  const double hold_s =
      std::max({m_options.odometry_hold_s, m_options.merge.scan_latency_s, m_options.merge.tag_latency_s});
  const KeyedMeasurement* queued = m_merge.peekAny();
  while (!m_pending_odometry.empty()) {
    const double key = m_pending_odometry.front().first;
    if (next) {
      if (key > next->key) return;  // the scan or tag read goes first
    } else if (!end_of_data) {
      // Nothing goes on now: a reading may, once no scan or tag read before it can still come.
      if ((queued && queued->key <= key) || m_merge.horizon() < key + hold_s) return;
    }
    const OdometryReading reading = m_pending_odometry.front().second;
    m_pending_odometry.pop_front();
    handOnOdometry(reading, key);
  }
}

void MeasurementPairing::handOnOdometry(const OdometryReading& reading, double key) {
  if (key < m_last_key) {
    ++m_stats.odometry_late;
    return;
  }
  m_last_key = key;
  m_sink(reading);
}

// A scan without odometry waits for the reading after it, or for the first reading at all (the base may start
// streaming a moment after the laser), until the data has moved on past the wait: a laser on its own, or a base
// that stopped sending.
bool MeasurementPairing::scanMayGo(const KeyedMeasurement& item) const {
  const auto& scan = std::get<LaserScan>(item.measurement);
  if (scan.has_odometry || m_odometry.covers(item.key)) return true;
  return m_merge.horizon() >= item.key + m_options.odometry_wait_s;
}

void MeasurementPairing::release(bool end_of_data) {
  for (;;) {
    const KeyedMeasurement* item = end_of_data ? m_merge.peekAny() : m_merge.peekReleasable();
    const bool go = item && (end_of_data || !std::holds_alternative<LaserScan>(item->measurement) || scanMayGo(*item));
    releaseOdometry(end_of_data, go ? item : nullptr);
    if (!go) return;
    Measurement measurement = item->measurement;
    const double key = item->key;
    m_merge.pop();
    handOn(std::move(measurement), key);
  }
}

void MeasurementPairing::handOn(Measurement measurement, double key) {
  if (auto* scan = std::get_if<LaserScan>(&measurement)) {
    // A log may hold such a scan (the public CARMEN logs do), and so may a laser lagging on a loaded machine
    // beyond every bound: it goes on as it always has (the estimator's guard reports time going back), counted.
    if (key < m_last_key) ++m_stats.scans_late;
    if (!scan->has_odometry) {
      if (const auto pose = m_odometry.poseAt(key)) {
        scan->has_odometry = true;
        scan->odometry_pose = *pose;
        ++m_stats.scans_paired;
      } else if (!m_odometry.empty()) {
        ++m_stats.scans_without_odometry;
      }
    }
    m_odometry.forgetBefore(key);
    ++m_stats.scans;
  } else {
    ++m_stats.tag_reads;
  }
  m_last_key = std::max(m_last_key, key);
  m_sink(measurement);
}

std::string describeLateData(const MeasurementPairingStats& stats) {
  std::string text;
  const auto add = [&text](std::uint64_t count, const char* what) {
    if (count == 0) return;
    if (!text.empty()) text += ", ";
    text += std::to_string(count) + " " + what;
  };
  add(stats.scans_late, "scans were older than what had gone on already");
  add(stats.odometry_late, "odometry readings came too late to be written");
  add(stats.late, "measurements came after later ones of another device");
  add(stats.odometry_out_of_order, "odometry readings were older than the one before");
  return text;
}

MeasurementPairingStats MeasurementPairing::stats() const {
  MeasurementPairingStats s = m_stats;
  s.late = m_merge.late();
  return s;
}

}  // namespace slamr
