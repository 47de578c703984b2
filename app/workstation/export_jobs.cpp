#include "app/workstation/export_jobs.h"

#include "core/io/map_export.h"
#include "core/io/trajectory_io.h"

namespace slamr {
namespace {

// Writes every file of the store through sinks and only then closes (publishes) them, so a failure while
// writing any of them leaves none: unclosed sinks discard their temporary files.
Result<void> publishTogether(const MemoryFileStore& store, const FileSinkFactory& sinks) {
  std::vector<std::unique_ptr<FileSink>> open;
  for (const auto& [path, content] : store.files()) {
    auto sink = sinks(path);
    if (!sink) return std::unexpected(sink.error());
    if (auto w = (*sink)->write(content); !w) return w;
    open.push_back(std::move(*sink));
  }
  for (auto& sink : open) {
    if (auto c = sink->close(); !c) return c;
  }
  return {};
}

}  // namespace

std::vector<TagRecord> tagRecordsOf(const std::vector<TagEntry>& entries) {
  std::vector<TagRecord> out;
  out.reserve(entries.size());
  for (const TagEntry& e : entries) {
    out.push_back(
        {e.tag_id.toStdString(), e.name.toStdString(), e.has_position, e.x_m, e.y_m, e.reads, e.last_seen_s, e.moves});
  }
  return out;
}

std::vector<TimedPose> timedPosesOf(const std::vector<TrajectoryPoint>& trajectory) {
  std::vector<TimedPose> out;
  out.reserve(trajectory.size());
  for (const TrajectoryPoint& p : trajectory) out.push_back({p.time_s, p.pose});
  return out;
}

Result<void> writeMapPng(const GridSnapshot& map, const std::vector<TrajectoryPoint>& trajectory,
                         const std::vector<TagRecord>& tags, const MapPngOptions& options, const std::string& path,
                         const FileSinkFactory& sinks) {
  if (options.scale < 0 || options.scale > 16)
    return makeError(path + ": the PNG scale must be 1 to 16 (0: automatic)");
  render::MapPicture picture;
  picture.title = options.title;
  picture.legend = options.legend;
  if (options.with_trajectory) {
    for (const TrajectoryPoint& p : trajectory) picture.trajectory.push_back(p.pose);
  }
  if (options.with_labels) {
    for (const TagRecord& t : tags) {
      if (t.has_position) picture.labels.push_back({t.x_m, t.y_m, t.label()});
    }
  }
  render::MapRenderOptions render;
  render.px_per_cell = options.scale;
  return render::exportMapPicture(map, picture, render, path, sinks);
}

Result<void> writeMapPgmYaml(const GridSnapshot& map, const std::string& path, const FileSinkFactory& sinks) {
  // The pair is encoded in memory first: a PGM never appears without its YAML.
  MemoryFileStore pair;
  if (auto encoded = exportMapPgmYaml(map, path, memorySinkFactory(pair)); !encoded) return encoded;
  return publishTogether(pair, sinks);
}

Result<void> writeTrajectoryText(const std::vector<TrajectoryPoint>& trajectory, const std::string& path,
                                 const FileSinkFactory& sinks, TrajectoryFormat format) {
  if (trajectory.empty()) return makeError(path + ": there is no trajectory yet");
  return exportTrajectory(timedPosesOf(trajectory), path, sinks, format);
}

Result<void> writeTagTable(const std::vector<TagRecord>& tags, const std::string& path, const FileSinkFactory& sinks) {
  return writeWholeFile(sinks, path, formatTagCsv(tags));
}

}  // namespace slamr
