#include "app/workstation/closure_text.h"

#include <QCoreApplication>

#include <numbers>
#include <optional>

namespace slamr {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The translation context of these words (lupdate sees ClosureText::tr).
class ClosureText {
  Q_DECLARE_TR_FUNCTIONS(ClosureText)
};

QString mm(double m) { return QString::number(1000.0 * m, 'f', 2); }
QString deg(double rad) { return QString::number(rad * kDegPerRad, 'f', 2); }

// `which` is already translated ("forward", "backward", "odometry").
QString ateLine(const QString& which, const AbsoluteTrajectoryError& a) {
  return ClosureText::tr("%1 ATE mean %2 mm rms %3 mm max %4 mm, heading rms %5° max %6°, final pose %7 mm %8°")
      .arg(which, mm(a.mean_m), mm(a.rms_m), mm(a.max_m), deg(a.heading_rms_rad), deg(a.heading_max_rad),
           mm(a.final_error_m), deg(a.final_heading_error_rad));
}

}  // namespace

render::PathPlotOptions closurePlotOptions(const cli::ClosureResult& result, const QString& title, int size_px) {
  render::PathPlotOptions options;
  options.size_px = size_px;
  options.title = ClosureText::tr("%1: cycle closure %2 mm over %3 readings")
                      .arg(title, mm(result.closure_error_m))
                      .arg(result.readings)
                      .toStdString();
  options.solid_label = ClosureText::tr("forward").toStdString();
  options.dotted_label = ClosureText::tr("backward (reversed replay)").toStdString();
  return options;
}

QString closureSummary(const cli::ClosureResult& r) {
  QStringList lines;
  lines << ClosureText::tr("readings %1").arg(r.readings)
        << ClosureText::tr("cycle closure error %1 mm").arg(mm(r.closure_error_m))
        << ClosureText::tr("forward loop gap %1 mm").arg(mm(r.forward_loop_gap_m));
  if (r.forward_ate) lines << ateLine(ClosureText::tr("forward"), *r.forward_ate);
  if (r.backward_ate) lines << ateLine(ClosureText::tr("backward"), *r.backward_ate);
  if (r.odometry_ate) lines << ateLine(ClosureText::tr("odometry"), *r.odometry_ate);
  if (const std::optional<LoopClosureReport>& c = r.forward_closures) {
    QString line = ClosureText::tr("loop closures (forward run): %1 accepted, %2 consistent with the optimised graph")
                       .arg(c->accepted)
                       .arg(c->consistent);
    if (c->truth_checked > 0) {
      line += ClosureText::tr(", %1 of %2 correct against ground truth (within 0.10 m, 2°)")
                  .arg(c->truth_correct)
                  .arg(c->truth_checked);
    }
    lines << line;
  }
  for (const cli::TagError& t : r.tag_errors) {
    lines << ClosureText::tr("tag %1 (%2) error %3 mm reads %4")
                 .arg(QString::fromStdString(t.tag_id), QString::fromStdString(t.label))
                 .arg(1000.0 * t.error_m, 0, 'f', 1)
                 .arg(t.reads);
  }
  return lines.join(u'\n');
}

}  // namespace slamr
