#include "core/sim/world_generator.h"

#include <array>
#include <cmath>
#include <cstdio>

#include "core/sim/object_placer.h"

namespace slamr::sim {
namespace {

constexpr std::array<std::pair<WorldKind, std::string_view>, 6> kKindNames = {{{WorldKind::Room, "room"},
                                                                              {WorldKind::LShape, "lshape"},
                                                                              {WorldKind::UShape, "ushape"},
                                                                              {WorldKind::Corridor, "corridor"},
                                                                              {WorldKind::Office, "office"},
                                                                              {WorldKind::Mixed, "mixed"}}};

// Round to the millimetre so the files read cleanly; the geometry keeps its margins at that scale.
double mm(double v) { return std::round(v * 1000.0) / 1000.0 + 0.0; }  // + 0.0: never "-0"

// Counter-clockwise round the loop from a point on its first leg and back to it: the walls on the right.
DriveScript loopDrive(const FloorOutline& outline, const Pose2D& start, double speed_mps, const std::string& world) {
  DriveScript d;
  d.name = world + " loop";
  d.world = world;
  d.steps.push_back({DriveStepKind::Speed, speed_mps, 0.8});
  const std::size_t n = outline.loop.size();
  for (std::size_t k = 1; k <= n; ++k) {
    const Vec2 v = outline.loop[k % n];
    d.steps.push_back({DriveStepKind::Via, mm(v.x_m), mm(v.y_m)});
  }
  d.steps.push_back({DriveStepKind::Goto, start.x_m, start.y_m});
  d.steps.push_back({DriveStepKind::Face, start.heading_rad});
  return d;
}

std::string describe(const FloorLayout& layout, std::uint64_t seed, const World& world) {
  double hi_x = 0.0, hi_y = 0.0;
  for (Vec2 v : layout.outline.vertices) hi_x = std::max(hi_x, v.x_m), hi_y = std::max(hi_y, v.y_m);
  char buf[200];
  std::snprintf(buf, sizeof buf, "generated %s, seed %llu: %.1f m x %.1f m, %zu objects, %zu tags%s",
                std::string(worldKindName(layout.kind)).c_str(), static_cast<unsigned long long>(seed), hi_x, hi_y,
                world.objects.size(), world.tags.size(), layout.symmetric ? ", near-symmetric" : "");
  return buf;
}

}  // namespace

std::string_view worldKindName(WorldKind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  return "room";
}

std::optional<WorldKind> worldKindFromName(std::string_view name) {
  for (const auto& [k, n] : kKindNames)
    if (n == name) return k;
  return std::nullopt;
}

WorldCandidate generateCandidate(std::uint64_t seed, WorldKind kind) {
  GeneratorRandom rng(seed);
  const FloorLayout layout = makeFloorLayout(kind, rng);
  WorldCandidate c;
  World& w = c.world;
  w.walls = layout.walls;
  for (Wall& wall : w.walls) {
    wall.a = {mm(wall.a.x_m), mm(wall.a.y_m)};
    wall.b = {mm(wall.b.x_m), mm(wall.b.y_m)};
    const double u = rng.unit();
    wall.surface = u < 0.08 ? Surface::Dark : u < 0.16 ? Surface::Shiny : Surface::Matte;
  }
  w.objects = layout.furniture;
  const std::optional<double> tag_s = placeWallObjects(layout, rng, rng.integer(0, 12), seed, w);
  placeClutter(layout, rng, w);
  for (WorldObject& o : w.objects) {
    o.centre = {mm(o.centre.x_m), mm(o.centre.y_m)};
    o.width_m = mm(o.width_m), o.height_m = mm(o.height_m), o.radius_m = mm(o.radius_m);
  }
  for (WorldTag& t : w.tags) t.offset = Vec2{mm(t.offset->x_m), mm(t.offset->y_m)};
  const OutlineEdge& first = layout.outline.edges[0];
  // Beside the first wall's tag (the reader reads it at the start and again on arrival), else mid-leg.
  const Vec2 mid = first.at(tag_s.value_or((first.leg_start_s + first.leg_end_s) / 2.0), layout.outline.inset_m);
  w.start = Pose2D{mm(mid.x_m), mm(mid.y_m), normalizeAngle(std::atan2(first.direction.y_m, first.direction.x_m))};
  w.description = describe(layout, seed, w);
  w.name = "gen_" + std::string(worldKindName(kind)) + "_" + std::to_string(seed);
  c.drive = loopDrive(layout.outline, w.start, mm(rng.uniform(0.3, 0.5)), w.name);
  return c;
}

std::uint64_t attemptSeed(std::uint64_t seed, int attempt) {
  return attempt == 0 ? seed : mixSeed(seed, static_cast<std::uint64_t>(attempt)) % 1000000000ull;
}

Result<GeneratedWorld> generateWorld(std::uint64_t seed, WorldKind kind, int max_attempts, const WorldCheck& check) {
  std::string last_failure;
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    const std::uint64_t used = attemptSeed(seed, attempt);
    WorldCandidate c = generateCandidate(used, kind);
    ValidationReport report = check ? check(c.world, c.drive) : validateWorld(c.world, c.drive);
    if (!report.ok()) {
      last_failure = report.summary();
      continue;
    }
    GeneratedWorld g;
    g.name = "gen_" + std::string(worldKindName(kind)) + "_" + std::to_string(seed);
    c.world.name = g.name;
    c.drive.world = g.name;
    c.drive.name = g.name + " loop";
    g.world = std::move(c.world);
    g.drive = std::move(c.drive);
    g.seed = seed;
    g.used_seed = used;
    g.attempts = attempt + 1;
    g.validation = std::move(report);
    return g;
  }
  return makeError("world generator: no valid " + std::string(worldKindName(kind)) + " world from seed " +
                   std::to_string(seed) + " in " + std::to_string(max_attempts) + " attempts; the last:\n" +
                   last_failure);
}

}  // namespace slamr::sim
