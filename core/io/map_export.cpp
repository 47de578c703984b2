#include "core/io/map_export.h"

#include <cmath>
#include <filesystem>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/io/file_read.h"
#include "core/io/pgm.h"

namespace slamr {
namespace {

constexpr std::size_t kMaxYamlBytes = 1 << 20;
constexpr std::size_t kMaxPgmBytes = std::size_t{1} << 32;

Result<void> checkGrid(const GridSnapshot& grid, const std::string& path) {
  if (grid.width_cells <= 0 || grid.height_cells <= 0 ||
      grid.cells.size() != static_cast<std::size_t>(grid.width_cells) * static_cast<std::size_t>(grid.height_cells))
    return makeError(path + ": the map is empty or its cells do not match its size");
  if (!(grid.resolution_m > 0.0) || !std::isfinite(grid.origin_x_m) || !std::isfinite(grid.origin_y_m))
    return makeError(path + ": the map has no valid resolution or origin");
  return {};
}

Result<void> writePng(const cv::Mat& image, const std::string& path, const FileSinkFactory& sinks) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) return makeError(path + ": PNG encoding failed");
  return writeWholeFile(sinks, path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

// map_server reads any image SDL_image can (other tools save PNG); ours are binary PGM, read by our own decoder.
Result<cv::Mat> decodeMapImage(const std::string& bytes, const std::string& path) {
  if (bytes.starts_with("P5")) return decodePgm(bytes, path);
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  cv::Mat grey;
  try {
    grey = cv::imdecode(raw, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    grey.release();  // a broken file is reported below like an unknown format
  }
  if (grey.empty()) return makeError(path + ": not a PGM, PNG or other image format this program reads");
  return grey;
}

// Another tool's image is read as map_server reads it (trinary mode): p = (255 - grey) / 255 above occupied_thresh
// is a wall, below free_thresh free space, the rest unknown. Ours keep the grid's shades, so they are left as they are.
void applyMapServerThresholds(cv::Mat& grey, const MapYaml& yaml) {
  const std::uint8_t unknown = greyOfCell(GridSnapshot::kUnknown);
  grey.forEach<std::uint8_t>([&](std::uint8_t& g, const int*) {
    const double p = (255.0 - g) / 255.0;
    g = p > yaml.occupied_thresh ? 0 : p < yaml.free_thresh ? 255 : unknown;
  });
}

}  // namespace

std::string yamlPathFor(const std::string& pgm_path) {
  return std::filesystem::path(pgm_path).replace_extension(".yaml").string();
}

Result<void> exportMapPgmYaml(const GridSnapshot& grid, const std::string& pgm_path, const FileSinkFactory& sinks) {
  if (auto ok = checkGrid(grid, pgm_path); !ok) return ok;
  const std::string pgm = encodePgm(gridToGrey(grid), "slamr map v" + std::to_string(kMapYamlVersion));
  if (auto written = writeWholeFile(sinks, pgm_path, pgm); !written) return written;
  MapYaml yaml;
  yaml.image = std::filesystem::path(pgm_path).filename().string();
  yaml.resolution_m = grid.resolution_m;
  yaml.origin_x_m = grid.origin_x_m;
  yaml.origin_y_m = grid.origin_y_m;
  return writeWholeFile(sinks, yamlPathFor(pgm_path), formatMapYaml(yaml));
}

Result<void> exportMapPng(const GridSnapshot& grid, const std::string& png_path, const FileSinkFactory& sinks) {
  if (auto ok = checkGrid(grid, png_path); !ok) return ok;
  return writePng(gridToGrey(grid), png_path, sinks);
}

Result<LoadedMap> loadMapYaml(const std::string& yaml_path) {
  auto text = readFileBytes(yaml_path, kMaxYamlBytes);
  if (!text) return std::unexpected(text.error());
  auto yaml = parseMapYaml(*text, yaml_path);
  if (!yaml) return std::unexpected(yaml.error());
  if (std::abs(yaml->origin_yaw_rad) > 1e-9) return makeError(yaml_path + ": rotated map origins are not supported");
  std::filesystem::path image(yaml->image);
  if (image.is_relative()) image = std::filesystem::path(yaml_path).parent_path() / image;
  auto bytes = readFileBytes(image.string(), kMaxPgmBytes);
  if (!bytes) return std::unexpected(bytes.error());
  auto grey = decodeMapImage(*bytes, image.string());
  if (!grey) return std::unexpected(grey.error());
  if (yaml->negate == 1) *grey = 255 - *grey;
  if (yaml->slamr_version == 0) applyMapServerThresholds(*grey, *yaml);
  const MapGeometry geometry{grey->cols, grey->rows, yaml->resolution_m, yaml->origin_x_m, yaml->origin_y_m};
  return LoadedMap{greyToGrid(*grey, geometry), *yaml};
}

}  // namespace slamr
