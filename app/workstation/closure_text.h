#pragma once
// The words of Evaluate ▸ Cycle-closure test in the interface language: the plot's heading and legend and the
// numbers below it. `slamr closure` writes the same in English (cli::describeClosure); this is their tr() twin.
#include <QString>

#include <string>

#include "app/slamr/closure_job.h"
#include "core/render/path_plot.h"

namespace slamr {

// Heading, legend and size of the forward/backward plot of `result` for the run called `title`.
render::PathPlotOptions closurePlotOptions(const cli::ClosureResult& result, const QString& title, int size_px = 800);
// One line per number, as cli::describeClosure, translated.
QString closureSummary(const cli::ClosureResult& result);

}  // namespace slamr
