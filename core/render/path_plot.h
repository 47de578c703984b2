#pragma once
// The paper's Figure 9: the forward path drawn solid and the reversed replay dotted, on a metric grid, as PNG.
// The page reserves a title band above and a legend band below the plot, and the plot is fitted to both paths,
// so a large log (mit-csail) neither runs over the title and legend nor loses its ends.
#include <string>
#include <vector>

#include "core/common/pose2d.h"
#include "core/common/result.h"
#include "core/io/file_sink.h"
#include "core/render/layout/page_layout.h"

namespace slamr::render {

struct PathPlotOptions {
  int size_px = 800;     // the longer side of the image
  int margin_px = 20;    // between the paths' extent and the plot's frame
  std::string title;     // UTF-8, drawn in the title band (shrunk, then elided, if wider than the page)
  std::string solid_label = "forward";
  std::string dotted_label = "backward";
};

// Where the plot goes: the page's bands and the world → pixel frame of its body.
struct PathPlotLayout {
  PageBands page;
  WorldFrame frame;
  int title_px = 0;   // font sizes, from size_px
  int legend_px = 0;
};

// Needs a TextEnvironment: the legend's width comes from font metrics.
PathPlotLayout planPathPlot(const std::vector<Pose2D>& solid, const std::vector<Pose2D>& dotted,
                            const PathPlotOptions& options);

// PNG bytes of the two paths (either may be empty); start points marked with a circle.
Result<std::string> plotPathsPng(const std::vector<Pose2D>& solid, const std::vector<Pose2D>& dotted,
                                 const PathPlotOptions& options);

}  // namespace slamr::render
