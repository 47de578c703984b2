// canvas_frame: MapCanvas frame times over a 4000 × 4000 synthetic map.
// The canvas is shown at --width × --height with every live layer on it (scan, trajectory, robot,
// tags); for each zoom (fit, 0.7:1, 1:1 = one cell per pixel, 4× in) it is dragged round a circle like
// a user panning, and every frame is painted synchronously (repaint()). Reported per zoom: the
// paintEvent alone (wall and this thread's CPU) and the whole frame (paint + backing-store flush),
// median / p99 / max after a warm-up. Also: the first upload of the full snapshot and incremental
// updates of a small region (setMap, then the next frame). Never a ctest: see BENCHMARKS.md.
//   canvas_frame [--side 4000] [--width 1600] [--height 1000] [--frames 240] [--warmup 20]
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QWindow>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>

#include "bench/sample_stats.h"
#include "bench/synthetic_grid.h"
#include "bench/synthetic_overlays.h"
#include "widgets/map_canvas.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTarget_ms = 8.0;

double msSince(Clock::time_point begin) { return std::chrono::duration<double, std::milli>(Clock::now() - begin).count(); }

// This thread's CPU time: on a shared machine a wall time far above it means the thread was preempted.
double threadCpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// The real canvas with a stopwatch (wall and CPU) round its paintEvent.
class TimedCanvas : public slamr::MapCanvas {
 public:
  std::vector<double> paint_ms;
  std::vector<double> paint_cpu_ms;

 protected:
  void paintEvent(QPaintEvent* event) override {
    const double cpu_begin_ms = threadCpu_ms();
    const Clock::time_point begin = Clock::now();
    MapCanvas::paintEvent(event);
    paint_ms.push_back(msSince(begin));
    paint_cpu_ms.push_back(threadCpu_ms() - cpu_begin_ms);
  }
};

