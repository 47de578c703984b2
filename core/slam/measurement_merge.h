#pragma once
// Scans and tag reads merged into one order that depends on the data alone. Live, each device hands its
// measurements over on its own thread: each stream is in its own time order, but how the two interleave on
// arrival depends on the machine's load. The estimator must see them in time order (a tag read is placed
// from the motion of the scans around it), so an item waits until the other stream cannot still deliver
// something earlier: it has a later item queued, or the newest time seen anywhere is past the item by that
// stream's latency bound. Equal keys keep their arrival order, so data that is already ordered (a log, a
// recording, a reversed replay) comes out exactly as it went in.
#include <cstdint>
#include <deque>
#include <optional>

#include "core/types/measurements.h"

namespace slamr {

struct MeasurementMergeOptions {
  double scan_latency_s = 0.25;  // a scan may reach us this much later than a tag read of the same instant
  double tag_latency_s = 0.25;   // and a tag read this much later than a scan
};

struct KeyedMeasurement {
  double key = 0.0;  // the time, or the negated time for data running backwards
  std::uint64_t arrival = 0;
  Measurement measurement;
};

class MeasurementMerge {
 public:
  explicit MeasurementMerge(const MeasurementMergeOptions& options = {}) : m_options(options) {}

  // Scans and tag reads only (odometry is paired, not merged); keys must be finite.
  void push(double key, Measurement measurement);
  // Every key seen (odometry included) moves the horizon that releases waiting items.
  void noteKey(double key);
  double horizon() const { return m_horizon; }
  // The next item in merged order, if no stream can still deliver an earlier one.
  const KeyedMeasurement* peekReleasable() const;
  // The next item in merged order regardless (end of data).
  const KeyedMeasurement* peekAny() const;
  void pop();  // removes the item the last peek returned
  bool empty() const { return m_scans.empty() && m_tags.empty(); }
  // Items that arrived after something later of the other stream had already been released: given out at once,
  // out of order (a device far slower than its latency bound).
  std::uint64_t late() const { return m_late; }

 private:
  std::deque<KeyedMeasurement>* headQueue();
  const std::deque<KeyedMeasurement>* headQueue() const;

  MeasurementMergeOptions m_options;
  std::deque<KeyedMeasurement> m_scans;
  std::deque<KeyedMeasurement> m_tags;
  std::uint64_t m_arrivals = 0;
  std::uint64_t m_late = 0;
  double m_horizon = -1e300;
  // Per stream (scans, tags): the newest key handed out. An item older than the other stream's is late.
  double m_released_scan_key = -1e300;
  double m_released_tag_key = -1e300;
};

}  // namespace slamr
