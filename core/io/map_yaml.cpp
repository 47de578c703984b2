#include "core/io/map_yaml.h"

#include <yaml-cpp/yaml.h>

#include <exception>
#include <optional>

#include "core/io/text_parse.h"

namespace slamr {
namespace {

// A name is written bare only when YAML reads it back as the same plain string; anything else (blanks at either
// end, quotes, ': ', ' #', YAML indicators, a name that reads as null, control characters) goes in double quotes
// with escapes, so what was read comes back the same (docs/hardening.md F6, F10).
bool plainSafe(const std::string& name) {
  if (name.empty() || name == "~" || name == "null" || name == "Null" || name == "NULL") return false;
  const auto safe_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '/' || c == '-' || c == '+';
  };
  if (name.front() == '-' || name.front() == '+') return false;
  for (const char c : name)
    if (!safe_char(c)) return false;
  return true;
}

// YAML 1.1 also breaks lines at NEL, LS and PS, and a BOM is dropped: their UTF-8 forms are escaped too.
std::string_view unicodeEscape(std::string_view rest) {
  if (rest.starts_with("\xC2\x85")) return "\\u0085";  // not \N: yaml-cpp 0.7 decodes that to a lone byte 0x85
  if (rest.starts_with("\xE2\x80\xA8")) return "\\u2028";
  if (rest.starts_with("\xE2\x80\xA9")) return "\\u2029";
  if (rest.starts_with("\xEF\xBB\xBF")) return "\\uFEFF";
  return {};
}

std::string quotedImage(const std::string& name) {
  if (plainSafe(name)) return name;
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out = "\"";
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (const auto escape = unicodeEscape(std::string_view(name).substr(i)); !escape.empty()) {
      out += escape;
      i += c == 0xC2 ? 1 : 2;
    } else if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7F) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// Below a micrometre per cell no map is real, and the writer's 6 decimals would print it as 0.
constexpr double kMinResolutionM = 1e-6;

// yaml-cpp 0.7 parses nested collections by recursion, without a depth limit: a file of "[[[[…" or "- - - …" would
// overflow the stack. A map YAML nests at most one level (the origin), so anything deeper is refused before.
constexpr int kMaxNesting = 8;

// Counts what opens a collection outside quoted scalars and comments; a quote opens a scalar only where a token
// starts (so the apostrophe of a bare it's.pgm does not hide what follows).
class NestingScan {
 public:
  std::optional<std::size_t> tooDeepAt(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (m_quote != 0) {
        skipQuoted(text, i);
        continue;
      }
      const char c = text[i];
      if (c == '\n') {
        newLine();
      } else if (c == '#' && tokenStarts()) {
        while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      } else if ((c == '"' || c == '\'') && tokenStarts()) {
        m_quote = c;
      } else {
        count(c);
      }
      m_previous = c;
      if (m_depth > kMaxNesting || m_line_indicators > kMaxNesting) return m_line;
    }
    return std::nullopt;
  }

 private:
  bool tokenStarts() const {
    return m_previous == '\n' || m_previous == ' ' || m_previous == '\t' || m_previous == '[' || m_previous == '{' ||
           m_previous == ',' || m_previous == ':' || m_previous == '-' || m_previous == '?';
  }
  void newLine() {
    ++m_line;
    m_line_start = true;
    m_line_indicators = 0;
  }
  void skipQuoted(std::string_view text, std::size_t& i) {
    const char c = text[i];
    if (c == '\n') ++m_line;
    const bool doubled = c == '\'' && m_quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'';
    if ((m_quote == '"' && c == '\\') || doubled) ++i;  // an escape or '': the next one does not close
    else if (c == m_quote) m_quote = 0;
    m_previous = c;
  }
  // Block collections opened on one line ("- - x", "? ? x") nest as deep as their indicators.
  void count(char c) {
    if (c == '[' || c == '{') ++m_depth;
    if (c == ']' || c == '}') --m_depth;
    if (m_line_start && (c == '-' || c == '?' || c == ':')) ++m_line_indicators;
    else if (c != ' ' && c != '\t') m_line_start = false;
  }

  int m_depth = 0;
  int m_line_indicators = 0;
  bool m_line_start = true;
  char m_quote = 0;
  char m_previous = '\n';
  std::size_t m_line = 1;
};

