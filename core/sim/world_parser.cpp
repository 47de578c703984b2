#include "core/sim/world_parser.h"

#include <cctype>
#include <cmath>
#include <set>

namespace slamr::sim {
namespace {

constexpr double kMaxCoordinate_m = 1.0e4;  // a world larger than 10 km is a typo, not a building
constexpr std::size_t kMaxLineLength = 4096;

using Tokens = std::vector<Token>;

Result<double> coordinate(const Token& token) {
  auto value = parseFiniteDouble(token);
  if (value && std::abs(*value) > kMaxCoordinate_m)
    return makeError("'" + token.text.substr(0, 40) + "' is outside +-10 km");
  return value;
}

Result<double> positiveSize(const Token& token) {
  auto value = coordinate(token);
  if (value && *value <= 0.0) return makeError("size '" + token.text.substr(0, 40) + "' must be > 0");
  return value;
}

bool isHexTagId(const std::string& id) {
  if (id.size() != 10) return false;
  for (char c : id)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Parsing one line: returns an error message (without place) or nothing.
class LineParser {
 public:
  LineParser(World& world, int version) : m_world(world), m_version(version) {}

  Result<void> parse(const Tokens& t) {
    const std::string& key = t[0].text;
    if (t[0].quoted) return makeError("a line must start with a keyword");
    if (key == "name") return text(t, m_world.name);
    if (key == "description") return text(t, m_world.description);
    if (key == "start") return start(t);
    if (key == "tag") return tag(t);
    if (key == "move") return move(t);
    if (key == "wall" || key == "box" || key == "cylinder") return shape(t);
    return makeError("unknown keyword '" + key.substr(0, 40) + "'");
  }

 private:
  // wall/box/cylinder may end with a surface word (version 2); the rest of the line is read without it.
  Result<void> shape(Tokens t) {
    Surface surface = Surface::Matte;
    if (const auto word = t.size() > 1 && !t.back().quoted ? surfaceFromName(t.back().text) : std::nullopt) {
      if (m_version < 2) return makeError("the surface word '" + t.back().text + "' needs 'slamr-world 2'");
      surface = *word;
      t.pop_back();
    }
    const std::size_t walls = m_world.walls.size(), objects = m_world.objects.size();
    const std::string& key = t[0].text;
    auto ok = key == "wall" ? wall(t) : key == "box" ? box(t) : cylinder(t);
    if (!ok) return ok;
    if (m_world.walls.size() > walls) m_world.walls.back().surface = surface;
    if (m_world.objects.size() > objects) m_world.objects.back().surface = surface;
    return {};
  }

  static Result<void> count(const Tokens& t, std::size_t lo, std::size_t hi, const char* usage) {
    if (t.size() < lo || t.size() > hi) return makeError(std::string("expected: ") + usage);
    return {};
  }

  Result<void> text(const Tokens& t, std::string& out) {
    if (auto ok = count(t, 2, 2, "name|description \"text\""); !ok) return ok;
    out = t[1].text;
    return {};
  }

  Result<void> start(const Tokens& t) {
    if (auto ok = count(t, 3, 4, "start x y [heading_rad]"); !ok) return ok;
    if (m_has_start) return makeError("start given twice");
    auto x = coordinate(t[1]);
    auto y = coordinate(t[2]);
    auto h = t.size() > 3 ? parseFiniteDouble(t[3]) : Result<double>(0.0);
    if (!x) return std::unexpected(x.error());
    if (!y) return std::unexpected(y.error());
    if (!h) return std::unexpected(h.error());
    m_world.start = Pose2D{*x, *y, normalizeAngle(*h)};
    m_has_start = true;
    return {};
  }

  Result<void> wall(const Tokens& t) {
    if (auto ok = count(t, 5, 5, "wall x1 y1 x2 y2"); !ok) return ok;
    double v[4];
    for (int i = 0; i < 4; ++i) {
      auto c = coordinate(t[static_cast<std::size_t>(i) + 1]);
      if (!c) return std::unexpected(c.error());
      v[i] = *c;
    }
    if (std::hypot(v[2] - v[0], v[3] - v[1]) < 1e-6) return makeError("wall has zero length");
    m_world.walls.push_back(Wall{{v[0], v[1]}, {v[2], v[3]}});
    return {};
  }

  Result<void> objectName(const Token& token) {
    if (token.text.empty()) return makeError("object name is empty");
    if (m_names.contains(token.text)) return makeError("object '" + token.text.substr(0, 40) + "' defined twice");
    return {};
  }

  Result<void> box(const Tokens& t) {
    if (auto ok = count(t, 6, 7, "box name cx cy w h [angle_rad]"); !ok) return ok;
    if (auto ok = objectName(t[1]); !ok) return ok;
    auto cx = coordinate(t[2]);
    auto cy = coordinate(t[3]);
    auto w = positiveSize(t[4]);
    auto h = positiveSize(t[5]);
    auto a = t.size() > 6 ? parseFiniteDouble(t[6]) : Result<double>(0.0);
    for (auto* r : {&cx, &cy, &w, &h, &a})
      if (!*r) return std::unexpected(r->error());
    WorldObject o;
    o.name = t[1].text;
    o.shape = ShapeKind::Box;
    o.centre = {*cx, *cy};
    o.width_m = *w;
    o.height_m = *h;
    o.angle_rad = normalizeAngle(*a);
    add(std::move(o));
    return {};
  }

  Result<void> cylinder(const Tokens& t) {
    if (auto ok = count(t, 5, 5, "cylinder name cx cy r"); !ok) return ok;
    if (auto ok = objectName(t[1]); !ok) return ok;
    auto cx = coordinate(t[2]);
    auto cy = coordinate(t[3]);
    auto r = positiveSize(t[4]);
    for (auto* v : {&cx, &cy, &r})
      if (!*v) return std::unexpected(v->error());
    WorldObject o;
    o.name = t[1].text;
    o.shape = ShapeKind::Cylinder;
    o.centre = {*cx, *cy};
    o.radius_m = *r;
    add(std::move(o));
    return {};
  }

  // tag ID object ["label"] [dx dy]: with 5 tokens the last two are the offset.
  Result<void> tag(const Tokens& t) {
    if (auto ok = count(t, 3, 6, "tag ID object [label] [dx dy]"); !ok) return ok;
    if (!isHexTagId(t[1].text)) return makeError("tag ID '" + t[1].text.substr(0, 40) + "' is not 10 hex digits");
    WorldTag tag;
    tag.id = upper(t[1].text);
    tag.object = t[2].text;
    if (m_tag_ids.contains(tag.id)) return makeError("tag " + tag.id + " defined twice");
    std::size_t next = 3;
    if (t.size() == 4 || t.size() == 6) tag.label = t[next++].text;
    if (next + 2 == t.size()) {
      auto dx = coordinate(t[next]);
      auto dy = coordinate(t[next + 1]);
      if (!dx) return std::unexpected(dx.error());
      if (!dy) return std::unexpected(dy.error());
      tag.offset = Vec2{*dx, *dy};
    }
    m_tag_ids.insert(tag.id);
    m_world.tags.push_back(std::move(tag));
    return {};
  }

  // move NAME X Y [ANGLE] at T: the object is checked at the end (it may be defined later, as tags' objects).
  Result<void> move(const Tokens& t) {
    if (m_version < 3) return makeError("the move line needs 'slamr-world 3'");
    if (auto ok = count(t, 6, 7, "move name x y [angle_rad] at time_s"); !ok) return ok;
    if (t[t.size() - 2].quoted || t[t.size() - 2].text != "at")
      return makeError("expected: move name x y [angle_rad] at time_s");
    auto x = coordinate(t[2]);
    auto y = coordinate(t[3]);
    auto a = t.size() == 7 ? parseFiniteDouble(t[4]) : Result<double>(0.0);
    auto at = parseFiniteDouble(t.back());
    for (auto* r : {&x, &y, &a, &at})
      if (!*r) return std::unexpected(r->error());
    if (*at < 0.0) return makeError("move time '" + t.back().text.substr(0, 40) + "' must be >= 0");
    ObjectMove m;
    m.object = t[1].text;
    m.centre = {*x, *y};
    if (t.size() == 7) m.angle_rad = normalizeAngle(*a);
    m.at_s = *at;
    m_world.moves.push_back(std::move(m));
    return {};
  }

  void add(WorldObject object) {
    m_names.insert(object.name);
    m_world.objects.push_back(std::move(object));
  }

  World& m_world;
  int m_version;
  std::set<std::string> m_names;
  std::set<std::string> m_tag_ids;
  bool m_has_start = false;
};

std::string place(std::string_view source, std::size_t line_index) {
  return std::string(source) + ":" + std::to_string(line_index + 1) + ": ";
}

struct Header {
  std::size_t body = 0;  // index of the first body line
  int version = 0;
};

// The header line: "slamr-world <version>", any version from kOldestReadableVersion to kFormatVersion.
Result<Header> parseHeader(const std::vector<std::string_view>& lines, std::string_view source) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].size() > kMaxLineLength) break;
    auto tokens = tokenizeLine(lines[i]);
    if (!tokens) break;
    if (tokens->empty()) continue;
    if ((*tokens)[0].text != kWorldMagic || tokens->size() != 2) break;
    for (int v = World::kOldestReadableVersion; v <= World::kFormatVersion; ++v)
      if ((*tokens)[1].text == std::to_string(v)) return Header{i + 1, v};
    return makeError(place(source, i) + "unsupported world format version '" + (*tokens)[1].text.substr(0, 20) +
                     "' (this build reads versions " + std::to_string(World::kOldestReadableVersion) + " to " +
                     std::to_string(World::kFormatVersion) + ")");
  }
  return makeError(std::string(source) + ": not a world file (the first line must be 'slamr-world " +
                   std::to_string(World::kFormatVersion) + "')");
}

