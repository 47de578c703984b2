#include "core/io/path_plot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/io/text_parse.h"

namespace slamr {

namespace {

struct Frame {
  double min_x, min_y, scale_px_per_m;
  int margin, height;
  cv::Point toPixel(const Pose2D& p) const {
    return {margin + static_cast<int>(std::lround((p.x_m - min_x) * scale_px_per_m)),
            height - margin - static_cast<int>(std::lround((p.y_m - min_y) * scale_px_per_m))};
  }
};

Frame frameFor(const std::vector<Pose2D>& a, const std::vector<Pose2D>& b, const PathPlotOptions& o, cv::Size& size) {
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
  for (const auto* path : {&a, &b}) {
    for (const Pose2D& p : *path) {
      min_x = std::min(min_x, p.x_m), max_x = std::max(max_x, p.x_m);
      min_y = std::min(min_y, p.y_m), max_y = std::max(max_y, p.y_m);
    }
  }
  const double span = std::max({max_x - min_x, max_y - min_y, 0.5});
  const double scale = (o.size_px - 2 * o.margin_px) / span;
  // Rounded, not truncated: span * (size / span) can come out a hair under size, and the longer side one pixel short.
  size = {static_cast<int>(std::lround((max_x - min_x) * scale)) + 2 * o.margin_px,
          static_cast<int>(std::lround((max_y - min_y) * scale)) + 2 * o.margin_px};
  return {min_x, min_y, scale, o.margin_px, size.height};
}

// A metre grid so distances can be read off the plot, with one labelled scale bar.
void drawGrid(cv::Mat& img, const Frame& f) {
  const double step_m = f.scale_px_per_m > 200 ? 0.1 : (f.scale_px_per_m > 40 ? 0.5 : 1.0);
  const cv::Scalar light(230, 230, 230);
  for (double x = std::floor(f.min_x / step_m) * step_m; ; x += step_m) {
    const int px = f.toPixel({x, f.min_y, 0}).x;
    if (px > img.cols) break;
    if (px >= 0) cv::line(img, {px, 0}, {px, img.rows}, light);
  }
  for (double y = std::floor(f.min_y / step_m) * step_m; ; y += step_m) {
    const int py = f.toPixel({f.min_x, y, 0}).y;
    if (py < 0) break;
    if (py <= img.rows) cv::line(img, {0, py}, {img.cols, py}, light);
  }
  const int bar = static_cast<int>(step_m * f.scale_px_per_m);
  cv::line(img, {10, img.rows - 12}, {10 + bar, img.rows - 12}, cv::Scalar(0, 0, 0), 2);
  cv::putText(img, formatFixed(step_m, 1) + " m", {14 + bar, img.rows - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

void drawSolid(cv::Mat& img, const Frame& f, const std::vector<Pose2D>& path, const cv::Scalar& colour) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    cv::line(img, f.toPixel(path[i - 1]), f.toPixel(path[i]), colour, 2, cv::LINE_AA);
  }
}

// Dots every few pixels along the path, as the paper's dotted backward path.
void drawDotted(cv::Mat& img, const Frame& f, const std::vector<Pose2D>& path, const cv::Scalar& colour) {
  double carried = 0.0;
  constexpr double kGap_px = 7.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const cv::Point2d a = f.toPixel(path[i - 1]), b = f.toPixel(path[i]);
    const double len = cv::norm(b - a);
    for (double t = kGap_px - carried; t <= len; t += kGap_px) {
      cv::circle(img, a + (b - a) * (t / len), 1, colour, cv::FILLED, cv::LINE_AA);
      carried = len - t;
    }
    if (len < kGap_px - carried) carried += len;
  }
}

}  // namespace

Result<std::string> plotPathsPng(const std::vector<Pose2D>& solid, const std::vector<Pose2D>& dotted,
                                 const PathPlotOptions& options) {
  if (solid.empty() && dotted.empty()) return makeError("nothing to plot: both paths are empty");
  cv::Size size;
  const Frame f = frameFor(solid, dotted, options, size);
  cv::Mat img(size, CV_8UC3, cv::Scalar(255, 255, 255));
  drawGrid(img, f);
  const cv::Scalar blue(180, 60, 0), red(0, 0, 200);
  drawSolid(img, f, solid, blue);
  drawDotted(img, f, dotted, red);
  if (!solid.empty()) cv::circle(img, f.toPixel(solid.front()), 6, blue, 2, cv::LINE_AA);
  if (!dotted.empty()) cv::circle(img, f.toPixel(dotted.back()), 9, red, 1, cv::LINE_AA);
  cv::putText(img, options.title, {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "solid: " + options.solid_label + "   dotted: " + options.dotted_label, {10, 38},
              cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) return makeError("PNG encoding failed");
  return std::string(png.begin(), png.end());
}

}  // namespace slamr
