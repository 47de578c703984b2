#pragma once
// The one place QSettings meets SlamOptions. Keys live under "slam/"; a missing, unreadable or
// out-of-range value keeps the struct's default. The group carries a version for future migrations.
// The field table (key, type, valid range, section) is public so the preferences dialog is
// generated from it rather than repeating the options.
#include <QSettings>
#include <QStringList>

#include <span>
#include <variant>

#include "core/types/slam_option_member.h"

namespace slamr {

inline constexpr int kSlamSettingsVersion = 1;

// One tunable of SlamOptions (the seed apart: it is any 64-bit number).
struct SlamOptionField {
  const char* key;  // "slam/" + the leaf's name, whose suffix is the unit (_m, _rad)
  std::variant<SlamOptionMember<double>, SlamOptionMember<int>, SlamOptionMember<bool>> member;
  double min = 0.0;  // valid range, inclusive (numbers only)
  double max = 0.0;
  const char* section = "";  // as slam_options.h groups them; translate in context "slamr::SlamOptionField"
};
inline constexpr auto kSlamSeedKey = "slam/seed";

// Every field but the seed, in slam_options.h order.
std::span<const SlamOptionField> slamOptionFields();
// "search_sigma_xy_m" → "m"; "" when the name carries no unit.
QString slamOptionUnit(const SlamOptionField& field);

// Reads the options; every key that is present but not a number or out of its range is named in
// `problems` (if given).
SlamOptions slamOptionsFromSettings(const QSettings& settings, QStringList* problems = nullptr);
void writeSlamOptions(QSettings& settings, const SlamOptions& options);
// What is wrong with a set of options, one line per problem naming the key: ranges, and the few
// fields that must agree with each other. Empty when they can be used.
QStringList slamOptionProblems(const SlamOptions& options);

}  // namespace slamr
