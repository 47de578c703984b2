#pragma once
// What Evaluate ▸ Cycle-closure test shows: the forward/backward plot and the numbers.
#include <QImage>
#include <QString>

#include <cstddef>
#include <optional>

namespace slamr {

struct ClosureReport {
  QString title;                            // the source's file name or world
  QImage plot;                              // forward solid, backward dotted (the paper's Figure 9)
  QString summary;                          // the `slamr closure` text, mm
  std::size_t readings = 0;                 // laser scans
  double closure_error_m = 0.0;             // backward end vs forward start
  std::optional<double> forward_ate_rms_m;  // when the ground truth is known (simulated runs)
  std::optional<double> forward_heading_max_rad;   // the worst heading error of the forward run, same condition
  std::optional<double> final_heading_error_rad;   // and at its last pose
};

}  // namespace slamr
