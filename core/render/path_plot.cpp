#include "core/render/path_plot.h"

#include <algorithm>
#include <cmath>

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include "core/io/text_parse.h"
#include "core/render/layout/scale_bar.h"
#include "core/render/map_scene.h"
#include "core/render/picture_output.h"
#include "core/render/render_style.h"
#include "core/render/text_environment.h"

namespace slamr::render {

namespace {

const QColor kSolidColour{0, 60, 180};
const QColor kDottedColour{200, 0, 0};
const QColor kGridColour{228, 228, 228};
constexpr double kDotGapPx = 7.0;

struct Extent {
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
};

Extent extentOf(const std::vector<Pose2D>& a, const std::vector<Pose2D>& b) {
  Extent e;
  for (const auto* path : {&a, &b})
    for (const Pose2D& p : *path) {
      e.min_x = std::min(e.min_x, p.x_m), e.max_x = std::max(e.max_x, p.x_m);
      e.min_y = std::min(e.min_y, p.y_m), e.max_y = std::max(e.max_y, p.y_m);
    }
  // A path shorter than half a metre is shown half a metre wide, centred.
  const double grow = 0.5 * std::max(0.0, 0.5 - std::max(e.max_x - e.min_x, e.max_y - e.min_y));
  return {e.min_x - grow, e.min_y - grow, e.max_x + grow, e.max_y + grow};
}

double gridStep_m(double px_per_m) { return scaleBarLength_m(px_per_m, 100.0); }

QString metres(double m) {
  return QString::fromStdString(formatFixed(m, m >= 1.0 ? 0 : (m >= 0.1 ? 1 : 2))) + QStringLiteral(" m");
}

struct LegendEntries {
  QString solid, dotted, bar;
};

LegendEntries legendOf(const PathPlotOptions& o, double px_per_m) {
  return {QString::fromStdString(o.solid_label), QString::fromStdString(o.dotted_label),
          metres(gridStep_m(px_per_m)) + QStringLiteral(" (grid)")};
}

// Sample width before each legend text, and the space after it.
double sampleW(int legend_px) { return 2.4 * legend_px; }

double legendWidth(const LegendEntries& e, int legend_px, double bar_px) {
  const QFontMetricsF fm(renderFont(legend_px));
  const double gap = 0.4 * legend_px, sep = 1.5 * legend_px;
  return 2 * (sampleW(legend_px) + gap + sep) + bar_px + gap + fm.horizontalAdvance(e.solid) +
         fm.horizontalAdvance(e.dotted) + fm.horizontalAdvance(e.bar);
}

PageBands bandsFor(double span_x, double span_y, double k, const PathPlotOptions& o, int title_h, int legend_h,
                   int pad, const LegendEntries& e, int legend_px) {
  const double body_w = span_x * k + 2 * o.margin_px, body_h = span_y * k + 2 * o.margin_px;
  const double bar_px = gridStep_m(k) * k;
  return stackBands(body_w, body_h, title_h, legend_h, legendWidth(e, legend_px, bar_px), pad);
}

}  // namespace

PathPlotLayout planPathPlot(const std::vector<Pose2D>& solid, const std::vector<Pose2D>& dotted,
                            const PathPlotOptions& o) {
  PathPlotLayout layout;
  const int size = std::max(200, o.size_px);
  layout.title_px = std::max(12, size / 40);
  layout.legend_px = std::max(10, size / 60);
  const int pad = int(std::lround(0.8 * layout.legend_px));
  const int title_h = o.title.empty() ? 0 : int(std::ceil(1.3 * layout.title_px));
  const int legend_h = int(std::ceil(1.6 * layout.legend_px));
  const Extent e = extentOf(solid, dotted);
  const double span_x = std::max(e.max_x - e.min_x, 1e-3), span_y = std::max(e.max_y - e.min_y, 1e-3);
  // As wide as asked; if that makes the page too tall, as tall as asked instead.
  const int overhead_h = title_h + legend_h + (title_h > 0 ? 4 : 3) * pad;
  double k = (size - 2.0 * pad - 2.0 * o.margin_px) / span_x;
  LegendEntries entries = legendOf(o, k);
  layout.page = bandsFor(span_x, span_y, k, o, title_h, legend_h, pad, entries, layout.legend_px);
  if (layout.page.height_px > size) {
    k = std::max(1e-6, (size - overhead_h - 2.0 * o.margin_px) / span_y);
    entries = legendOf(o, k);
    layout.page = bandsFor(span_x, span_y, k, o, title_h, legend_h, pad, entries, layout.legend_px);
  }
  const BoxPx& body = layout.page.body;
  const BoxPx inner{body.x + o.margin_px, body.y + o.margin_px, body.w - 2.0 * o.margin_px, body.h - 2.0 * o.margin_px};
  layout.frame = fitWorldBox(e.min_x, e.min_y, e.max_x, e.max_y, inner, 1e-3);
  return layout;
}

namespace {

QPointF toPage(const WorldFrame& f, const Pose2D& p) { return {f.toX(p.x_m), f.toY(p.y_m)}; }

// A metre grid (round steps) so distances can be read off the plot; only inside the plot's frame.
void paintGrid(QPainter& p, const PathPlotLayout& l) {
  const BoxPx& b = l.page.body;
  const WorldFrame& f = l.frame;
  const double step = gridStep_m(f.px_per_m);
  p.setPen(QPen(kGridColour, 1.0));
  // The world point at the body's lower-left corner, where the grid lines start.
  const double x0 = f.min_x_m + (b.x - f.left_px) / f.px_per_m;
  const double y0 = f.min_y_m - (b.bottom() - f.bottom_px) / f.px_per_m;
  for (double x = std::ceil(x0 / step) * step; f.toX(x) <= b.right(); x += step)
    p.drawLine(QPointF(f.toX(x), b.y), QPointF(f.toX(x), b.bottom()));
  for (double y = std::ceil(y0 / step) * step; f.toY(y) >= b.y; y += step)
    p.drawLine(QPointF(b.x, f.toY(y)), QPointF(b.right(), f.toY(y)));
  p.setPen(QPen(kLabelBorder, 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(b.x, b.y, b.w, b.h));
}

void paintSolid(QPainter& p, const WorldFrame& f, const std::vector<Pose2D>& path, double width_px) {
  if (path.empty()) return;
  QPainterPath line(toPage(f, path.front()));
  for (std::size_t i = 1; i < path.size(); ++i) line.lineTo(toPage(f, path[i]));
  p.setPen(QPen(kSolidColour, width_px, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.setBrush(Qt::NoBrush);
  p.drawPath(line);
}

// Dots every few pixels along the path, as the paper's dotted backward path.
void paintDotted(QPainter& p, const WorldFrame& f, const std::vector<Pose2D>& path, double dot_r_px) {
  p.setPen(Qt::NoPen);
  p.setBrush(kDottedColour);
  double carried = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const QPointF a = toPage(f, path[i - 1]), b = toPage(f, path[i]);
    const double len = std::hypot(b.x() - a.x(), b.y() - a.y());
    double t = kDotGapPx - carried;
    for (; t <= len; t += kDotGapPx) p.drawEllipse(a + (b - a) * (t / len), dot_r_px, dot_r_px);
    carried = len - (t - kDotGapPx);
  }
}

void paintLegend(QPainter& p, const PathPlotLayout& l, const PathPlotOptions& o, double line_px, double dot_r_px) {
  const BoxPx& band = l.page.legend;
  const LegendEntries e = legendOf(o, l.frame.px_per_m);
  const QFont font = renderFont(l.legend_px);
  const QFontMetricsF fm(font);
  const double em = l.legend_px, gap = 0.4 * em, sep = 1.5 * em, mid = band.centreY(), sw = sampleW(l.legend_px);
  double x = band.x;
  const auto text = [&](const QString& s) {
    p.setPen(kTextColour);
    p.setFont(font);
    p.drawText(QRectF(x, band.y, fm.horizontalAdvance(s) + 2, band.h), Qt::AlignLeft | Qt::AlignVCenter, s);
    x += fm.horizontalAdvance(s) + sep;
  };
  p.setPen(QPen(kSolidColour, line_px, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(QPointF(x, mid), QPointF(x + sw, mid));
  x += sw + gap;
  text(e.solid);
  p.setPen(Qt::NoPen);
  p.setBrush(kDottedColour);
  for (double d = 0.5 * dot_r_px; d <= sw; d += kDotGapPx) p.drawEllipse(QPointF(x + d, mid), dot_r_px, dot_r_px);
  x += sw + gap;
  text(e.dotted);
  const double bar = gridStep_m(l.frame.px_per_m) * l.frame.px_per_m, tick = 0.3 * em;
  p.setPen(QPen(kTextColour, 2.0, Qt::SolidLine, Qt::FlatCap));
  p.drawLine(QPointF(x, mid), QPointF(x + bar, mid));
  p.drawLine(QPointF(x, mid - tick), QPointF(x, mid + tick));
  p.drawLine(QPointF(x + bar, mid - tick), QPointF(x + bar, mid + tick));
  x += bar + gap;
  text(e.bar);
}

// Shrinks the title to 70 % if it is too wide, then elides what still does not fit.
void paintTitle(QPainter& p, const PathPlotLayout& l, const std::string& title) {
  if (title.empty()) return;
  const BoxPx& band = l.page.title;
  const QString text = QString::fromStdString(title);
  QFont font = renderFont(l.title_px, true);
  if (QFontMetricsF(font).horizontalAdvance(text) > band.w)
    font.setPixelSize(std::max(8, int(0.7 * l.title_px)));
  const QString shown = QFontMetricsF(font).elidedText(text, Qt::ElideRight, band.w);
  p.setFont(font);
  p.setPen(kTextColour);
  p.drawText(QRectF(band.x, band.y, band.w, band.h), Qt::AlignLeft | Qt::AlignVCenter, shown);
}

void paintPlot(QPainter& p, const std::vector<Pose2D>& solid, const std::vector<Pose2D>& dotted,
               const PathPlotOptions& o, const PathPlotLayout& l) {
  const double size = std::max(l.page.width_px, l.page.height_px);
  const double line_px = std::max(2.0, size / 400.0), dot_r_px = std::max(1.2, size / 650.0);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.fillRect(QRectF(0, 0, l.page.width_px, l.page.height_px), Qt::white);
  paintGrid(p, l);
  paintSolid(p, l.frame, solid, line_px);
  paintDotted(p, l.frame, dotted, dot_r_px);
  p.setBrush(Qt::NoBrush);
  if (!solid.empty()) {
    p.setPen(QPen(kSolidColour, line_px));
    p.drawEllipse(toPage(l.frame, solid.front()), 3 * line_px, 3 * line_px);
  }
  if (!dotted.empty()) {
    p.setPen(QPen(kDottedColour, 0.5 * line_px));
    p.drawEllipse(toPage(l.frame, dotted.back()), 4.5 * line_px, 4.5 * line_px);
  }
  paintTitle(p, l, o.title);
  paintLegend(p, l, o, line_px, dot_r_px);
}

}  // namespace

Result<std::string> plotPathsPng(const std::vector<Pose2D>& solid, const std::vector<Pose2D>& dotted,
                                 const PathPlotOptions& options) {
  if (solid.empty() && dotted.empty()) return makeError("nothing to plot: both paths are empty");
  const TextEnvironment text;
  if (auto ok = text.ready(); !ok) return std::unexpected(ok.error());
  const PathPlotLayout layout = planPathPlot(solid, dotted, options);
  return paintPng(QSize(layout.page.width_px, layout.page.height_px),
                  [&](QPainter& p) { paintPlot(p, solid, dotted, options, layout); });
}

}  // namespace slamr::render
