#include "core/io/session/slam_options_text.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <variant>

#include "core/types/slam_option_leaves.h"
#include "core/types/slam_option_member.h"

namespace slamr {
namespace {

using Member = std::variant<SlamOptionMember<double>, SlamOptionMember<int>, SlamOptionMember<bool>,
                            SlamOptionMember<std::uint64_t>>;

struct Field {
  std::string_view key;
  Member member;
};

// One line per leaf: the name is written once, so a key can never drift from the member it names. The keys are
// the leaf names alone (not the nesting path), as they were when SlamOptions was one flat struct: old text reads.
#define SLAMR_FIELD(group, name) \
  Field { #name, SLAMR_SLAM_OPTION(group.name) }
constexpr auto kFields = std::to_array<Field>({
    SLAMR_FIELD(front_end.map, resolution_m),
    SLAMR_FIELD(front_end.map, initial_size_m),
    SLAMR_FIELD(front_end.map, hole_width_m),
    SLAMR_FIELD(front_end.map, hit_quality),
    SLAMR_FIELD(front_end.map, no_return_quality),
    SLAMR_FIELD(front_end.map, no_return_clip_m),
    SLAMR_FIELD(front_end.map, max_range_m),
    SLAMR_FIELD(front_end.map, short_range_resolution_m),
    SLAMR_FIELD(front_end.map, short_range_hole_width_m),
    SLAMR_FIELD(front_end.map, coarse_match_resolution_m),
    SLAMR_FIELD(front_end, min_travel_m),
    SLAMR_FIELD(front_end, min_rotation_rad),
    SLAMR_FIELD(front_end.matcher, search_sigma_xy_m),
    SLAMR_FIELD(front_end.matcher, search_sigma_heading_rad),
    SLAMR_FIELD(front_end.matcher, search_max_failures),
    SLAMR_FIELD(front_end.matcher, search_halve_after),
    SLAMR_FIELD(front_end.matcher, search_max_halvings),
    SLAMR_FIELD(front_end.matcher, refine_iterations),
    SLAMR_FIELD(front_end.matcher, refine_first),
    SLAMR_FIELD(front_end.matcher, match_point_spacing_m),
    SLAMR_FIELD(front_end.matcher, search_from_last_motion),
    SLAMR_FIELD(front_end, max_match_correction_m),
    SLAMR_FIELD(front_end, max_match_correction_rad),
    SLAMR_FIELD(front_end, max_match_distance),
    SLAMR_FIELD(front_end, match_weak_ratio),
    SLAMR_FIELD(front_end, match_weak_max_range_m),
    SLAMR_FIELD(front_end, long_range_match_weak_ratio),
    SLAMR_FIELD(front_end, min_match_points),
    SLAMR_FIELD(front_end, max_odometry_jump_m),
    SLAMR_FIELD(front_end.matcher, seed),
    SLAMR_FIELD(back_end, use_loop_closure),
    SLAMR_FIELD(back_end, keyframe_travel_m),
    SLAMR_FIELD(back_end, keyframe_rotation_rad),
    SLAMR_FIELD(back_end, sequential_sigma_xy_m),
    SLAMR_FIELD(back_end, sequential_sigma_heading_rad),
    SLAMR_FIELD(back_end.loop_search, loop_search_every),
    SLAMR_FIELD(back_end.loop_search, loop_search_radius_m),
    SLAMR_FIELD(back_end.loop_search, loop_min_travel_gap_m),
    SLAMR_FIELD(back_end.loop_search, loop_window_xy_m),
    SLAMR_FIELD(back_end.loop_search, loop_window_heading_rad),
    SLAMR_FIELD(back_end.loop_search, loop_recent_window_xy_m),
    SLAMR_FIELD(back_end.loop_search, loop_recent_window_heading_rad),
    SLAMR_FIELD(back_end.loop_search, loop_recent_keyframes),
    SLAMR_FIELD(back_end.loop_search, loop_max_range_m),
    SLAMR_FIELD(back_end.loop_search, loop_min_score),
    SLAMR_FIELD(back_end.loop_search, loop_rival_ratio),
    SLAMR_FIELD(back_end.loop_search, loop_sigma_xy_m),
    SLAMR_FIELD(back_end.loop_search, loop_sigma_heading_rad),
    SLAMR_FIELD(back_end, robust_kernel_width),
    SLAMR_FIELD(back_end, robust_sequential_edges),
    SLAMR_FIELD(back_end, optimize_iterations),
    SLAMR_FIELD(back_end, optimize_min_correction_m),
    SLAMR_FIELD(back_end, optimize_min_correction_rad),
    SLAMR_FIELD(back_end, optimize_max_pending),
    SLAMR_FIELD(back_end, rebuild_min_shift_m),
    SLAMR_FIELD(back_end, loop_search_lag_keyframes),
    SLAMR_FIELD(back_end, odometry_smoothing_weight),
    SLAMR_FIELD(back_end, odometry_smoothing_width_m),
    SLAMR_FIELD(back_end.pruning, prune_history),
    SLAMR_FIELD(back_end.pruning, prune_radius_m),
    SLAMR_FIELD(back_end.pruning, prune_heading_rad),
    SLAMR_FIELD(back_end.pruning, prune_max_covering),
    SLAMR_FIELD(back_end.pruning, prune_min_travel_gap_m),
    SLAMR_FIELD(tags, use_tags),
    SLAMR_FIELD(tags, rfid_read_range_m),
    SLAMR_FIELD(tags, rfid_mean_read_range_m),
    SLAMR_FIELD(tags, rfid_mount_x_m),
    SLAMR_FIELD(tags, rfid_mount_y_m),
    SLAMR_FIELD(tags, rfid_mount_heading_rad),
    SLAMR_FIELD(tags, rfid_read_sigma_m),
    SLAMR_FIELD(tags, rfid_max_object_radius_m),
});
#undef SLAMR_FIELD
// A session must rebuild with exactly the options it was mapped with: every leaf is written.
static_assert(kFields.size() == slamOptionLeafCount(), "SlamOptions changed: add the new field to kFields");

template <typename T>
std::string toText(T value) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return std::string(buf.data(), res.ptr);
}

std::string toText(bool value) { return value ? "true" : "false"; }

template <typename T>
std::optional<T> fromText(std::string_view text) {
  T value{};
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  if (res.ec != std::errc{} || res.ptr != text.data() + text.size()) return std::nullopt;
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) return std::nullopt;
  }
  return value;
}

