#pragma once
// Test fixture: a short noise-free CARMEN log of a robot in the square room [-2, 2]² (181 beams over 180°).
#include <QByteArray>
#include <QString>

class QTemporaryDir;

namespace slamr {

// One FLASER line (newline included) of the robot at (x_m, 0), heading along x, seen at time_s.
QByteArray roomFlaserLine(double x_m, double time_s);
// FLASER lines of a robot driving 0.6 m along x and back again, one scan per 0.1 s.
QByteArray outAndBackLog(int scans);
// Writes it as dir/out_and_back.clf; the path, or empty when it could not be written.
QString writeOutAndBackLog(const QTemporaryDir& dir, int scans);

}  // namespace slamr
