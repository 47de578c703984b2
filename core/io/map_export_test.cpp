#include "core/io/map_export.h"

#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "core/io/pgm.h"
#include "core/io/testing/test_files.h"

namespace slamr {
namespace {

// 5 x 4 cells of 0.1 m, origin (-1.0, 2.0); one occupied cell at col 3, row 1 (world centre (-0.65, 2.15)),
// one free cell at col 0, row 3 (top row in the image).
GridSnapshot sampleGrid() {
  GridSnapshot grid;
  grid.width_cells = 5;
  grid.height_cells = 4;
  grid.resolution_m = 0.1;
  grid.origin_x_m = -1.0;
  grid.origin_y_m = 2.0;
  grid.cells.assign(20, GridSnapshot::kUnknown);
  grid.cells[1 * 5 + 3] = GridSnapshot::kOccupied;
  grid.cells[3 * 5 + 0] = GridSnapshot::kFree;
  return grid;
}

TEST(MapImage, GreyLevels) {
  EXPECT_EQ(greyOfCell(GridSnapshot::kOccupied), 0);
  EXPECT_EQ(greyOfCell(GridSnapshot::kFree), 255);
  EXPECT_EQ(greyOfCell(GridSnapshot::kUnknown), 128);
  for (int g = 0; g < 256; ++g) EXPECT_EQ(greyOfCell(cellOfGrey(static_cast<std::uint8_t>(g))), g);
}

TEST(MapImage, TopImageRowIsHighestY) {
  const cv::Mat grey = gridToGrey(sampleGrid());
  ASSERT_EQ(grey.rows, 4);
  ASSERT_EQ(grey.cols, 5);
  EXPECT_EQ(grey.at<unsigned char>(0, 0), 255);  // grid row 3
  EXPECT_EQ(grey.at<unsigned char>(2, 3), 0);    // grid row 1
  EXPECT_EQ(grey.at<unsigned char>(3, 3), 128);
}

TEST(MapImage, WorldPixelHelpers) {
  const MapGeometry g = geometryOf(sampleGrid());
  EXPECT_EQ(worldToPixel(g, -0.65, 2.15), (PixelIndex{3, 2}));
  EXPECT_EQ(worldToPixel(g, -0.999, 2.001), (PixelIndex{0, 3}));
  EXPECT_EQ(worldToPixel(g, -0.501, 2.399), (PixelIndex{4, 0}));
  EXPECT_FALSE(worldToPixel(g, -1.001, 2.1));
  EXPECT_FALSE(worldToPixel(g, -0.7, 2.4001));
  double x = 0, y = 0;
  pixelCentreToWorld(g, {3, 2}, x, y);
  EXPECT_NEAR(x, -0.65, 1e-12);
  EXPECT_NEAR(y, 2.15, 1e-12);
  const cv::Point2d p = worldToImage(g, -1.0, 2.4);
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
}

TEST(MapExport, PgmAndYamlPlaceTheOccupiedCellCorrectly) {
  MemoryFileStore store;
  ASSERT_TRUE(exportMapPgmYaml(sampleGrid(), "out/map.pgm", memorySinkFactory(store)));
  const std::string* pgm = store.find("out/map.pgm");
  const std::string* yaml_text = store.find("out/map.yaml");
  ASSERT_NE(pgm, nullptr);
  ASSERT_NE(yaml_text, nullptr);
  EXPECT_NE(yaml_text->find("image: map.pgm\n"), std::string::npos);
  EXPECT_NE(yaml_text->find("origin: [-1.000000, 2.000000, 0.000000]"), std::string::npos);
  EXPECT_NE(yaml_text->find("negate: 0"), std::string::npos);
  EXPECT_NE(yaml_text->find("occupied_thresh: 0.650"), std::string::npos);
  EXPECT_NE(yaml_text->find("free_thresh: 0.196"), std::string::npos);
  EXPECT_TRUE(yaml_text->starts_with("# slamr map v1"));

  auto grey = decodePgm(*pgm, "map.pgm");
  ASSERT_TRUE(grey);
  EXPECT_EQ(cv::countNonZero(*grey != gridToGrey(sampleGrid())), 0);
  auto yaml = parseMapYaml(*yaml_text, "map.yaml");
  ASSERT_TRUE(yaml) << yaml.error().message;
  EXPECT_EQ(yaml->slamr_version, 1);
  // map_server's rule: pixel (c, r) centre = origin + ((c + 0.5) * res, (height - r - 0.5) * res).
  cv::Point dark{-1, -1};
  cv::minMaxLoc(*grey, nullptr, nullptr, &dark, nullptr);
  const MapGeometry g{grey->cols, grey->rows, yaml->resolution_m, yaml->origin_x_m, yaml->origin_y_m};
  double x = 0, y = 0;
  pixelCentreToWorld(g, {dark.x, dark.y}, x, y);
  EXPECT_NEAR(x, -0.65, 1e-9);
  EXPECT_NEAR(y, 2.15, 1e-9);
}

TEST(MapExport, LoadFromDiskGivesTheGridBack) {
  testing::TempDir dir;
  ASSERT_TRUE(exportMapPgmYaml(sampleGrid(), dir.file("m.pgm"), diskSinkFactory()));
  auto loaded = loadMapYaml(dir.file("m.yaml"));
  ASSERT_TRUE(loaded) << loaded.error().message;
  const GridSnapshot& grid = loaded->grid;
  EXPECT_EQ(grid.width_cells, 5);
  EXPECT_EQ(grid.height_cells, 4);
  EXPECT_DOUBLE_EQ(grid.resolution_m, 0.1);
  EXPECT_DOUBLE_EQ(grid.origin_x_m, -1.0);
  EXPECT_DOUBLE_EQ(grid.origin_y_m, 2.0);
  EXPECT_EQ(grid.at(3, 1), GridSnapshot::kOccupied);
  EXPECT_EQ(grid.at(0, 3), GridSnapshot::kFree);
  EXPECT_NEAR(grid.occupancy(2, 2), 0.5, 0.01);
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A map another tool wrote: map_saver's PGM header comment, a YAML with comments and a block-list origin.
TEST(MapExport, LoadsAMapServerPairWrittenByAnotherTool) {
  testing::TempDir dir;
  std::string pgm = "P5\n# CREATOR: map_saver.cpp 0.100 m/pix\n3 2\n255\n";
  pgm += std::string{'\0', '\xfe', '\xcd'} + std::string{'\xfe', '\xfe', '\xfe'};  // top row first
  writeText(dir.file("office.pgm"), pgm);
  writeText(dir.file("office.yaml"), "image: office.pgm  # beside this file\nresolution: 0.1\n"
                                     "origin:\n- -3.0\n- 1.5\n- 0.0\nnegate: 0\noccupied_thresh: 0.65\n"
                                     "free_thresh: 0.196\nmode: trinary\n");
  auto loaded = loadMapYaml(dir.file("office.yaml"));
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded->grid.width_cells, 3);
  EXPECT_EQ(loaded->grid.height_cells, 2);
  EXPECT_DOUBLE_EQ(loaded->grid.origin_x_m, -3.0);
  EXPECT_DOUBLE_EQ(loaded->grid.origin_y_m, 1.5);
  EXPECT_EQ(loaded->grid.at(0, 1), GridSnapshot::kOccupied);  // the image's top-left pixel is the top row
  EXPECT_EQ(loaded->grid.at(1, 0), GridSnapshot::kFree);
}

// map_server reads PNG images too, and a flow-mapping YAML is still YAML.
TEST(MapExport, LoadsAMapServerYamlNamingAPng) {
  testing::TempDir dir;
  cv::Mat grey(2, 2, CV_8UC1, cv::Scalar(254));
  grey.at<unsigned char>(1, 1) = 0;  // bottom-right: occupied
  ASSERT_TRUE(cv::imwrite(dir.file("lab.png"), grey));
  writeText(dir.file("lab.yaml"), "{image: lab.png, resolution: 0.5, origin: [0, 0, 0], negate: 0}\n");
  auto loaded = loadMapYaml(dir.file("lab.yaml"));
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded->grid.at(1, 0), GridSnapshot::kOccupied);
  EXPECT_EQ(loaded->grid.at(0, 1), GridSnapshot::kFree);
  writeText(dir.file("lab.png"), "not an image");
  auto broken = loadMapYaml(dir.file("lab.yaml"));
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message.find("lab.png"), std::string::npos) << broken.error().message;
}

TEST(MapExport, PngHasTheSamePixels) {
  MemoryFileStore store;
  ASSERT_TRUE(exportMapPng(sampleGrid(), "m.png", memorySinkFactory(store)));
  const std::string& png = *store.find("m.png");
  const cv::Mat decoded = cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(decoded.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(decoded != gridToGrey(sampleGrid())), 0);
}

TEST(MapExport, EmptyGridIsAnError) {
  MemoryFileStore store;
  EXPECT_FALSE(exportMapPgmYaml(GridSnapshot{}, "m.pgm", memorySinkFactory(store)));
  GridSnapshot wrong = sampleGrid();
  wrong.cells.pop_back();
  EXPECT_FALSE(exportMapPng(wrong, "m.png", memorySinkFactory(store)));
  EXPECT_TRUE(store.files().empty());
}

}  // namespace
}  // namespace slamr
