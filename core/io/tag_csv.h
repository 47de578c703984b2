#pragma once
// The tag table (tag ID → name, with what the estimator knows) as CSV: "# slamr tags v1", a column line
// "id,name,x_m,y_m,reads,last_seen_s", then one row per tag. Names may hold commas and quotes (RFC 4180 quoting).
// x_m/y_m are empty for a tag named before it was ever read.
#include <string>
#include <string_view>
#include <vector>

#include "core/common/log_sink.h"
#include "core/common/result.h"
#include "core/types/landmark.h"

namespace slamr {

inline constexpr int kTagCsvVersion = 1;

struct TagRecord {
  std::string tag_id;
  std::string name;  // empty: shown as the ID
  bool has_position = false;
  double x_m = 0.0;
  double y_m = 0.0;
  int reads = 0;
  double last_seen_s = 0.0;
  std::vector<TagMove> moves;  // the object's relocations (core/slam/tag_consistency.h); not in the CSV

  const std::string& label() const { return name.empty() ? tag_id : name; }
  bool operator==(const TagRecord&) const = default;
};

struct TagCsvStats {
  std::size_t rows = 0;
  std::size_t malformed = 0;
  std::size_t duplicates = 0;  // a later row for the same ID replaces the earlier one
};

std::string formatTagCsv(const std::vector<TagRecord>& records);

// Bad rows are reported with source:line and skipped; a newer version is refused; an empty table is fine.
Result<std::vector<TagRecord>> parseTagCsv(std::string_view text, const std::string& source, const LogSink& log,
                                           TagCsvStats* stats = nullptr);
Result<std::vector<TagRecord>> readTagCsvFile(const std::string& path, const LogSink& log,
                                              TagCsvStats* stats = nullptr);

}  // namespace slamr
