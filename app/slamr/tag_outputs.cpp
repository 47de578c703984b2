#include "app/slamr/tag_outputs.h"

#include <filesystem>

#include "core/render/map_render.h"
#include "core/render/text_environment.h"

namespace slamr::cli {

std::vector<TagRecord> tagTable(const std::vector<Landmark>& landmarks, const TagNames& names) {
  std::vector<TagRecord> table;
  std::map<std::string, bool> seen;
  for (const Landmark& l : landmarks) {
    const auto name = names.find(l.tag_id);
    table.push_back(
        {l.tag_id, name == names.end() ? "" : name->second, true, l.x_m, l.y_m, l.reads, l.last_seen_s, l.moves});
    seen[l.tag_id] = true;
  }
  for (const auto& [id, name] : names) {
    if (!seen.count(id)) table.push_back({id, name, false, 0.0, 0.0, 0, 0.0, {}});
  }
  return table;
}

Result<void> writeMapPictures(const std::string& dir, const GridSnapshot& map, const std::vector<TimedPose>& trajectory,
                              const std::vector<TagRecord>& table, const std::string& title) {
  // The command line has no application: one offscreen QGuiApplication serves both pictures (fonts need it).
  const render::TextEnvironment text;
  if (auto ok = text.ready(); !ok) return ok;
  render::MapPicture picture;
  picture.title = title;
  for (const auto& p : trajectory) picture.trajectory.push_back(p.pose);
  for (const TagRecord& t : table) {
    if (t.has_position) picture.labels.push_back({t.x_m, t.y_m, t.label()});
  }
  const FileSinkFactory sinks = diskSinkFactory();
  const std::filesystem::path base(dir);
  for (const char* name : {"map.png", "map.svg"}) {
    if (auto r = render::exportMapPicture(map, picture, {}, (base / name).string(), sinks); !r) return r;
  }
  return {};
}

Result<void> writeTagOutputs(const std::string& dir, const GridSnapshot& map, const std::vector<TimedPose>& trajectory,
                             const std::vector<TagRecord>& table, const std::string& title) {
  const std::filesystem::path base(dir);
  if (auto r = writeWholeFile(diskSinkFactory(), (base / "tags.csv").string(), formatTagCsv(table)); !r) return r;
  return writeMapPictures(dir, map, trajectory, table, title);
}

}  // namespace slamr::cli
