#pragma once
// Everything Edit ▸ Preferences edits, and where it lives in QSettings: the SLAM options (through
// the settings adapter), each device's default port and baud rate, the language and the default
// replay speed. Loading never fails: a bad stored value keeps its default and is named.
#include <QList>
#include <QSettings>
#include <QString>
#include <QStringList>

#include <span>
#include <vector>

#include "core/types/slam_options.h"

namespace slamr {

inline constexpr auto kReplaySpeedKey = "replay/speed";  // 0 = as fast as possible

// A device the preferences offer defaults for; its settings live under "devices/<key>/".
struct DeviceChoice {
  QString key;   // "laser", "rfid", "base"
  QString name;  // shown
  QList<int> baud_rates;
  int default_baud_rate = 0;
};

struct DeviceDefaults {
  QString port;  // empty: none (pick one in the device panel)
  int baud_rate = 0;
  bool operator==(const DeviceDefaults&) const = default;
};

struct Preferences {
  SlamOptions slam;
  QString language;  // "" = the system's, "en", "es"
  double replay_speed = 0.0;
  std::vector<DeviceDefaults> devices;  // one per DeviceChoice, in the same order
};

// The replay speeds offered everywhere (0 = as fast as possible).
inline constexpr double kReplaySpeeds[] = {0.0, 1.0, 2.0, 5.0, 20.0};

Preferences loadPreferences(const QSettings& settings, std::span<const DeviceChoice> devices,
                            QStringList* problems = nullptr);
void savePreferences(QSettings& settings, std::span<const DeviceChoice> devices, const Preferences& preferences);

}  // namespace slamr
