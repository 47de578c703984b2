#include "core/slam/measurement_merge.h"

#include <algorithm>
#include <utility>

namespace slamr {

namespace {

bool before(const KeyedMeasurement& a, const KeyedMeasurement& b) {
  return a.key < b.key || (a.key == b.key && a.arrival < b.arrival);
}

}  // namespace

void MeasurementMerge::push(double key, Measurement measurement) {
  noteKey(key);
  const bool is_tag = std::holds_alternative<TagRead>(measurement);
  if (key < (is_tag ? m_released_scan_key : m_released_tag_key)) ++m_late;
  (is_tag ? m_tags : m_scans).push_back({key, m_arrivals++, std::move(measurement)});
}

void MeasurementMerge::noteKey(double key) { m_horizon = std::max(m_horizon, key); }

const std::deque<KeyedMeasurement>* MeasurementMerge::headQueue() const {
  if (m_scans.empty()) return m_tags.empty() ? nullptr : &m_tags;
  if (m_tags.empty()) return &m_scans;
  return before(m_tags.front(), m_scans.front()) ? &m_tags : &m_scans;
}

std::deque<KeyedMeasurement>* MeasurementMerge::headQueue() {
  return const_cast<std::deque<KeyedMeasurement>*>(std::as_const(*this).headQueue());
}

const KeyedMeasurement* MeasurementMerge::peekAny() const {
  const auto* queue = headQueue();
  return queue ? &queue->front() : nullptr;
}

const KeyedMeasurement* MeasurementMerge::peekReleasable() const {
  const auto* queue = headQueue();
  if (!queue) return nullptr;
  const KeyedMeasurement& head = queue->front();
  const bool head_is_tag = queue == &m_tags;
  // A late item goes out at once: waiting cannot put it back in order.
  if (head.key < (head_is_tag ? m_released_scan_key : m_released_tag_key)) return &head;
  const auto& other = head_is_tag ? m_scans : m_tags;
  if (!other.empty()) return &head;  // the other stream's next item is later (it would be the head otherwise)
  const double latency_s = head_is_tag ? m_options.scan_latency_s : m_options.tag_latency_s;
  return m_horizon >= head.key + latency_s ? &head : nullptr;
}

void MeasurementMerge::pop() {
  auto* queue = headQueue();
  if (!queue) return;
  double& released = queue == &m_tags ? m_released_tag_key : m_released_scan_key;
  released = std::max(released, queue->front().key);
  queue->pop_front();
}

}  // namespace slamr
