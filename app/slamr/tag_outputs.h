#pragma once
// What `slamr map` and `slamr closure` write about tags and the run: DIR/tags.csv, and DIR/map.png with
// DIR/map.svg, the labelled map (core/render: cropped, trajectory, tags by name, scale bar).
#include <map>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/tag_csv.h"
#include "core/io/trajectory_io.h"
#include "core/types/grid_snapshot.h"
#include "core/types/landmark.h"

namespace slamr::cli {

using TagNames = std::map<std::string, std::string>;  // tag ID → name

// Landmarks joined with the name table; named tags never read are kept (without a position).
std::vector<TagRecord> tagTable(const std::vector<Landmark>& landmarks, const TagNames& names);

// DIR/map.png and DIR/map.svg: the same labelled picture, titled title (UTF-8).
Result<void> writeMapPictures(const std::string& dir, const GridSnapshot& map, const std::vector<TimedPose>& trajectory,
                              const std::vector<TagRecord>& table, const std::string& title);

// DIR/tags.csv, then writeMapPictures.
Result<void> writeTagOutputs(const std::string& dir, const GridSnapshot& map, const std::vector<TimedPose>& trajectory,
                             const std::vector<TagRecord>& table, const std::string& title);

}  // namespace slamr::cli
