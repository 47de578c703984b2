#pragma once
// The one place QSettings meets SlamOptions. Keys are "slam/" + the option table's keys
// (core/types/slam_option_table.h), which also gives each value's kind and range: a missing value keeps the
// struct's default, and an unreadable or out-of-range one keeps it too and is named, never clamped. The group
// carries a version for future migrations.
#include <QSettings>
#include <QStringList>

#include "core/types/slam_option_table.h"

namespace slamr {

inline constexpr int kSlamSettingsVersion = 1;

// "slam/resolution_m".
QString slamSettingsKey(const SlamOptionRow& row);

// Reads the options; every key that is present but not readable as its option or out of its range is named in
// `problems` (if given), with the default kept.
SlamOptions slamOptionsFromSettings(const QSettings& settings, QStringList* problems = nullptr);
void writeSlamOptions(QSettings& settings, const SlamOptions& options);
// What is wrong with a set of options, one line per problem naming the key: the table's ranges, and the pairs
// that must agree with each other. Empty when they can be used.
QStringList slamOptionProblems(const SlamOptions& options);

}  // namespace slamr
