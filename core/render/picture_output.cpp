#include "core/render/picture_output.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>

#include "core/render/render_style.h"

namespace slamr::render {

namespace {

// A picture this large would need gigabytes; refuse instead of failing inside Qt.
constexpr int kMaxSidePx = 30000;

Result<void> checkSize(QSize size) {
  if (size.width() <= 0 || size.height() <= 0 || size.width() > kMaxSidePx || size.height() > kMaxSidePx)
    return makeError("picture: a size of " + std::to_string(size.width()) + " x " + std::to_string(size.height()) +
                     " px cannot be drawn");
  return {};
}

}  // namespace

Result<std::string> paintPng(QSize size_px, const PaintFunction& paint) {
  if (auto ok = checkSize(size_px); !ok) return std::unexpected(ok.error());
  QImage image(size_px, QImage::Format_RGB32);
  if (image.isNull()) return makeError("picture: out of memory for the image");
  image.setDotsPerMeterX(static_cast<int>(kDotsPerMetre));
  image.setDotsPerMeterY(static_cast<int>(kDotsPerMetre));
  {
    QPainter painter(&image);
    paint(painter);
  }
  QBuffer buffer;
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return makeError("picture: PNG encoding failed");
  return buffer.data().toStdString();
}

Result<std::string> paintSvg(QSize size_px, const std::string& title, const PaintFunction& paint) {
  if (auto ok = checkSize(size_px); !ok) return std::unexpected(ok.error());
  QBuffer buffer;
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(size_px);
  svg.setViewBox(QRect(QPoint(0, 0), size_px));
  svg.setResolution(static_cast<int>(kPrintDpi));
  svg.setTitle(QString::fromStdString(title));
  {
    QPainter painter;
    if (!painter.begin(&svg)) return makeError("picture: the SVG generator could not start");
    paint(painter);
  }
  return buffer.data().toStdString();
}

}  // namespace slamr::render
