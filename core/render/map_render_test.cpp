// The labelled map: cropped to what was seen, accented names drawn as text (PNG pixels) and kept as UTF-8 (SVG),
// labels apart, files written in the format their name asks for.
#include <QFontMetricsF>
#include <QImage>
#include <QTest>

#include "core/render/map_render.h"
#include "core/render/map_scene.h"
#include "core/render/render_style.h"

namespace slamr::render {
namespace {

// 10 m x 10 m of unknown with a seen 3 m x 2 m room (walls on its border) at x 2..5, y 3..5.
GridSnapshot roomGrid() {
  GridSnapshot g;
  g.width_cells = g.height_cells = 200;
  g.resolution_m = 0.05;
  g.cells.assign(200 * 200, GridSnapshot::kUnknown);
  for (int row = 60; row < 100; ++row)
    for (int col = 40; col < 100; ++col) {
      const bool wall = row == 60 || row == 99 || col == 40 || col == 99;
      g.cells[std::size_t(row) * 200 + std::size_t(col)] = wall ? GridSnapshot::kOccupied : GridSnapshot::kFree;
    }
  return g;
}

MapPicture pictureWith(std::vector<MapLabel> labels) {
  MapPicture p;
  p.title = "Sala de pruebas";
  p.trajectory = {{2.5, 3.5, 0}, {4.5, 3.5, 0}, {4.5, 4.5, 0}, {2.5, 4.5, 0}};
  p.labels = std::move(labels);
  return p;
}

QImage decode(const std::string& png) {
  return QImage::fromData(reinterpret_cast<const uchar*>(png.data()), int(png.size()), "PNG");
}

// Pixels in box darker than the label's background: glyph strokes.
int darkPixelsIn(const QImage& image, const BoxPx& box) {
  int dark = 0;
  for (int y = int(box.y) + 1; y < int(box.bottom()) - 1; ++y)
    for (int x = int(box.x) + 1; x < int(box.right()) - 1; ++x)
      if (qGray(image.pixel(x, y)) < 100) ++dark;
  return dark;
}

}  // namespace

class MapRenderTest : public QObject {
  Q_OBJECT

 private slots:
  void theFontHasTheAccents() {
    const QFontMetricsF fm(renderFont(pxOfPoints(kLabelPt)));
    for (const char32_t c : {U'ó', U'í', U'é', U'ñ', U'á'}) QVERIFY2(fm.inFontUcs4(c), "a glyph is missing");
  }

  void cropsToTheSeenRoomPlusTheMargin() {
    const GridSnapshot grid = roomGrid();
    auto scene = planMapScene(grid, pictureWith({}), {});
    QVERIFY(scene);
    QCOMPARE(scene->crop, (CellBox{30, 110, 50, 110}));  // 0.5 m = 10 cells around the room
    QCOMPARE(scene->px_per_cell, kMaxPxPerCell);  // 80 cells: 1800 / 80 = 22 px, capped
    QCOMPARE(scene->page.body.w, 80.0 * scene->px_per_cell);
    QVERIFY(!scene->page.title.overlaps(scene->page.body));
    QVERIFY(!scene->page.legend.overlaps(scene->page.body));
    // The whole grid on request.
    MapRenderOptions whole;
    whole.crop = false;
    whole.px_per_cell = 2;
    auto full = planMapScene(grid, pictureWith({}), whole);
    QVERIFY(full);
    QCOMPARE(full->page.body.w, 400.0);
  }

  void pngDrawsTheAccentedLabelAsText() {
    const GridSnapshot grid = roomGrid();
    const MapPicture picture = pictureWith({{3.0, 4.0, "cajón"}});
    auto png = renderMapPng(grid, picture, {});
    QVERIFY2(png, png ? "" : png.error().message.c_str());
    const QImage image = decode(*png);
    auto scene = planMapScene(grid, picture, {});
    QVERIFY(scene);
    QCOMPARE(image.size(), QSize(scene->page.width_px, scene->page.height_px));
    QCOMPARE(image.dotsPerMeterX(), int(kDotsPerMetre));
    const BoxPx box = scene->labels.at(0).placed.box;
    QVERIFY(darkPixelsIn(image, box) > 50);
    // The accent is drawn, not dropped or replaced: "cajon" leaves other pixels in the same box.
    auto plain_png = renderMapPng(grid, pictureWith({{3.0, 4.0, "cajon"}}), {});
    QVERIFY(plain_png);
    const QImage plain = decode(*plain_png);
    QCOMPARE(plain.size(), image.size());
    int differing = 0;
    for (int y = int(box.y); y < int(box.bottom()); ++y)
      for (int x = int(box.x); x < int(box.right()); ++x) differing += image.pixel(x, y) != plain.pixel(x, y);
    QVERIFY(differing > 10);
    // The trajectory is drawn in its colour along y = 3.5 m.
    const QPointF on_path = scene->trajectory.at(0) + QPointF(40, 0);
    const QColor c = image.pixelColor(on_path.toPoint());
    QVERIFY(c.blue() > 150 && c.red() < 80);
  }

  void crowdedLabelsDoNotOverlap() {
    std::vector<MapLabel> labels;
    const char* names[] = {"cajón", "estantería", "Café planta", "papelera", "maceta", "mesa", "silla", "puerta"};
    for (int k = 0; k < 8; ++k) labels.push_back({3.0 + 0.05 * k, 4.0 + 0.03 * k, names[k]});
    auto scene = planMapScene(roomGrid(), pictureWith(labels), {});
    QVERIFY(scene);
    for (std::size_t i = 0; i < scene->labels.size(); ++i) {
      QVERIFY(scene->labels[i].placed.clear);
      QVERIFY(scene->page.body.contains(scene->labels[i].placed.box));
      for (std::size_t j = i + 1; j < scene->labels.size(); ++j)
        QVERIFY(!scene->labels[i].placed.box.overlaps(scene->labels[j].placed.box));
    }
  }

  void svgKeepsTheUtf8Text() {
    const MapPicture picture =
        pictureWith({{3.0, 4.0, "cajón"}, {4.0, 4.2, "estantería"}, {3.5, 3.2, "Café planta"}});
    auto svg = renderMapSvg(roomGrid(), picture, {});
    QVERIFY2(svg, svg ? "" : svg.error().message.c_str());
    QVERIFY(svg->find("<svg") != std::string::npos);
    for (const char* text : {"cajón", "estantería", "Café planta", "Sala de pruebas"})
      QVERIFY2(svg->find(text) != std::string::npos, text);
  }

  void exportPicksTheFormatByExtension() {
    MemoryFileStore store;
    const GridSnapshot grid = roomGrid();
    QVERIFY(exportMapPicture(grid, pictureWith({}), {}, "out/map.SVG", memorySinkFactory(store)));
    QVERIFY(exportMapPicture(grid, pictureWith({}), {}, "out/map.png", memorySinkFactory(store)));
    QCOMPARE(store.files().size(), std::size_t(2));
    QVERIFY(store.files().at("out/map.SVG").find("<svg") != std::string::npos);
    QCOMPARE(store.files().at("out/map.png").substr(1, 3), std::string("PNG"));
  }

  void anEmptyGridIsAnErrorNotACrash() {
    MemoryFileStore store;
    const auto r = exportMapPicture(GridSnapshot{}, pictureWith({}), {}, "m.png", memorySinkFactory(store));
    QVERIFY(!r);
    QVERIFY(r.error().message.find("m.png") != std::string::npos);
    QVERIFY(store.files().empty());
  }
};

}  // namespace slamr::render

int runMapRenderTest(int argc, char** argv) {
  slamr::render::MapRenderTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "map_render_test.moc"
