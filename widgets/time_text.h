#pragma once
// How times read on screen. A measurement's time is either log/simulator time (seconds since the
// run began: "12.3 s") or an epoch time from a real robot's clock (CARMEN ipc timestamps), shown as
// the wall-clock time it was. The raw seconds stay in the models for sorting and CSV.
#include <QString>
#include <QTimeZone>

namespace slamr {

// Times at or past this are epoch seconds (1973-03-03); no run lasts three years.
inline constexpr double kEpochTimeThreshold_s = 1.0e8;

// "12.3 s" for a run time; "14:05:09" for an epoch time (in `zone`, the system's by default).
QString timeStampText(double time_s, const QTimeZone& zone = QTimeZone::systemTimeZone());
// The date and time in full for an epoch time (a tooltip); empty for a run time.
QString timeStampDetail(double time_s, const QTimeZone& zone = QTimeZone::systemTimeZone());
// A duration as "m:ss" or "h:mm:ss" ("1:05", "2:03:07"); negative durations read as 0:00.
QString durationText(double duration_s);

}  // namespace slamr
