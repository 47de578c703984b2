#include "app/workstation/synthetic_log_test_util.h"

#include <QFile>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slamr {

QByteArray outAndBackLog(int scans) {
  QByteArray log = "# a synthetic out-and-back CARMEN log\n";
  for (int k = 0; k < scans; ++k) {
    const int half = scans / 2;
    const double x = 0.6 * (k <= half ? k : scans - 1 - k) / half, t = 100.0 + 0.1 * k;
    QByteArray line = "FLASER 181";
    for (int i = 0; i <= 180; ++i) {
      const double b = -std::numbers::pi / 2 + i * std::numbers::pi / 180;
      const double dx = std::cos(b), dy = std::sin(b);
      double r = 1e9;
      if (dx > 1e-9) r = std::min(r, (2.0 - x) / dx);
      if (dx < -1e-9) r = std::min(r, (-2.0 - x) / dx);
      if (dy > 1e-9) r = std::min(r, 2.0 / dy);
      if (dy < -1e-9) r = std::min(r, -2.0 / dy);
      line += ' ' + QByteArray::number(r, 'f', 3);
    }
    const QByteArray pose = QByteArray::number(x, 'f', 3) + " 0 0";
    line += ' ' + pose + ' ' + pose + ' ' + QByteArray::number(t, 'f', 3) + " synth " + QByteArray::number(t, 'f', 3);
    log += line + '\n';
  }
  return log;
}

QString writeOutAndBackLog(const QTemporaryDir& dir, int scans) {
  QFile file(dir.filePath("out_and_back.clf"));
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(outAndBackLog(scans));
  return file.fileName();
}

}  // namespace slamr