template <>
std::optional<bool> fromText<bool>(std::string_view text) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  return std::nullopt;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

KeyValues slamOptionsToKeyValues(const SlamOptions& options) {
  KeyValues out;
  out.reserve(kFields.size());
  for (const Field& f : kFields) {
    std::visit([&](auto member) { out.emplace_back(std::string(f.key), toText(member(options))); }, f.member);
  }
  return out;
}

Result<void> setSlamOption(SlamOptions& options, std::string_view key, std::string_view value) {
  for (const Field& f : kFields) {
    if (f.key != key) continue;
    return std::visit(
        [&](auto member) -> Result<void> {
          using T = typename decltype(member)::Value;
          const auto parsed = fromText<T>(value);
          if (!parsed) return makeError("option '" + std::string(key) + "': bad value '" + std::string(value) + "'");
          member(options) = *parsed;
          return {};
        },
        f.member);
  }
  return makeError("unknown option '" + std::string(key) + "'");
}

SlamOptions slamOptionsFromKeyValues(const KeyValues& pairs, const std::string& source, const LogSink& log,
                                     std::size_t* skipped) {
  SlamOptions options;
  std::size_t bad = 0;
  for (const auto& [key, value] : pairs) {
    if (auto ok = setSlamOption(options, key, value); !ok) {
      ++bad;
      logTo(log, LogLevel::Warning, source + ": " + ok.error().message + " skipped");
    }
  }
  if (skipped) *skipped = bad;
  return options;
}

std::string formatSlamOptionsText(const SlamOptions& options) {
  std::string out = "# slamr options v1\n";
  for (const auto& [key, value] : slamOptionsToKeyValues(options)) out += key + "=" + value + "\n";
  return out;
}

SlamOptions parseSlamOptionsText(std::string_view text, const std::string& source, const LogSink& log,
                                 std::size_t* skipped) {
  KeyValues pairs;
  std::size_t bad = 0;
  std::size_t line_number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = trim(text.substr(0, end));
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++line_number;
    if (line.empty() || line.front() == '#') continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      ++bad;
      logTo(log, LogLevel::Warning, source + ":" + std::to_string(line_number) + ": no '=' in line, skipped");
      continue;
    }
    pairs.emplace_back(std::string(trim(line.substr(0, eq))), std::string(trim(line.substr(eq + 1))));
  }
  std::size_t bad_pairs = 0;
  SlamOptions options = slamOptionsFromKeyValues(pairs, source, log, &bad_pairs);
  if (skipped) *skipped = bad + bad_pairs;
  return options;
}

}  // namespace slamr
