#pragma once
// Measurements as the estimator must see them, decided on the data's own time, never on arrival: scans and tag
// reads merged in time order (measurement_merge.h), and a scan that came without odometry given the odometry
// interpolated at its own time (odometry_track.h), after waiting for the reading that follows it. The same
// measurements in any arrival interleaving come out the same. Used by the estimator runner and by the recorders
// that write a live run as a log (so the log holds exactly the scans the estimator saw).
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <utility>

#include "core/slam/measurement_merge.h"
#include "core/slam/odometry_track.h"

namespace slamr {

struct MeasurementPairingOptions {
  double odometry_wait_s = 0.5;  // a scan waits this long (in data time) for the odometry reading after it
  // Odometry with no scan or tag read after it yet goes on once the data has moved this far past it (a laser
  // unplugged, a reader with nothing to read). Far longer than the merge's latency bounds: the base streams
  // steadily, so its own readings move the data on, and a laser thread that lags behind it on a loaded machine
  // must still find its scans' place free rather than come late.
  double odometry_hold_s = 2.0;
  MeasurementMergeOptions merge;
  OdometryTrackOptions odometry;
  bool reversed = false;  // the data runs backwards in time (the cycle-closure test's return pass)
};

struct MeasurementPairingStats {
  std::uint64_t scans = 0;                   // handed on
  std::uint64_t tag_reads = 0;               // handed on
  std::uint64_t scans_paired = 0;            // given the odometry at their own time
  std::uint64_t scans_without_odometry = 0;  // no reading close enough, though a base is sending
  std::uint64_t late = 0;                    // arrived after later data of another stream had gone out
  std::uint64_t odometry_out_of_order = 0;   // readings older than the previous one, left out of the pairing
  std::uint64_t odometry_late = 0;           // paired, but older than what had gone on already: not handed on
  std::uint64_t scans_late = 0;  // older than what had gone on already (in a log, or a laser lagging beyond every
                                 // bound): handed on all the same
};

// "2 scans were older than what had gone on already, …" for what came out of time order; empty when nothing did.
std::string describeLateData(const MeasurementPairingStats& stats);

class MeasurementPairing {
 public:
  // Receives every measurement in one time order, odometry included (a recorder's log is then in order too).
  using Sink = std::function<void(const Measurement&)>;

  explicit MeasurementPairing(Sink sink, const MeasurementPairingOptions& options = {});
  void push(const Measurement& measurement);  // arrival order
  void finish();                              // end of the data: whatever still waits goes on, in order
  MeasurementPairingStats stats() const;

 private:
  double keyOf(double time_s) const { return m_options.reversed ? -time_s : time_s; }
  void addOdometry(const OdometryReading& reading);
  void release(bool end_of_data);
  // Odometry goes on once nothing earlier can still come: before the first scan or tag read later than it, or
  // when the data has moved past it by the latency bound.
  void releaseOdometry(bool end_of_data, const KeyedMeasurement* next);
  bool scanMayGo(const KeyedMeasurement& item) const;
  void handOn(Measurement measurement, double key);
  // Odometry goes on only while it keeps the output in time order: a reading that comes after later data went on
  // (a base that started streaming after the laser, or a loaded machine) still pairs the scans it brackets, but a
  // log written from the output must not step back in time.
  void handOnOdometry(const OdometryReading& reading, double key);

  Sink m_sink;
  MeasurementPairingOptions m_options;
  MeasurementMerge m_merge;
  OdometryTrack m_odometry;
  std::deque<std::pair<double, OdometryReading>> m_pending_odometry;  // paired already, handed on in order
  MeasurementPairingStats m_stats;
  double m_last_key = -1e300;  // of the newest measurement handed on
};

}  // namespace slamr
