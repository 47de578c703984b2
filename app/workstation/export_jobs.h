#pragma once
// What File ▸ Export writes, as plain functions over copies of the latest snapshots: they run on a worker
// thread and write through a FileSinkFactory (atomic files on disk, memory in tests).
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/file_sink.h"
#include "core/io/tag_csv.h"
#include "core/io/trajectory_io.h"
#include "core/render/map_render.h"
#include "core/runtime/runtime_types.h"
#include "widgets/tag_entry.h"

namespace slamr {

struct MapPngOptions {
  bool with_labels = true;      // the tags that have a position, by name
  bool with_trajectory = true;  // the robot's path
  int scale = 0;                // pixels per cell side; 0: sized for printing (core/render/render_style.h)
  std::string title;            // UTF-8, above the map; empty: none
  render::MapLegendText legend; // the legend's words, translated by the caller
};

// The tag table's rows as the Qt-free CSV records (same columns, names as UTF-8).
std::vector<TagRecord> tagRecordsOf(const std::vector<TagEntry>& entries);
std::vector<TimedPose> timedPosesOf(const std::vector<TrajectoryPoint>& trajectory);

// The labelled map (core/render), as SVG when path ends in .svg, PNG otherwise.
Result<void> writeMapPng(const GridSnapshot& map, const std::vector<TrajectoryPoint>& trajectory,
                         const std::vector<TagRecord>& tags, const MapPngOptions& options, const std::string& path,
                         const FileSinkFactory& sinks);
// path is the PGM; the map_server YAML goes beside it (same name, .yaml). Both appear, or neither.
Result<void> writeMapPgmYaml(const GridSnapshot& map, const std::string& path, const FileSinkFactory& sinks);
Result<void> writeTrajectoryText(const std::vector<TrajectoryPoint>& trajectory, const std::string& path,
                                 const FileSinkFactory& sinks, TrajectoryFormat format = TrajectoryFormat::Slamr);
Result<void> writeTagTable(const std::vector<TagRecord>& tags, const std::string& path, const FileSinkFactory& sinks);

}  // namespace slamr