// The version is a comment ("# slamr map v1"), which YAML drops: read from the text itself.
Result<int> slamrVersion(std::string_view text, const std::string& source) {
  std::size_t number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++number;
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (!line.starts_with("# slamr map v")) continue;
    const std::string_view rest = line.substr(13);
    const auto v = parseInteger(rest.substr(0, rest.find_first_of(" \r")));
    if (!v) continue;
    if (*v > kMapYamlVersion)
      return makeError(placeOf(source, number) + ": map YAML format v" + std::to_string(*v) +
                       " is newer than this program reads (v" + std::to_string(kMapYamlVersion) + ")");
    return static_cast<int>(*v);
  }
  return 0;
}

std::string placeOfNode(const std::string& source, const YAML::Node& node) {
  return placeOf(source, static_cast<std::size_t>(node.Mark().line + 1));
}

std::optional<double> finiteScalar(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  return parseFiniteDouble(node.Scalar());
}

// `origin` as a flow list ([x, y, yaw]) or a block list: three numbers.
bool readOrigin(const YAML::Node& node, MapYaml& yaml) {
  if (!node.IsSequence() || node.size() != 3) return false;
  const auto x = finiteScalar(node[0]), y = finiteScalar(node[1]), yaw = finiteScalar(node[2]);
  if (!x || !y || !yaw) return false;
  yaml.origin_x_m = *x;
  yaml.origin_y_m = *y;
  yaml.origin_yaw_rad = *yaw;
  return true;
}

// One key into `yaml`; false when its value is wrong. Keys we do not use (mode, ...) are map_server options.
bool readKey(const std::string& key, const YAML::Node& value, MapYaml& yaml) {
  if (key == "image") {
    if (!value.IsScalar() || value.Scalar().empty()) return false;
    yaml.image = value.Scalar();
  } else if (key == "resolution") {
    const auto r = finiteScalar(value);
    if (!r || *r < kMinResolutionM) return false;
    yaml.resolution_m = *r;
  } else if (key == "origin") {
    return readOrigin(value, yaml);
  } else if (key == "negate") {
    const auto n = value.IsScalar() ? parseInteger(value.Scalar()) : std::nullopt;
    if (!n || (*n != 0 && *n != 1)) return false;
    yaml.negate = static_cast<int>(*n);
  } else if (key == "occupied_thresh" || key == "free_thresh") {
    const auto t = finiteScalar(value);
    if (!t || *t < 0.0 || *t > 1.0) return false;
    (key == "occupied_thresh" ? yaml.occupied_thresh : yaml.free_thresh) = *t;
  }
  return true;
}

Result<YAML::Node> parseDocument(std::string_view text, const std::string& source) {
  if (const auto line = NestingScan().tooDeepAt(text))
    return makeError(placeOf(source, *line) + ": nested deeper than a map YAML ever is");
  try {
    YAML::Node root = YAML::Load(std::string(text));
    if (!root.IsMap()) return makeError(source + ": a map YAML is a mapping of keys (image, resolution, origin)");
    return root;
  } catch (const YAML::Exception& e) {
    return makeError(placeOf(source, static_cast<std::size_t>(e.mark.line + 1)) + ": " + e.msg);
  } catch (const std::exception& e) {  // whatever else the library throws on outside data is still an error
    return makeError(source + ": not readable as YAML (" + e.what() + ")");
  }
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
  auto version = slamrVersion(text, source);
  if (!version) return std::unexpected(version.error());
  yaml.slamr_version = *version;
  auto root = parseDocument(text, source);
  if (!root) return std::unexpected(root.error());
  bool have_image = false, have_resolution = false, have_origin = false;
  try {
    for (const auto& entry : *root) {
      if (!entry.first.IsScalar()) continue;  // a complex key is nothing map_server reads
      const std::string key = entry.first.Scalar();
      if (!readKey(key, entry.second, yaml))
        return makeError(placeOfNode(source, entry.second) + ": bad value for " + key);
      have_image |= key == "image";
      have_resolution |= key == "resolution";
      have_origin |= key == "origin";
    }
  } catch (const YAML::Exception& e) {  // yaml-cpp throws on some malformed documents only when they are read
    return makeError(placeOf(source, static_cast<std::size_t>(e.mark.line + 1)) + ": " + e.msg);
  } catch (const std::exception& e) {
    return makeError(source + ": not readable as YAML (" + e.what() + ")");
  }
  if (!have_image || !have_resolution || !have_origin)
    return makeError(source + ": map YAML needs image, resolution and origin");
  return yaml;
}

}  // namespace slamr
