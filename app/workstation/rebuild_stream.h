#pragma once
// The measurement stream of an opened session's rebuild (issue 18), in the order the live session mapped it.
// A continued run joined the map at a relocalised pose, not where the earlier run ended: before the measurement at
// a record's first_measurement is handed on, the estimator is moved there (continue_at, a barrier behind
// everything handed on before), and the rows the run recorded while it was not yet localised are skipped, as the
// live path dropped them. Qt-free: next() runs on the replay's thread, continue_at is the caller's hand-over.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "core/common/pose2d.h"
#include "core/io/session/relocalisation_record.h"
#include "core/types/measurements.h"

namespace slamr {

class RebuildStream {
 public:
  // Returns false when the estimator could not continue there (the rest of that run then maps nowhere).
  using ContinueAt = std::function<bool(const Pose2D& start_map)>;

  RebuildStream(std::vector<Measurement> measurements, std::vector<RelocalisationRecord> records,
                ContinueAt continue_at);

  std::optional<Measurement> next();
  double fraction() const;
  std::size_t continued() const { return m_continued; }  // records applied so far

 private:
  void applyRecords();

  std::vector<Measurement> m_items;
  std::vector<RelocalisationRecord> m_records;  // by first_measurement
  ContinueAt m_continue_at;
  std::size_t m_next = 0;
  std::size_t m_record = 0;
  std::size_t m_continued = 0;
};

}  // namespace slamr
