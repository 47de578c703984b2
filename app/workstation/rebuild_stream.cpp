#include "app/workstation/rebuild_stream.h"

#include <algorithm>

namespace slamr {

RebuildStream::RebuildStream(std::vector<Measurement> measurements, std::vector<RelocalisationRecord> records,
                             ContinueAt continue_at)
    : m_items(std::move(measurements)), m_records(std::move(records)), m_continue_at(std::move(continue_at)) {
  // Stored in decision order, which is row order; sorted anyway so a hand-made file cannot reorder the runs.
  std::ranges::stable_sort(m_records, {}, &RelocalisationRecord::first_measurement);
}

std::optional<Measurement> RebuildStream::next() {
  if (m_next >= m_items.size()) return std::nullopt;
  applyRecords();
  if (m_next >= m_items.size()) return std::nullopt;
  return m_items[m_next++];
}

// Every record whose run starts here: skip what its run recorded before it was localised, then continue there.
// Several records at one row (a run that ended before it sent anything) apply in order, the last one winning.
void RebuildStream::applyRecords() {
  while (m_record < m_records.size() && m_records[m_record].runStart() <= m_next) {
    const RelocalisationRecord& record = m_records[m_record];
    const auto first = static_cast<std::size_t>(std::min<std::uint64_t>(record.first_measurement, m_items.size()));
    if (first > m_next) {  // the unlocalised rows: the live path dropped them, so does the rebuild
      m_next = first;
      continue;
    }
    if (m_continue_at(record.start_map)) ++m_continued;
    ++m_record;
  }
}

double RebuildStream::fraction() const {
  return m_items.empty() ? 1.0 : static_cast<double>(m_next) / static_cast<double>(m_items.size());
}

}  // namespace slamr
