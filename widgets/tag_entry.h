#pragma once
// One row of the tag table: the user's name for a tag plus what the estimator knows about it.
#include <QString>

#include <vector>

#include "core/types/landmark.h"

namespace slamr {

struct TagEntry {
  QString tag_id;
  QString name;               // empty until the user names it
  bool has_position = false;  // false for a tag named before it was ever read
  double x_m = 0.0;
  double y_m = 0.0;
  int reads = 0;
  double last_seen_s = 0.0;
  std::vector<TagMove> moves;  // the object's relocations, oldest first (a moved object, not a loop closure)

  // What the map shows: the name, or the id while the tag has none.
  QString label() const { return name.isEmpty() ? tag_id : name; }
  // The reader has seen it: its row belongs to the detections, and no undo or delete may remove it.
  bool detected() const { return has_position || reads > 0; }
  bool operator==(const TagEntry&) const = default;
};

}  // namespace slamr
