// Draws bench/generalisation.sh's distributions as one PNG: a panel per metric, each run a dot (jittered
// sideways), with the median and 95th percentile marked, "tags" and "no tags" side by side.
//   distribution_plot RESULTS.tsv OUT.png
// RESULTS.tsv: a header line, then "metric<TAB>condition<TAB>value" lines (condition: tags | no tags).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Samples = std::map<std::string, std::map<std::string, std::vector<double>>>;  // metric -> condition -> values

Samples readSamples(const char* path, std::vector<std::string>& metric_order) {
  Samples samples;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string metric, condition, value;
    if (!std::getline(fields, metric, '\t') || !std::getline(fields, condition, '\t') || !std::getline(fields, value))
      continue;
    if (!samples.contains(metric)) metric_order.push_back(metric);
    samples[metric][condition].push_back(std::stod(value));
  }
  return samples;
}

double rank(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
}

// One panel: a linear axis from 0 to the worst value, the conditions as columns.
void drawPanel(cv::Mat& img, cv::Rect box, const std::string& metric,
               const std::map<std::string, std::vector<double>>& by_condition) {
  cv::rectangle(img, box, cv::Scalar(180, 180, 180));
  text(img, metric, {box.x + 8, box.y + 18});
  double top = 0.0;
  for (const auto& [c, v] : by_condition) top = std::max(top, *std::max_element(v.begin(), v.end()));
  top = top > 0.0 ? top * 1.05 : 1.0;
  const int plot_top = box.y + 30, plot_bottom = box.y + box.height - 28, left = box.x + 60;
  auto y_of = [&](double v) { return plot_bottom - static_cast<int>((plot_bottom - plot_top) * v / top); };
  for (int k = 0; k <= 4; ++k) {
    const double v = top * k / 4.0;
    cv::line(img, {left - 4, y_of(v)}, {box.x + box.width - 8, y_of(v)}, cv::Scalar(235, 235, 235));
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", v);
    text(img, label, {box.x + 6, y_of(v) + 4}, 0.38);
  }
  const int columns = static_cast<int>(by_condition.size());
  const int col_w = (box.x + box.width - 8 - left) / std::max(columns, 1);
  int col = 0;
  const cv::Scalar colours[] = {cv::Scalar(180, 90, 20), cv::Scalar(30, 120, 230)};
  for (const auto& [condition, values] : by_condition) {
    const int cx = left + col * col_w + col_w / 2;
    unsigned jitter = 12345;
    for (double v : values) {
      jitter = jitter * 1103515245u + 12345u;
      const int dx = static_cast<int>((jitter >> 16) % static_cast<unsigned>(col_w / 2)) - col_w / 4;
      cv::circle(img, {cx + dx, y_of(v)}, 3, colours[col % 2], cv::FILLED, cv::LINE_AA);
    }
    const double median = rank(values, 0.5), p95 = rank(values, 0.95);
    cv::line(img, {cx - col_w / 3, y_of(median)}, {cx + col_w / 3, y_of(median)}, cv::Scalar(0, 0, 0), 2);
    cv::line(img, {cx - col_w / 4, y_of(p95)}, {cx + col_w / 4, y_of(p95)}, cv::Scalar(0, 0, 200), 1);
    text(img, condition + " (n=" + std::to_string(values.size()) + ")", {cx - col_w / 3, plot_bottom + 18}, 0.4);
    ++col;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: distribution_plot RESULTS.tsv OUT.png\n");
    return 2;
  }
  std::vector<std::string> order;
  const Samples samples = readSamples(argv[1], order);
  if (samples.empty()) {
    std::fprintf(stderr, "distribution_plot: no samples in %s\n", argv[1]);
    return 1;
  }
  const int panel_w = 420, panel_h = 300, per_row = 3;
  const int rows = (static_cast<int>(order.size()) + per_row - 1) / per_row;
  cv::Mat img(rows * panel_h + 40, per_row * panel_w, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, "generalisation: black = median, red = 95th percentile, one dot per run", {10, 24}, 0.55);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int r = static_cast<int>(i) / per_row, c = static_cast<int>(i) % per_row;
    drawPanel(img, {c * panel_w + 4, 40 + r * panel_h + 4, panel_w - 8, panel_h - 8}, order[i], samples.at(order[i]));
  }
  if (!cv::imwrite(argv[2], img)) {
    std::fprintf(stderr, "distribution_plot: cannot write %s\n", argv[2]);
    return 1;
  }
  return 0;
}
