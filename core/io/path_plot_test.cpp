#include "core/io/path_plot.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace slamr {
namespace {

// Width and height from the PNG's IHDR chunk (big-endian, right after the 8-byte signature and chunk header).
std::pair<int, int> pngSize(const std::string& png) {
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(png.at(at + k));
    return static_cast<int>(v);
  };
  return {be32(16), be32(20)};
}

TEST(PathPlot, TheLongerSideIsExactlyTheAskedSizeWhateverTheSpan) {
  // 0.55 m is one of the spans where span * (700 px / span) comes out a hair under 700 in doubles: a truncated
  // size then drew the plot one pixel short.
  for (const double span_m : {0.55, 0.574, 1.0, 3.7, 12.5}) {
    const auto png = plotPathsPng({{0.0, 0.0, 0.0}, {span_m, 0.1, 0.0}}, {}, PathPlotOptions{});
    ASSERT_TRUE(png) << png.error().message;
    const auto [w, h] = pngSize(*png);
    EXPECT_EQ(w, 800) << "span " << span_m;
    EXPECT_LT(h, 800);
    EXPECT_GT(h, 100);  // the margins, plus the 0.1 m of y
  }
}

}  // namespace
}  // namespace slamr
