#pragma once
// A thread-safe FIFO with a fixed bound: a full queue drops its oldest entry and counts it, so a
// producer (device thread, replay) is never blocked by a slow consumer.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

#include "core/types/measurements.h"

namespace slamr {

class BoundedMeasurementQueue {
 public:
  explicit BoundedMeasurementQueue(std::size_t capacity) : m_capacity(capacity == 0 ? 1 : capacity) {}

  // Returns true when the queue was empty before, i.e. the consumer may need waking.
  bool push(Measurement measurement) {
    std::lock_guard lock(m_mutex);
    const bool was_empty = m_items.empty();
    m_items.push_back(std::move(measurement));
    if (m_items.size() > m_capacity) {
      m_items.pop_front();
      ++m_dropped;
    }
    return was_empty;
  }

  std::optional<Measurement> pop() {
    std::lock_guard lock(m_mutex);
    if (m_items.empty()) return std::nullopt;
    Measurement front = std::move(m_items.front());
    m_items.pop_front();
    return front;
  }

  void clear() {
    std::lock_guard lock(m_mutex);
    m_items.clear();
  }

  std::size_t size() const {
    std::lock_guard lock(m_mutex);
    return m_items.size();
  }
  std::uint64_t dropped() const {
    std::lock_guard lock(m_mutex);
    return m_dropped;
  }
  std::size_t capacity() const { return m_capacity; }

 private:
  const std::size_t m_capacity;
  mutable std::mutex m_mutex;
  std::deque<Measurement> m_items;
  std::uint64_t m_dropped = 0;
};

}  // namespace slamr
