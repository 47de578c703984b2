#pragma once
// The tag table's CSV as the widgets see it: TagEntry (QString) rows over the Qt-free reader and
// writer in core/io/tag_csv.h, which owns the format (version, quoting, bad-row rules).
#include <QString>
#include <QStringList>

#include <vector>

#include "widgets/tag_entry.h"

namespace slamr {

struct TagCsvParse {
  std::vector<TagEntry> entries;
  QStringList errors;  // "source:line: what is wrong", or why the whole file was refused
};

QString writeTagCsv(const std::vector<TagEntry>& entries);
TagCsvParse parseTagCsv(const QString& text, const QString& source_name);

}  // namespace slamr
