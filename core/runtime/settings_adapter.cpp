#include "core/runtime/settings_adapter.h"

#include <array>

namespace slamr {
namespace {

struct DoubleField {
  const char* key;
  double SlamOptions::*member;
};
struct IntField {
  const char* key;
  int SlamOptions::*member;
};
struct BoolField {
  const char* key;
  bool SlamOptions::*member;
};

constexpr std::array kDoubleFields{
    DoubleField{"slam/resolution_m", &SlamOptions::resolution_m},
    DoubleField{"slam/initial_size_m", &SlamOptions::initial_size_m},
    DoubleField{"slam/hole_width_m", &SlamOptions::hole_width_m},
    DoubleField{"slam/no_return_clip_m", &SlamOptions::no_return_clip_m},
    DoubleField{"slam/max_range_m", &SlamOptions::max_range_m},
    DoubleField{"slam/min_travel_m", &SlamOptions::min_travel_m},
    DoubleField{"slam/min_rotation_rad", &SlamOptions::min_rotation_rad},
    DoubleField{"slam/search_sigma_xy_m", &SlamOptions::search_sigma_xy_m},
    DoubleField{"slam/search_sigma_heading_rad", &SlamOptions::search_sigma_heading_rad},
    DoubleField{"slam/match_point_spacing_m", &SlamOptions::match_point_spacing_m},
    DoubleField{"slam/max_match_correction_m", &SlamOptions::max_match_correction_m},
    DoubleField{"slam/max_match_correction_rad", &SlamOptions::max_match_correction_rad},
    DoubleField{"slam/max_match_distance", &SlamOptions::max_match_distance},
    DoubleField{"slam/match_weak_ratio", &SlamOptions::match_weak_ratio},
    DoubleField{"slam/match_weak_max_range_m", &SlamOptions::match_weak_max_range_m},
    DoubleField{"slam/max_odometry_jump_m", &SlamOptions::max_odometry_jump_m},
    DoubleField{"slam/keyframe_travel_m", &SlamOptions::keyframe_travel_m},
    DoubleField{"slam/keyframe_rotation_rad", &SlamOptions::keyframe_rotation_rad},
    DoubleField{"slam/sequential_sigma_xy_m", &SlamOptions::sequential_sigma_xy_m},
    DoubleField{"slam/sequential_sigma_heading_rad", &SlamOptions::sequential_sigma_heading_rad},
    DoubleField{"slam/loop_search_radius_m", &SlamOptions::loop_search_radius_m},
    DoubleField{"slam/loop_min_travel_gap_m", &SlamOptions::loop_min_travel_gap_m},
    DoubleField{"slam/loop_window_xy_m", &SlamOptions::loop_window_xy_m},
    DoubleField{"slam/loop_window_heading_rad", &SlamOptions::loop_window_heading_rad},
    DoubleField{"slam/loop_recent_window_xy_m", &SlamOptions::loop_recent_window_xy_m},
    DoubleField{"slam/loop_recent_window_heading_rad", &SlamOptions::loop_recent_window_heading_rad},
    DoubleField{"slam/loop_max_range_m", &SlamOptions::loop_max_range_m},
    DoubleField{"slam/loop_min_score", &SlamOptions::loop_min_score},
    DoubleField{"slam/loop_rival_ratio", &SlamOptions::loop_rival_ratio},
    DoubleField{"slam/loop_sigma_xy_m", &SlamOptions::loop_sigma_xy_m},
    DoubleField{"slam/loop_sigma_heading_rad", &SlamOptions::loop_sigma_heading_rad},
    DoubleField{"slam/robust_kernel_width", &SlamOptions::robust_kernel_width},
    DoubleField{"slam/optimize_min_correction_m", &SlamOptions::optimize_min_correction_m},
    DoubleField{"slam/optimize_min_correction_rad", &SlamOptions::optimize_min_correction_rad},
    DoubleField{"slam/rebuild_min_shift_m", &SlamOptions::rebuild_min_shift_m},
    DoubleField{"slam/rfid_read_range_m", &SlamOptions::rfid_read_range_m},
    DoubleField{"slam/rfid_mean_read_range_m", &SlamOptions::rfid_mean_read_range_m},
    DoubleField{"slam/rfid_mount_x_m", &SlamOptions::rfid_mount_x_m},
    DoubleField{"slam/rfid_mount_y_m", &SlamOptions::rfid_mount_y_m},
    DoubleField{"slam/rfid_mount_heading_rad", &SlamOptions::rfid_mount_heading_rad},
    DoubleField{"slam/rfid_read_sigma_m", &SlamOptions::rfid_read_sigma_m},
    DoubleField{"slam/rfid_max_object_radius_m", &SlamOptions::rfid_max_object_radius_m},
};
constexpr std::array kIntFields{
    IntField{"slam/hit_quality", &SlamOptions::hit_quality},
    IntField{"slam/no_return_quality", &SlamOptions::no_return_quality},
    IntField{"slam/search_max_failures", &SlamOptions::search_max_failures},
    IntField{"slam/search_halve_after", &SlamOptions::search_halve_after},
    IntField{"slam/search_max_halvings", &SlamOptions::search_max_halvings},
    IntField{"slam/refine_iterations", &SlamOptions::refine_iterations},
    IntField{"slam/min_match_points", &SlamOptions::min_match_points},
    IntField{"slam/loop_search_every", &SlamOptions::loop_search_every},
    IntField{"slam/loop_recent_keyframes", &SlamOptions::loop_recent_keyframes},
    IntField{"slam/optimize_iterations", &SlamOptions::optimize_iterations},
    IntField{"slam/optimize_max_pending", &SlamOptions::optimize_max_pending},
};
constexpr std::array kBoolFields{
    BoolField{"slam/refine_first", &SlamOptions::refine_first},
    BoolField{"slam/robust_sequential_edges", &SlamOptions::robust_sequential_edges},
    BoolField{"slam/use_loop_closure", &SlamOptions::use_loop_closure},
    BoolField{"slam/use_tags", &SlamOptions::use_tags},
};

// Counts an aggregate's fields: the most initialisers `T{...}` accepts.
struct AnyValue {
  template <typename T>
  constexpr operator T() const;  // never defined: only used in unevaluated checks
};
template <typename T, typename... Values>
constexpr std::size_t fieldCount() {
  if constexpr (requires { T{Values{}..., AnyValue{}}; }) {
    return fieldCount<T, Values..., AnyValue>();
  } else {
    return sizeof...(Values);
  }
}

// Every option is in one table above, plus the seed. A new field stops the build here until it is added.
static_assert(fieldCount<SlamOptions>() == kDoubleFields.size() + kIntFields.size() + kBoolFields.size() + 1,
              "SlamOptions changed: add the new field to a table in settings_adapter.cpp");

void noteProblem(QStringList* problems, const char* key, const QVariant& value) {
  if (problems) {
    problems->append(QStringLiteral("%1: not a number (\"%2\")").arg(QLatin1String(key), value.toString()));
  }
}

}  // namespace

SlamOptions slamOptionsFromSettings(const QSettings& settings, QStringList* problems) {
  SlamOptions options;
  for (const auto& field : kDoubleFields) {
    const QVariant value = settings.value(QLatin1String(field.key));
    if (!value.isValid()) continue;
    bool ok = false;
    const double parsed = value.toDouble(&ok);
    if (ok) options.*field.member = parsed; else noteProblem(problems, field.key, value);
  }
  for (const auto& field : kIntFields) {
    const QVariant value = settings.value(QLatin1String(field.key));
    if (!value.isValid()) continue;
    bool ok = false;
    const int parsed = value.toInt(&ok);
    if (ok) options.*field.member = parsed; else noteProblem(problems, field.key, value);
  }
  if (const QVariant seed = settings.value(QStringLiteral("slam/seed")); seed.isValid()) {
    bool ok = false;
    const qulonglong parsed = seed.toULongLong(&ok);
    if (ok) options.seed = parsed; else noteProblem(problems, "slam/seed", seed);
  }
  for (const auto& field : kBoolFields) {
    const QVariant value = settings.value(QLatin1String(field.key));
    if (value.isValid()) options.*field.member = value.toBool();
  }
  return options;
}

void writeSlamOptions(QSettings& settings, const SlamOptions& options) {
  settings.setValue(QStringLiteral("slam/version"), kSlamSettingsVersion);
  for (const auto& field : kDoubleFields) settings.setValue(QLatin1String(field.key), options.*field.member);
  for (const auto& field : kIntFields) settings.setValue(QLatin1String(field.key), options.*field.member);
  settings.setValue(QStringLiteral("slam/seed"), static_cast<qulonglong>(options.seed));
  for (const auto& field : kBoolFields) settings.setValue(QLatin1String(field.key), options.*field.member);
}

}  // namespace slamr
