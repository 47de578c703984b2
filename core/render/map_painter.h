#pragma once
// Paints a planned map scene on any QPainter: a QImage for PNG, a QSvgGenerator for SVG.
class QPainter;

namespace slamr::render {

struct MapScene;

void paintMapScene(QPainter& painter, const MapScene& scene);

}  // namespace slamr::render