void dropMovesOfUnknownObjects(World& world, const std::vector<std::size_t>& lines, std::string_view source,
                               ParseReport& out) {
  std::vector<ObjectMove> kept;
  for (std::size_t k = 0; k < world.moves.size(); ++k) {
    if (findObject(world, world.moves[k].object)) {
      kept.push_back(std::move(world.moves[k]));
    } else {
      out.addBadLine(place(source, lines[k]) + "move of unknown object '" + world.moves[k].object.substr(0, 40) + "'");
    }
  }
  world.moves = std::move(kept);
}

}  // namespace

Result<World> parseWorld(std::string_view text, std::string_view source_name, ParseReport* report) {
  ParseReport local;
  ParseReport& out = report ? *report : local;
  const auto lines = splitLines(text);
  auto header = parseHeader(lines, source_name);
  if (!header) return std::unexpected(header.error());

  World world;
  LineParser parser(world, header->version);
  std::vector<std::size_t> tag_lines;  // tags may name objects defined later: checked at the end
  std::vector<std::size_t> move_lines;  // so may moves
  for (std::size_t i = header->body; i < lines.size(); ++i) {
    if (lines[i].size() > kMaxLineLength) {
      out.addBadLine(place(source_name, i) + "line longer than " + std::to_string(kMaxLineLength) + " characters");
      continue;
    }
    auto tokens = tokenizeLine(lines[i]);
    if (!tokens) {
      out.addBadLine(place(source_name, i) + tokens.error().message);
      continue;
    }
    if (tokens->empty()) continue;
    const std::size_t tags_before = world.tags.size(), moves_before = world.moves.size();
    if (auto ok = parser.parse(*tokens); !ok) {
      out.addBadLine(place(source_name, i) + ok.error().message);
      continue;
    }
    if (world.tags.size() > tags_before) tag_lines.push_back(i);
    if (world.moves.size() > moves_before) move_lines.push_back(i);
  }

  // Drop tags whose object never appeared, reporting the line they came from.
  std::vector<WorldTag> kept;
  for (std::size_t k = 0; k < world.tags.size(); ++k) {
    if (findObject(world, world.tags[k].object)) {
      kept.push_back(std::move(world.tags[k]));
    } else {
      out.addBadLine(place(source_name, tag_lines[k]) + "tag " + world.tags[k].id + " is on unknown object '" +
                     world.tags[k].object.substr(0, 40) + "'");
    }
  }
  world.tags = std::move(kept);
  dropMovesOfUnknownObjects(world, move_lines, source_name, out);
  return world;
}

Result<World> loadWorldFile(const std::filesystem::path& path, ParseReport* report) {
  auto text = readTextFile(path.string(), kMaxWorldFileBytes);
  if (!text) return std::unexpected(text.error());
  return parseWorld(*text, path.string(), report);
}

}  // namespace slamr::sim
