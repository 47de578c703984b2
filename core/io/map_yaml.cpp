#include "core/io/map_yaml.h"

#include "core/io/text_parse.h"

namespace slamr {
namespace {

// What the reader trims from a value; the writer quotes a name that starts or ends with it. One pair of
// predicates for both, so they cannot disagree again (a trailing '\r' did: fuzz finding F10).
bool trimmedAtFront(char c) { return c == ' ' || c == '\t'; }
bool trimmedAtBack(char c) { return c == ' ' || c == '\t' || c == '\r'; }  // '\r': CRLF files

std::string_view trim(std::string_view s) {
  while (!s.empty() && trimmedAtFront(s.front())) s.remove_prefix(1);
  while (!s.empty() && trimmedAtBack(s.back())) s.remove_suffix(1);
  return s;
}

// YAML single quotes escape a quote by doubling it; double quotes are taken as they are (map_server's
// own files never escape anything in them).
std::string unquote(std::string_view s) {
  if (s.size() < 2 || (s.front() != '"' && s.front() != '\'') || s.back() != s.front()) return std::string(s);
  const std::string_view inner = s.substr(1, s.size() - 2);
  if (s.front() == '"') return std::string(inner);
  std::string out;
  for (std::size_t i = 0; i < inner.size(); ++i) {
    out += inner[i];
    if (inner[i] == '\'' && i + 1 < inner.size() && inner[i + 1] == '\'') ++i;
  }
  return out;
}

// A name that a bare value would lose (surrounding blanks are trimmed, a leading quote is taken as
// quoting) is written in single quotes, so what was read comes back the same (docs/hardening.md F6).
std::string quotedImage(const std::string& name) {
  const bool needs_quotes = name.empty() || trimmedAtFront(name.front()) || trimmedAtBack(name.back()) ||
                            name.front() == '"' || name.front() == '\'';
  if (!needs_quotes) return name;
  std::string out = "'";
  for (const char c : name) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Below a micrometre per cell no map is real, and the writer's 6 decimals would print it as 0.
constexpr double kMinResolutionM = 1e-6;

// "[x, y, yaw]"
bool parseOrigin(std::string_view value, MapYaml& yaml) {
  if (value.size() < 2 || value.front() != '[' || value.back() != ']') return false;
  std::string inner(value.substr(1, value.size() - 2));
  for (char& c : inner)
    if (c == ',') c = ' ';
  const auto fields = splitFields(inner);
  if (fields.size() != 3) return false;
  const auto x = parseFiniteDouble(fields[0]), y = parseFiniteDouble(fields[1]), yaw = parseFiniteDouble(fields[2]);
  if (!x || !y || !yaw) return false;
  yaml.origin_x_m = *x;
  yaml.origin_y_m = *y;
  yaml.origin_yaw_rad = *yaw;
  return true;
}

}  // namespace

std::string formatMapYaml(const MapYaml& yaml) {
  return "# slamr map v" + std::to_string(kMapYamlVersion) + " (ROS map_server format)\n" +
         "image: " + quotedImage(yaml.image) + "\n" +
         "resolution: " + formatFixed(yaml.resolution_m, 6) + "\n" +
         "origin: [" + formatFixed(yaml.origin_x_m, 6) + ", " + formatFixed(yaml.origin_y_m, 6) + ", " +
         formatFixed(yaml.origin_yaw_rad, 6) + "]\n" +
         "negate: " + std::to_string(yaml.negate) + "\n" +
         "occupied_thresh: " + formatFixed(yaml.occupied_thresh, 3) + "\n" +
         "free_thresh: " + formatFixed(yaml.free_thresh, 3) + "\n";
}

Result<MapYaml> parseMapYaml(std::string_view text, const std::string& source) {
  MapYaml yaml;
  bool have_image = false, have_resolution = false, have_origin = false;
  std::size_t number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++number;
    line = trim(line);
    if (line.starts_with("# slamr map v")) {
      const std::string_view rest = line.substr(13);
      if (const auto v = parseInteger(rest.substr(0, rest.find(' ')))) yaml.slamr_version = static_cast<int>(*v);
      if (yaml.slamr_version > kMapYamlVersion)
        return makeError(placeOf(source, number) + ": map YAML format v" + std::to_string(yaml.slamr_version) +
                         " is newer than this program reads (v" + std::to_string(kMapYamlVersion) + ")");
      continue;
    }
    if (line.empty() || line.front() == '#') continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return makeError(placeOf(source, number) + ": expected 'key: value'");
    const std::string_view key = trim(line.substr(0, colon));
    const std::string value = unquote(trim(line.substr(colon + 1)));
    const auto bad = [&] { return makeError(placeOf(source, number) + ": bad value for " + std::string(key)); };
    if (key == "image") {
      if (value.empty()) return bad();
      yaml.image = value;
      have_image = true;
    } else if (key == "resolution") {
      const auto r = parseFiniteDouble(value);
      if (!r || *r < kMinResolutionM) return bad();
      yaml.resolution_m = *r;
      have_resolution = true;
    } else if (key == "origin") {
      if (!parseOrigin(value, yaml)) return bad();
      have_origin = true;
    } else if (key == "negate") {
      const auto n = parseInteger(value);
      if (!n || (*n != 0 && *n != 1)) return bad();
      yaml.negate = static_cast<int>(*n);
    } else if (key == "occupied_thresh" || key == "free_thresh") {
      const auto t = parseFiniteDouble(value);
      if (!t || *t < 0.0 || *t > 1.0) return bad();
      (key == "occupied_thresh" ? yaml.occupied_thresh : yaml.free_thresh) = *t;
    }  // other keys (mode, ...) are map_server options we do not need
  }
  if (!have_image || !have_resolution || !have_origin)
    return makeError(source + ": map YAML needs image, resolution and origin");
  return yaml;
}

}  // namespace slamr