void sendMouse(QWidget& w, QEvent::Type type, QPointF pos) {
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  const Qt::MouseButtons buttons = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton;
  QMouseEvent event(type, pos, w.mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(&w, &event);
}

// Zooms at the centre by the wheel (as a user would) to `scale_px_per_m`, within 1/120 of a notch.
void zoomTo(QWidget& canvas, const slamr::MapCanvas& view, double scale_px_per_m) {
  const double steps = std::log(scale_px_per_m / view.view().scale_px_per_m()) / std::log(1.25);
  const QPointF centre = QRectF(canvas.rect()).center();
  QWheelEvent wheel(centre, canvas.mapToGlobal(centre), QPoint(), QPoint(0, int(std::lround(steps * 120.0))),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&canvas, &wheel);
}

double frame(TimedCanvas& canvas) {
  const Clock::time_point begin = Clock::now();
  canvas.repaint();
  return msSince(begin);
}

struct Sweep {
  std::vector<double> paint_ms;
  std::vector<double> paint_cpu_ms;
  std::vector<double> frame_ms;
};

// Drags the view round a circle of `radius_px`, one frame per step.
Sweep panSweep(TimedCanvas& canvas, int warmup, int frames, double radius_px) {
  Sweep sweep;
  const QPointF centre = QRectF(canvas.rect()).center();
  sendMouse(canvas, QEvent::MouseButtonPress, centre + QPointF(radius_px, 0.0));
  for (int i = 0; i < warmup + frames; ++i) {
    const double a = 2.0 * std::numbers::pi * (i + 1) / 120.0;
    sendMouse(canvas, QEvent::MouseMove, centre + radius_px * QPointF(std::cos(a), std::sin(a)));
    canvas.paint_ms.clear();
    canvas.paint_cpu_ms.clear();
    const double frame_ms = frame(canvas);
    if (i < warmup) continue;
    sweep.frame_ms.push_back(frame_ms);
    sweep.paint_ms.insert(sweep.paint_ms.end(), canvas.paint_ms.begin(), canvas.paint_ms.end());
    sweep.paint_cpu_ms.insert(sweep.paint_cpu_ms.end(), canvas.paint_cpu_ms.begin(), canvas.paint_cpu_ms.end());
  }
  sendMouse(canvas, QEvent::MouseButtonRelease, centre + radius_px * QPointF(1.0, 0.0));
  return sweep;
}

void printRow(const char* name, double scale, const Sweep& sweep) {
  using slamr::bench::describe;
  using slamr::bench::summarize;
  const auto paint = summarize(sweep.paint_ms, kTarget_ms);
  const auto cpu = summarize(sweep.paint_cpu_ms, kTarget_ms);
  const auto whole = summarize(sweep.frame_ms, kTarget_ms);
  std::printf("zoom %-5s (%.2f px/m)\n  paint: %s\n  paint CPU: %s\n  frame: %s\n", name, scale,
              describe(paint, kTarget_ms).c_str(), describe(cpu, kTarget_ms).c_str(), describe(whole, kTarget_ms).c_str());
  std::printf("RESULT zoom=%s frame_median_ms=%.3f frame_p99_ms=%.3f frame_max_ms=%.3f paint_median_ms=%.3f "
              "paint_p99_ms=%.3f paint_max_ms=%.3f paint_cpu_p99_ms=%.3f paint_cpu_max_ms=%.3f\n",
              name, whole.median_ms, whole.p99_ms, whole.max_ms, paint.median_ms, paint.p99_ms, paint.max_ms, cpu.p99_ms,
              cpu.max_ms);
}

void waitExposed(QWidget& w) {
  QElapsedTimer timer;
  timer.start();
  while ((!w.windowHandle() || !w.windowHandle()->isExposed()) && timer.elapsed() < 5000)
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  QApplication::processEvents();
}

// `grid` with `cells` columns of unknown added on its left, its cells keeping their world positions.
std::shared_ptr<const slamr::GridSnapshot> grownOnTheLeft(const slamr::GridSnapshot& grid, int cells) {
  auto grown = std::make_shared<slamr::GridSnapshot>(grid);
  grown->width_cells = grid.width_cells + cells;
  grown->origin_x_m = grid.origin_x_m - cells * grid.resolution_m;
  grown->cells.assign(std::size_t(grown->width_cells) * std::size_t(grid.height_cells), slamr::GridSnapshot::kUnknown);
  for (int row = 0; row < grid.height_cells; ++row)
    std::copy_n(grid.cells.begin() + std::ptrdiff_t(row) * grid.width_cells, grid.width_cells,
                grown->cells.begin() + std::ptrdiff_t(row) * grown->width_cells + cells);
  return grown;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("MapCanvas frame times over a large synthetic map"));
  parser.addHelpOption();
  const auto option = [](const char* name, const char* help, const char* value, const char* fallback) {
    return QCommandLineOption(QString::fromLatin1(name), QString::fromLatin1(help), QString::fromLatin1(value),
                              QString::fromLatin1(fallback));
  };
  const QCommandLineOption side = option("side", "map side (cells)", "n", "4000");
  const QCommandLineOption width = option("width", "canvas width", "px", "1600");
  const QCommandLineOption height = option("height", "canvas height", "px", "1000");
  const QCommandLineOption frames = option("frames", "measured frames per zoom", "n", "240");
  const QCommandLineOption warmup = option("warmup", "frames before measuring", "n", "20");
  parser.addOptions({side, width, height, frames, warmup});
  parser.process(app);
  const int side_cells = std::max(256, parser.value(side).toInt());
  const int n_frames = std::max(10, parser.value(frames).toInt());
  const int n_warmup = std::max(0, parser.value(warmup).toInt());
  constexpr double kResolution_m = 0.05;

  const auto grid = slamr::bench::makeSyntheticGrid(side_cells, kResolution_m);
  TimedCanvas canvas;
  canvas.resize(parser.value(width).toInt(), parser.value(height).toInt());
  canvas.show();
  waitExposed(canvas);
  std::printf("canvas_frame platform=%s map=%dx%d cells (%.0f m) canvas=%dx%d dpr=%.2f frames=%d warmup=%d\n",
              qPrintable(QGuiApplication::platformName()), side_cells, side_cells, side_cells * kResolution_m,
              canvas.width(), canvas.height(), canvas.devicePixelRatioF(), n_frames, n_warmup);

  double cpu_begin_ms = threadCpu_ms();
  Clock::time_point begin = Clock::now();
  canvas.setMap(grid);
  const double upload_ms = msSince(begin);
  const double upload_cpu_ms = threadCpu_ms() - cpu_begin_ms;
  const double first_frame_ms = frame(canvas);
  std::printf("first upload: setMap %.2f ms (CPU %.2f ms, %d tiles converted), first frame %.2f ms\n", upload_ms,
              upload_cpu_ms, canvas.lastConvertedTiles(), first_frame_ms);
  std::printf("RESULT first_upload_ms=%.3f first_upload_cpu_ms=%.3f first_frame_ms=%.3f\n", upload_ms, upload_cpu_ms,
              first_frame_ms);

  // Every layer of a live session over the grid: robot, its scan, a 10-minute trajectory, tags.
  constexpr int kPoses = 6000;
  constexpr int kTags = 20;
  const slamr::Pose2D robot{0.0, 0.0, 0.3};
  canvas.setRobotPose(0.0, robot);
  canvas.setLaserScan(slamr::bench::makeSyntheticScan(), robot);
  canvas.setTrajectory(slamr::bench::makeSyntheticTrajectory(kPoses, 6.0));
  canvas.setTagMarkers(slamr::bench::makeSyntheticTags(kTags, 5.0));
  std::printf("overlays: robot, a 682-beam scan, %d trajectory poses, %d tags\n", kPoses, kTags);

  const double one_to_one = 1.0 / kResolution_m;
  // 0.7:1 is between two reduced levels (smooth scaling of a level), the others land on one.
  const std::pair<const char*, double> zooms[] = {
      {"fit", 0.0}, {"0.7:1", 0.7 * one_to_one}, {"1:1", one_to_one}, {"4x", 4.0 * one_to_one}};
  for (const auto& [name, scale] : zooms) {
    canvas.fitToContent();
    if (scale > 0.0) zoomTo(canvas, canvas, scale);
    const double actual = canvas.view().scale_px_per_m();
    printRow(name, actual, panSweep(canvas, n_warmup, n_frames, 300.0));
  }

  // Incremental updates at 1:1: a small new wall each time, then the frame that shows it.
  canvas.fitToContent();
  zoomTo(canvas, canvas, one_to_one);
  std::vector<double> update_ms, update_cpu_ms, after_ms;
  std::shared_ptr<const slamr::GridSnapshot> current = grid;
  int converted = 0;
  for (int i = 0; i < 30; ++i) {
    auto next = slamr::bench::withSmallChange(*current, side_cells / 2 + 7 * i, side_cells / 2 + 5 * i);
    cpu_begin_ms = threadCpu_ms();
    begin = Clock::now();
    canvas.setMap(next);
    update_ms.push_back(msSince(begin));
    update_cpu_ms.push_back(threadCpu_ms() - cpu_begin_ms);
    converted = std::max(converted, canvas.lastConvertedTiles());
    after_ms.push_back(frame(canvas));
    current = std::move(next);
  }
  using slamr::bench::describe;
  using slamr::bench::summarize;
  const auto update = summarize(update_ms, kTarget_ms);
  const auto update_cpu = summarize(update_cpu_ms, kTarget_ms);
  const auto after = summarize(after_ms, kTarget_ms);
  std::printf("incremental (40x3 cells changed, at most %d tile(s) converted):\n  setMap: %s\n  setMap CPU: %s\n"
              "  next frame: %s\n",
              converted, describe(update, kTarget_ms).c_str(), describe(update_cpu, kTarget_ms).c_str(),
              describe(after, kTarget_ms).c_str());
  std::printf("RESULT incremental_median_ms=%.3f incremental_max_ms=%.3f incremental_cpu_median_ms=%.3f "
              "incremental_frame_median_ms=%.3f\n",
              update.median_ms, update.max_ms, update_cpu.median_ms, after.median_ms);

  // The grid grows as the SLAM grid does (OccupancyGrid::ensureContains): the robot left it on the left,
  // so 10 m of margin plus the overshoot (213 cells, off the tile lattice) are added there, the old cells
  // copied in place.
  const auto grown = grownOnTheLeft(*current, 213);
  cpu_begin_ms = threadCpu_ms();
  begin = Clock::now();
  canvas.setMap(grown);
  const double grown_ms = msSince(begin);
  const double grown_cpu_ms = threadCpu_ms() - cpu_begin_ms;
  std::printf("grown to %d cells: setMap %.2f ms (CPU %.2f ms, %d tiles converted)\n", grown->width_cells, grown_ms,
              grown_cpu_ms, canvas.lastConvertedTiles());
  std::printf("RESULT grown_ms=%.3f grown_cpu_ms=%.3f grown_tiles=%d\n", grown_ms, grown_cpu_ms, canvas.lastConvertedTiles());
  return 0;
}
