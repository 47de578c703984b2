#include "app/workstation/testing/synthetic_log_test_util.h"

#include <QFile>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slamr {

QByteArray roomFlaserLine(double x_m, double time_s) {
  QByteArray line = "FLASER 181";
  for (int i = 0; i <= 180; ++i) {
    const double b = -std::numbers::pi / 2 + i * std::numbers::pi / 180;
    const double dx = std::cos(b), dy = std::sin(b);
    double r = 1e9;
    if (dx > 1e-9) r = std::min(r, (2.0 - x_m) / dx);
    if (dx < -1e-9) r = std::min(r, (-2.0 - x_m) / dx);
    if (dy > 1e-9) r = std::min(r, 2.0 / dy);
    if (dy < -1e-9) r = std::min(r, -2.0 / dy);
    line += ' ' + QByteArray::number(r, 'f', 3);
  }
  const QByteArray pose = QByteArray::number(x_m, 'f', 3) + " 0 0";
  const QByteArray time = QByteArray::number(time_s, 'f', 3);
  return line + ' ' + pose + ' ' + pose + ' ' + time + " synth " + time + '\n';
}

QByteArray outAndBackLog(int scans) {
  QByteArray log = "# a synthetic out-and-back CARMEN log\n";
  const int half = scans / 2;
  for (int k = 0; k < scans; ++k) log += roomFlaserLine(0.6 * (k <= half ? k : scans - 1 - k) / half, 100.0 + 0.1 * k);
  return log;
}

QString writeOutAndBackLog(const QTemporaryDir& dir, int scans) {
  QFile file(dir.filePath("out_and_back.clf"));
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(outAndBackLog(scans));
  return file.fileName();
}

}  // namespace slamr
