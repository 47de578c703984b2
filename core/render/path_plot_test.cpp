// The cycle-closure plot: the asked size, and title, legend and both whole paths on the page, also for a log as
// large as mit-csail.
#include <QImage>
#include <QTest>

#include <cmath>
#include <filesystem>
#include <variant>

#include "core/io/carmen_reader.h"
#include "core/render/path_plot.h"

namespace slamr::render {
namespace {

QImage decode(const std::string& png) {
  return QImage::fromData(reinterpret_cast<const uchar*>(png.data()), int(png.size()), "PNG");
}

// A path and a copy turned by 8 degrees about its start: the backward run drifting away, as on a long log.
std::vector<Pose2D> drifted(const std::vector<Pose2D>& path) {
  std::vector<Pose2D> out;
  const double c = std::cos(0.14), s = std::sin(0.14), x0 = path.front().x_m, y0 = path.front().y_m;
  for (const Pose2D& p : path) {
    const double dx = p.x_m - x0, dy = p.y_m - y0;
    out.push_back({x0 + c * dx - s * dy + 1.5, y0 + s * dx + c * dy - 2.0, p.heading_rad});
  }
  return out;
}

std::vector<Pose2D> odometryOf(const std::string& log) {
  std::vector<Pose2D> poses;
  auto reader = CarmenReader::open(log, {}, {});
  if (!reader) return poses;
  while (auto m = reader->next()) {
    const auto* scan = std::get_if<LaserScan>(&*m);
    if (scan && scan->has_odometry) poses.push_back(scan->odometry_pose);
  }
  return poses;
}

bool isPathColour(QRgb rgb) {
  const QColor c(rgb);
  return (c.blue() > 120 && c.red() < 90) || (c.red() > 150 && c.green() < 90 && c.blue() < 90);
}

// Checks the page: the paths inside the plot's body, the body apart from the bands, text in the title band and no
// path there, and the legend band holding its text.
void checkPage(const std::vector<Pose2D>& solid, const std::vector<Pose2D>& dotted, const PathPlotOptions& options) {
  const PathPlotLayout layout = planPathPlot(solid, dotted, options);
  const PageBands& page = layout.page;
  QVERIFY(!page.title.overlaps(page.body));
  QVERIFY(!page.legend.overlaps(page.body));
  QCOMPARE(std::max(page.width_px, page.height_px), options.size_px);
  for (const auto* path : {&solid, &dotted})
    for (const Pose2D& p : *path)
      QVERIFY(page.body.containsPoint(layout.frame.toX(p.x_m), layout.frame.toY(p.y_m)));
  auto png = plotPathsPng(solid, dotted, options);
  QVERIFY2(png, png ? "" : png.error().message.c_str());
  const QImage image = decode(*png);
  QCOMPARE(image.size(), QSize(page.width_px, page.height_px));
  int title_text = 0, title_path = 0, legend_text = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb rgb = image.pixel(x, y);
      if (page.title.containsPoint(x, y)) {
        title_text += qGray(rgb) < 80 && !isPathColour(rgb);
        title_path += isPathColour(rgb);
      }
      if (page.legend.containsPoint(x, y)) legend_text += qGray(rgb) < 80 && !isPathColour(rgb);
    }
  QVERIFY(title_text > 100);
  QCOMPARE(title_path, 0);
  QVERIFY(legend_text > 100);
}

}  // namespace

class PathPlotTest : public QObject {
  Q_OBJECT

 private slots:
  void theLongerSideIsExactlyTheAskedSizeWhateverTheSpan() {
    // Spans where span * (size / span) can come out a hair under the size in doubles.
    for (const double span_m : {0.55, 0.574, 1.0, 3.7, 12.5}) {
      const auto png = plotPathsPng({{0.0, 0.0, 0.0}, {span_m, 0.1, 0.0}}, {}, PathPlotOptions{});
      QVERIFY(png);
      const QImage image = decode(*png);
      QCOMPARE(image.width(), 800);
      QVERIFY(image.height() < 800);
      QVERIFY(image.height() > 2 * PathPlotOptions{}.margin_px + 20);  // the margins, the legend, the 0.1 m of y
    }
  }

  void aTallPlotKeepsItsTitleAndLegend() {
    std::vector<Pose2D> solid;
    for (int k = 0; k <= 100; ++k) solid.push_back({0.3 * std::sin(0.2 * k), 0.4 * k, 0.0});
    PathPlotOptions options;
    options.title = "tall: cycle closure 12.34 mm over 101 readings";
    checkPage(solid, drifted(solid), options);
  }

  void mitCsailFitsWithTitleAndLegend() {
    const std::string log = std::string(SLAMR_DATASETS_DIR) + "/mit-csail.clf";
    if (!std::filesystem::exists(log)) QSKIP(("mit-csail.clf is not in " SLAMR_DATASETS_DIR "; skipped"));
    const std::vector<Pose2D> solid = odometryOf(log);
    QVERIFY(solid.size() > 1000);
    PathPlotOptions options;
    options.size_px = 1200;
    options.title = "mit-csail.clf: cycle closure 7333.00 mm over 1988 readings";
    options.dotted_label = "backward (reversed replay)";
    checkPage(solid, drifted(solid), options);
  }

  void aTitleWiderThanThePageIsShortenedNotCut() {
    PathPlotOptions options;
    options.size_px = 600;
    options.title = std::string(200, 'W');
    checkPage({{0, 0, 0}, {1, 1, 0}}, {}, options);
  }

  void nothingToPlotIsAnError() { QVERIFY(!plotPathsPng({}, {}, {})); }
};

}  // namespace slamr::render

int runPathPlotTest(int argc, char** argv) {
  slamr::render::PathPlotTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "path_plot_test.moc"
