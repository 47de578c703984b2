#pragma once
// Map export: PGM + map_server YAML and a greyscale PNG (the labelled picture is core/render/map_render.h).
// Everything goes through a FileSinkFactory, so tests run in memory and real files appear atomically.
#include <string>

#include "core/common/result.h"
#include "core/io/file_sink.h"
#include "core/io/map_image.h"
#include "core/io/map_yaml.h"
#include "core/types/grid_snapshot.h"

namespace slamr {

// "dir/map.pgm" -> "dir/map.yaml"
std::string yamlPathFor(const std::string& pgm_path);

// Writes pgm_path and the YAML beside it (image: the PGM's file name).
Result<void> exportMapPgmYaml(const GridSnapshot& grid, const std::string& pgm_path, const FileSinkFactory& sinks);
// Greyscale PNG (same pixels as the PGM).
Result<void> exportMapPng(const GridSnapshot& grid, const std::string& png_path, const FileSinkFactory& sinks);

struct LoadedMap {
  GridSnapshot grid;
  MapYaml yaml;
};

// Reads a map_server YAML (ours or another tool's) and the image it names, relative to the YAML's folder: a PGM, or a
// PNG/BMP/... as map_server accepts. Origin yaw must be 0.
Result<LoadedMap> loadMapYaml(const std::string& yaml_path);

}  // namespace slamr
