#include "core/runtime/settings_adapter.h"

#include <array>
#include <cmath>

#include "core/types/slam_option_leaves.h"

namespace slamr {
namespace {

// Ranges are what the estimator can run with, wide enough for any robot we know; 3.1416 rad is π.
constexpr std::array kFields{
    SlamOptionField{"slam/resolution_m", SLAMR_SLAM_OPTION(front_end.map.resolution_m), 0.005, 1.0,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/initial_size_m", SLAMR_SLAM_OPTION(front_end.map.initial_size_m), 1, 2000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/hole_width_m", SLAMR_SLAM_OPTION(front_end.map.hole_width_m), 0.01, 5,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/short_range_resolution_m", SLAMR_SLAM_OPTION(front_end.map.short_range_resolution_m), 0, 1.0,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/short_range_hole_width_m", SLAMR_SLAM_OPTION(front_end.map.short_range_hole_width_m), 0, 5,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/coarse_match_resolution_m", SLAMR_SLAM_OPTION(front_end.map.coarse_match_resolution_m), 0,
                    1.0, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/hit_quality", SLAMR_SLAM_OPTION(front_end.map.hit_quality), 1, 256,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/no_return_quality", SLAMR_SLAM_OPTION(front_end.map.no_return_quality), 0, 256,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/no_return_clip_m", SLAMR_SLAM_OPTION(front_end.map.no_return_clip_m), 0, 100,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/max_range_m", SLAMR_SLAM_OPTION(front_end.map.max_range_m), 0.5, 200,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Map")},
    SlamOptionField{"slam/min_travel_m", SLAMR_SLAM_OPTION(front_end.min_travel_m), 0, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Scan integration")},
    SlamOptionField{"slam/min_rotation_rad", SLAMR_SLAM_OPTION(front_end.min_rotation_rad), 0, 3.1416,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Scan integration")},
    SlamOptionField{"slam/search_sigma_xy_m", SLAMR_SLAM_OPTION(front_end.matcher.search_sigma_xy_m), 0.001, 2,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/search_sigma_heading_rad", SLAMR_SLAM_OPTION(front_end.matcher.search_sigma_heading_rad),
                    0.001, 3.1416, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/search_max_failures", SLAMR_SLAM_OPTION(front_end.matcher.search_max_failures), 0, 100000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/search_halve_after", SLAMR_SLAM_OPTION(front_end.matcher.search_halve_after), 1, 10000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/search_max_halvings", SLAMR_SLAM_OPTION(front_end.matcher.search_max_halvings), 0, 30,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/refine_iterations", SLAMR_SLAM_OPTION(front_end.matcher.refine_iterations), 0, 100,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/refine_first", SLAMR_SLAM_OPTION(front_end.matcher.refine_first), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/match_point_spacing_m", SLAMR_SLAM_OPTION(front_end.matcher.match_point_spacing_m), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/search_from_last_motion", SLAMR_SLAM_OPTION(front_end.matcher.search_from_last_motion), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/max_match_correction_m", SLAMR_SLAM_OPTION(front_end.max_match_correction_m), 0.01, 20,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/max_match_correction_rad", SLAMR_SLAM_OPTION(front_end.max_match_correction_rad), 0.01,
                    3.1416, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/max_match_distance", SLAMR_SLAM_OPTION(front_end.max_match_distance), 0, 65535,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/min_match_points", SLAMR_SLAM_OPTION(front_end.min_match_points), 0, 100000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/match_weak_ratio", SLAMR_SLAM_OPTION(front_end.match_weak_ratio), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/match_weak_max_range_m", SLAMR_SLAM_OPTION(front_end.match_weak_max_range_m), 0, 200,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/long_range_match_weak_ratio", SLAMR_SLAM_OPTION(front_end.long_range_match_weak_ratio), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/max_odometry_jump_m", SLAMR_SLAM_OPTION(front_end.max_odometry_jump_m), 0.1, 1000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Pose search")},
    SlamOptionField{"slam/use_loop_closure", SLAMR_SLAM_OPTION(back_end.use_loop_closure), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/keyframe_travel_m", SLAMR_SLAM_OPTION(back_end.keyframe_travel_m), 0.01, 20,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/keyframe_rotation_rad", SLAMR_SLAM_OPTION(back_end.keyframe_rotation_rad), 0.01, 3.1416,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/sequential_sigma_xy_m", SLAMR_SLAM_OPTION(back_end.sequential_sigma_xy_m), 0.0001, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/sequential_sigma_heading_rad", SLAMR_SLAM_OPTION(back_end.sequential_sigma_heading_rad),
                    0.0001, 3.1416, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_search_every", SLAMR_SLAM_OPTION(back_end.loop_search.loop_search_every), 1, 1000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/odometry_smoothing_weight", SLAMR_SLAM_OPTION(back_end.odometry_smoothing_weight), 0, 1000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/odometry_smoothing_width_m", SLAMR_SLAM_OPTION(back_end.odometry_smoothing_width_m), 0, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_search_radius_m", SLAMR_SLAM_OPTION(back_end.loop_search.loop_search_radius_m), 0.1, 100,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_min_travel_gap_m", SLAMR_SLAM_OPTION(back_end.loop_search.loop_min_travel_gap_m), 0,
                    10000, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_window_xy_m", SLAMR_SLAM_OPTION(back_end.loop_search.loop_window_xy_m), 0.01, 20,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_window_heading_rad", SLAMR_SLAM_OPTION(back_end.loop_search.loop_window_heading_rad),
                    0.01, 3.1416, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_recent_window_xy_m", SLAMR_SLAM_OPTION(back_end.loop_search.loop_recent_window_xy_m),
                    0.01, 20, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_recent_window_heading_rad",
                    SLAMR_SLAM_OPTION(back_end.loop_search.loop_recent_window_heading_rad), 0.01, 3.1416,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_recent_keyframes", SLAMR_SLAM_OPTION(back_end.loop_search.loop_recent_keyframes), 0,
                    100000, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_max_range_m", SLAMR_SLAM_OPTION(back_end.loop_search.loop_max_range_m), 0.5, 200,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_min_score", SLAMR_SLAM_OPTION(back_end.loop_search.loop_min_score), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_rival_ratio", SLAMR_SLAM_OPTION(back_end.loop_search.loop_rival_ratio), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_sigma_xy_m", SLAMR_SLAM_OPTION(back_end.loop_search.loop_sigma_xy_m), 0.0001, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_sigma_heading_rad", SLAMR_SLAM_OPTION(back_end.loop_search.loop_sigma_heading_rad),
                    0.0001, 3.1416, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/robust_kernel_width", SLAMR_SLAM_OPTION(back_end.robust_kernel_width), 0.1, 100,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/robust_sequential_edges", SLAMR_SLAM_OPTION(back_end.robust_sequential_edges), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/optimize_iterations", SLAMR_SLAM_OPTION(back_end.optimize_iterations), 0, 1000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/optimize_min_correction_m", SLAMR_SLAM_OPTION(back_end.optimize_min_correction_m), 0, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/optimize_min_correction_rad", SLAMR_SLAM_OPTION(back_end.optimize_min_correction_rad), 0,
                    3.1416, QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/optimize_max_pending", SLAMR_SLAM_OPTION(back_end.optimize_max_pending), 1, 10000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/rebuild_min_shift_m", SLAMR_SLAM_OPTION(back_end.rebuild_min_shift_m), 0, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/loop_search_lag_keyframes", SLAMR_SLAM_OPTION(back_end.loop_search_lag_keyframes), 0, 1000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/prune_history", SLAMR_SLAM_OPTION(back_end.pruning.prune_history), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/prune_radius_m", SLAMR_SLAM_OPTION(back_end.pruning.prune_radius_m), 0.01, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/prune_heading_rad", SLAMR_SLAM_OPTION(back_end.pruning.prune_heading_rad), 0.01, 3.1416,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/prune_max_covering", SLAMR_SLAM_OPTION(back_end.pruning.prune_max_covering), 1, 1000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/prune_min_travel_gap_m", SLAMR_SLAM_OPTION(back_end.pruning.prune_min_travel_gap_m), 0, 10000,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Loop closure")},
    SlamOptionField{"slam/use_tags", SLAMR_SLAM_OPTION(tags.use_tags), 0, 1,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Landmarks (RFID)")},
    SlamOptionField{"slam/rfid_read_range_m", SLAMR_SLAM_OPTION(tags.rfid_read_range_m), 0.01, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Landmarks (RFID)")},
    SlamOptionField{"slam/rfid_mean_read_range_m", SLAMR_SLAM_OPTION(tags.rfid_mean_read_range_m), 0, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Landmarks (RFID)")},
    SlamOptionField{"slam/rfid_mount_x_m", SLAMR_SLAM_OPTION(tags.rfid_mount_x_m), -5, 5,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Landmarks (RFID)")},
    SlamOptionField{"slam/rfid_mount_y_m", SLAMR_SLAM_OPTION(tags.rfid_mount_y_m), -5, 5,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Landmarks (RFID)")},
    SlamOptionField{"slam/rfid_mount_heading_rad", SLAMR_SLAM_OPTION(tags.rfid_mount_heading_rad), -3.1416, 3.1416,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Landmarks (RFID)")},
    SlamOptionField{"slam/rfid_read_sigma_m", SLAMR_SLAM_OPTION(tags.rfid_read_sigma_m), 0.0001, 5,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Landmarks (RFID)")},
    SlamOptionField{"slam/rfid_max_object_radius_m", SLAMR_SLAM_OPTION(tags.rfid_max_object_radius_m), 0.01, 10,
                    QT_TRANSLATE_NOOP("slamr::SlamOptionField", "Landmarks (RFID)")},
};

// Every option is in the table above, plus the seed. A new field stops the build here until it is added.
static_assert(slamOptionLeafCount() == kFields.size() + 1,
              "SlamOptions changed: add the new field to the table in settings_adapter.cpp");

void note(QStringList* problems, const QString& problem) {
  if (problems) problems->append(problem);
}

QString rangeProblem(const SlamOptionField& field, double value) {
  if (value >= field.min && value <= field.max) return {};
  return QStringLiteral("%1: %2 is outside [%3, %4]")
      .arg(QLatin1String(field.key))
      .arg(value)
      .arg(field.min)
      .arg(field.max);
}

// Reads one field into `options`; a problem (and the default kept) when it is not a usable value.
void readField(const QSettings& settings, const SlamOptionField& field, SlamOptions& options, QStringList* problems) {
  const QVariant value = settings.value(QLatin1String(field.key));
  if (!value.isValid()) return;
  if (const auto* flag = std::get_if<SlamOptionMember<bool>>(&field.member)) {
    (*flag)(options) = value.toBool();
    return;
  }
  bool ok = false;
  const double parsed = value.toDouble(&ok);
  const auto* integer = std::get_if<SlamOptionMember<int>>(&field.member);
  if (!ok || (integer && parsed != std::floor(parsed))) {
    note(problems, QStringLiteral("%1: not a number (\"%2\")").arg(QLatin1String(field.key), value.toString()));
    return;
  }
  if (const QString problem = rangeProblem(field, parsed); !problem.isEmpty()) {
    note(problems, problem);
    return;
  }
  if (integer) (*integer)(options) = static_cast<int>(parsed);
  else std::get<SlamOptionMember<double>>(field.member)(options) = parsed;
}

}  // namespace

std::span<const SlamOptionField> slamOptionFields() { return kFields; }

QString slamOptionUnit(const SlamOptionField& field) {
  const QString key = QLatin1String(field.key);
  for (const char* unit : {"_m", "_rad", "_s"}) {
    if (key.endsWith(QLatin1String(unit))) return QLatin1String(unit + 1);
  }
  return {};
}

SlamOptions slamOptionsFromSettings(const QSettings& settings, QStringList* problems) {
  SlamOptions options;
  for (const SlamOptionField& field : kFields) readField(settings, field, options, problems);
  if (const QVariant seed = settings.value(QLatin1String(kSlamSeedKey)); seed.isValid()) {
    bool ok = false;
    const qulonglong parsed = seed.toULongLong(&ok);
    if (ok) options.front_end.matcher.seed = parsed;
    else note(problems, QStringLiteral("%1: not a number (\"%2\")").arg(QLatin1String(kSlamSeedKey), seed.toString()));
  }
  return options;
}

void writeSlamOptions(QSettings& settings, const SlamOptions& options) {
  settings.setValue(QStringLiteral("slam/version"), kSlamSettingsVersion);
  for (const SlamOptionField& field : kFields) {
    std::visit([&](auto member) { settings.setValue(QLatin1String(field.key), member(options)); }, field.member);
  }
  settings.setValue(QLatin1String(kSlamSeedKey), static_cast<qulonglong>(options.front_end.matcher.seed));
}

QStringList slamOptionProblems(const SlamOptions& options) {
  QStringList problems;
  for (const SlamOptionField& field : kFields) {
    if (std::holds_alternative<SlamOptionMember<bool>>(field.member)) continue;
    const double value = std::visit([&](auto member) { return static_cast<double>(member(options)); }, field.member);
    if (const QString problem = rangeProblem(field, value); !problem.isEmpty()) problems.append(problem);
  }
  // Pairs that only make sense one way round: the typical first-read distance lies inside the read
  // range, and the window used while closures keep coming is the narrower one.
  if (options.tags.rfid_mean_read_range_m > options.tags.rfid_read_range_m) {
    problems.append(QStringLiteral("slam/rfid_mean_read_range_m: larger than slam/rfid_read_range_m"));
  }
  if (options.back_end.loop_search.loop_recent_window_xy_m > options.back_end.loop_search.loop_window_xy_m) {
    problems.append(QStringLiteral("slam/loop_recent_window_xy_m: larger than slam/loop_window_xy_m"));
  }
  if (options.back_end.loop_search.loop_recent_window_heading_rad >
      options.back_end.loop_search.loop_window_heading_rad) {
    problems.append(QStringLiteral("slam/loop_recent_window_heading_rad: larger than slam/loop_window_heading_rad"));
  }
  return problems;
}

}  // namespace slamr
