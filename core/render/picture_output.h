#pragma once
// Turning a painting into file bytes: a PNG that says it is 200 dpi, or an SVG of the same drawing.
#include <functional>
#include <string>

#include <QSize>

#include "core/common/result.h"

class QPainter;

namespace slamr::render {

using PaintFunction = std::function<void(QPainter&)>;

Result<std::string> paintPng(QSize size_px, const PaintFunction& paint);
Result<std::string> paintSvg(QSize size_px, const std::string& title, const PaintFunction& paint);

}  // namespace slamr::render
