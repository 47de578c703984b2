#pragma once
// The paper's Figure 9: the forward path drawn solid and the reversed replay dotted, on a metric grid, as PNG.
#include <string>
#include <vector>

#include "core/common/pose2d.h"
#include "core/common/result.h"

namespace slamr {

struct PathPlotOptions {
  int size_px = 800;        // the longer side of the image
  int margin_px = 50;
  std::string title;        // drawn at the top
  std::string solid_label = "forward";
  std::string dotted_label = "backward";
};

// PNG bytes of the two paths (either may be empty); start points marked with a circle.
Result<std::string> plotPathsPng(const std::vector<Pose2D>& solid, const std::vector<Pose2D>& dotted,
                                 const PathPlotOptions& options);

}  // namespace slamr
