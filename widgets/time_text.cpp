#include "widgets/time_text.h"

#include <QCoreApplication>
#include <QDateTime>

#include <cmath>

namespace slamr {
namespace {

QDateTime epochDateTime(double time_s, const QTimeZone& zone) {
  return QDateTime::fromMSecsSinceEpoch(std::llround(time_s * 1000.0), zone);
}

}  // namespace

QString timeStampText(double time_s, const QTimeZone& zone) {
  if (time_s >= kEpochTimeThreshold_s) return epochDateTime(time_s, zone).toString(QStringLiteral("HH:mm:ss"));
  return QCoreApplication::translate("slamr::TimeText", "%1 s").arg(time_s, 0, 'f', 1);
}

QString timeStampDetail(double time_s, const QTimeZone& zone) {
  if (time_s < kEpochTimeThreshold_s) return {};
  return epochDateTime(time_s, zone).toString(QStringLiteral("yyyy-MM-dd HH:mm:ss.zzz t"));
}

QString durationText(double duration_s) {
  const long long total = duration_s > 0.0 ? static_cast<long long>(std::floor(duration_s)) : 0;
  const long long hours = total / 3600, minutes = (total / 60) % 60, seconds = total % 60;
  if (hours > 0) {
    return QStringLiteral("%1:%2:%3").arg(hours).arg(minutes, 2, 10, QChar(u'0')).arg(seconds, 2, 10, QChar(u'0'));
  }
  return QStringLiteral("%1:%2").arg(minutes).arg(seconds, 2, 10, QChar(u'0'));
}

}  // namespace slamr
