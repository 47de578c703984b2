#include "core/runtime/settings_adapter.h"

namespace slamr {
namespace {

// What a stored value says, as the option table reads text: an INI file holds text anyway, and a value set in
// this run (a bool, a number) reads the same way once written.
std::string settingText(const QVariant& value) {
  if (value.typeId() == QMetaType::Bool) return value.toBool() ? "true" : "false";
  return value.toString().trimmed().toStdString();
}

QString problemText(const SlamOptionRow& row, const std::string& message) {
  return slamSettingsKey(row) + QStringLiteral(": ") + QString::fromStdString(message);
}

// A leaf stored as its type (a bool as a bool, the seed as a 64-bit number), as every version has written them.
QVariant settingValue(const SlamOptions& options, const SlamOptionRow& row) {
  return std::visit(
      [&](auto leaf) {
        using T = typename decltype(leaf)::Value;
        if constexpr (std::is_same_v<T, std::uint64_t>) return QVariant(static_cast<qulonglong>(leaf(options)));
        else return QVariant(leaf(options));
      },
      row.leaf);
}

}  // namespace

QString slamSettingsKey(const SlamOptionRow& row) {
  return QStringLiteral("slam/") + QString::fromUtf8(row.key.data(), static_cast<qsizetype>(row.key.size()));
}

SlamOptions slamOptionsFromSettings(const QSettings& settings, QStringList* problems) {
  SlamOptions options;
  for (const SlamOptionRow& row : slamOptionTable()) {
    const QVariant value = settings.value(slamSettingsKey(row));
    if (!value.isValid()) continue;
    if (auto set = setSlamOptionText(options, row, settingText(value)); !set && problems)
      problems->append(problemText(row, set.error().message));
  }
  return options;
}

void writeSlamOptions(QSettings& settings, const SlamOptions& options) {
  settings.setValue(QStringLiteral("slam/version"), kSlamSettingsVersion);
  for (const SlamOptionRow& row : slamOptionTable())
    settings.setValue(slamSettingsKey(row), settingValue(options, row));
}

QStringList slamOptionProblems(const SlamOptions& options) {
  QStringList problems;
  for (const SlamOptionRow& row : slamOptionTable()) {
    if (const auto problem = slamOptionRangeProblem(options, row)) problems.append(problemText(row, *problem));
  }
  for (const SlamOptionConflict& conflict : slamOptionConflicts(options)) {
    problems.append(slamSettingsKey(*conflict.larger) + QStringLiteral(": larger than ") +
                    slamSettingsKey(*conflict.limit));
  }
  return problems;
}

}  // namespace slamr
