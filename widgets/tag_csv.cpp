#include "widgets/tag_csv.h"

#include "core/io/tag_csv.h"

namespace slamr {
namespace {

TagRecord toRecord(const TagEntry& e) {
  return {e.tag_id.toStdString(), e.name.toStdString(), e.has_position, e.x_m, e.y_m, e.reads, e.last_seen_s, e.moves};
}

TagEntry toEntry(const TagRecord& r) {
  return {QString::fromStdString(r.tag_id),
          QString::fromStdString(r.name),
          r.has_position,
          r.x_m,
          r.y_m,
          r.reads,
          r.last_seen_s,
          r.moves};
}

}  // namespace

QString writeTagCsv(const std::vector<TagEntry>& entries) {
  std::vector<TagRecord> records;
  records.reserve(entries.size());
  for (const TagEntry& e : entries) records.push_back(toRecord(e));
  return QString::fromStdString(formatTagCsv(records));
}

TagCsvParse parseTagCsv(const QString& text, const QString& source_name) {
  TagCsvParse result;
  const LogSink collect = [&result](LogLevel, const std::string& message) {
    result.errors.append(QString::fromStdString(message));
  };
  TagCsvStats stats;
  const auto records = slamr::parseTagCsv(text.toStdString(), source_name.toStdString(), collect, &stats);
  if (!records) {
    result.errors.append(QString::fromStdString(records.error().message));
    return result;
  }
  // The core reader lets a later row replace an earlier one silently; an import should say so.
  if (stats.duplicates > 0) {
    result.errors.append(QStringLiteral("%1: %2 tag ID(s) listed more than once; the last row of each is kept")
                             .arg(source_name)
                             .arg(stats.duplicates));
  }
  result.entries.reserve(records->size());
  for (const TagRecord& r : *records) result.entries.push_back(toEntry(r));
  return result;
}

}  // namespace slamr
