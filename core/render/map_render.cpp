#include "core/render/map_render.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <QPainter>

#include "core/render/map_painter.h"
#include "core/render/map_scene.h"
#include "core/render/picture_output.h"
#include "core/render/text_environment.h"

namespace slamr::render {

namespace {

template <typename Encode>
Result<std::string> renderWith(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options,
                               Encode encode) {
  const TextEnvironment text;
  if (auto ok = text.ready(); !ok) return std::unexpected(ok.error());
  auto scene = planMapScene(grid, picture, options);
  if (!scene) return std::unexpected(scene.error());
  const QSize size(scene->page.width_px, scene->page.height_px);
  return encode(size, [&](QPainter& painter) { paintMapScene(painter, *scene); });
}

}  // namespace

PictureFormat pictureFormatOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".svg" ? PictureFormat::Svg : PictureFormat::Png;
}

Result<std::string> renderMapPng(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options) {
  return renderWith(grid, picture, options,
                    [](QSize size, const PaintFunction& paint) { return paintPng(size, paint); });
}

Result<std::string> renderMapSvg(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options) {
  return renderWith(grid, picture, options,
                    [&](QSize size, const PaintFunction& paint) { return paintSvg(size, picture.title, paint); });
}

Result<void> exportMapPicture(const GridSnapshot& grid, const MapPicture& picture, const MapRenderOptions& options,
                              const std::string& path, const FileSinkFactory& sinks) {
  auto bytes = pictureFormatOf(path) == PictureFormat::Svg ? renderMapSvg(grid, picture, options)
                                                           : renderMapPng(grid, picture, options);
  if (!bytes) return makeError(path + ": " + bytes.error().message);
  return writeWholeFile(sinks, path, *bytes);
}

}  // namespace slamr::render
