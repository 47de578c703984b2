#include "app/workstation/preferences.h"

#include <algorithm>

#include "app/workstation/language.h"
#include "core/runtime/settings_adapter.h"

namespace slamr {
namespace {

QString deviceKey(const DeviceChoice& device, const char* what) {
  return QStringLiteral("devices/%1/%2").arg(device.key, QLatin1String(what));
}

void note(QStringList* problems, const QString& problem) {
  if (problems) problems->append(problem);
}

DeviceDefaults loadDevice(const QSettings& settings, const DeviceChoice& device, QStringList* problems) {
  DeviceDefaults out{settings.value(deviceKey(device, "port")).toString().trimmed(), device.default_baud_rate};
  const QVariant baud = settings.value(deviceKey(device, "baud"));
  if (!baud.isValid()) return out;
  bool ok = false;
  const int parsed = baud.toInt(&ok);
  if (ok && device.baud_rates.contains(parsed)) {
    out.baud_rate = parsed;
  } else {
    note(problems, QStringLiteral("%1: %2 is not a baud rate the %3 offers")
                       .arg(deviceKey(device, "baud"), baud.toString(), device.key));
  }
  return out;
}

}  // namespace

Preferences loadPreferences(const QSettings& settings, std::span<const DeviceChoice> devices, QStringList* problems) {
  Preferences out;
  out.slam = slamOptionsFromSettings(settings, problems);
  const QString language = settings.value(QLatin1String(kLanguageKey)).toString();
  if (language.isEmpty() || language == QLatin1String("en") || language == QLatin1String("es")) {
    out.language = language;
  } else {
    note(problems, QStringLiteral("%1: unknown language \"%2\"").arg(QLatin1String(kLanguageKey), language));
  }
  if (const QVariant speed = settings.value(QLatin1String(kReplaySpeedKey)); speed.isValid()) {
    bool ok = false;
    const double parsed = speed.toDouble(&ok);
    if (ok && std::ranges::find(kReplaySpeeds, parsed) != std::end(kReplaySpeeds)) {
      out.replay_speed = parsed;
    } else {
      note(problems, QStringLiteral("%1: \"%2\" is not an offered speed").arg(QLatin1String(kReplaySpeedKey), speed.toString()));
    }
  }
  for (const DeviceChoice& device : devices) out.devices.push_back(loadDevice(settings, device, problems));
  return out;
}

void savePreferences(QSettings& settings, std::span<const DeviceChoice> devices, const Preferences& preferences) {
  writeSlamOptions(settings, preferences.slam);
  settings.setValue(QLatin1String(kLanguageKey), preferences.language);
  settings.setValue(QLatin1String(kReplaySpeedKey), preferences.replay_speed);
  for (std::size_t i = 0; i < devices.size() && i < preferences.devices.size(); ++i) {
    settings.setValue(deviceKey(devices[i], "port"), preferences.devices[i].port);
    settings.setValue(deviceKey(devices[i], "baud"), preferences.devices[i].baud_rate);
  }
}

}  // namespace slamr
