#pragma once
// Generated worlds for measuring SLAM-R where it was never tuned: a seed and a kind give a world and a
// closed-cycle drive script that passes every tag on the reader's side, checked by validateWorld. A seed
// whose world fails the check is replaced by derived seeds, deterministically, until one passes.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "core/sim/drive_script.h"
#include "core/sim/generated_layout.h"
#include "core/sim/world.h"
#include "core/sim/world_validator.h"

namespace slamr::sim {

std::string_view worldKindName(WorldKind kind);  // "room", "lshape", "ushape", "corridor", "office", "mixed"
std::optional<WorldKind> worldKindFromName(std::string_view name);

struct WorldCandidate {
  World world;
  DriveScript drive;
};

// One world from one seed, not checked.
WorldCandidate generateCandidate(std::uint64_t seed, WorldKind kind);

struct GeneratedWorld {
  std::string name;  // file stem, "gen_lshape_7"
  World world;
  DriveScript drive;
  std::uint64_t seed = 0;       // as asked
  std::uint64_t used_seed = 0;  // the (derived) seed whose world passed
  int attempts = 0;
  ValidationReport validation;
};

// attempt 0 uses seed itself, attempt k > 0 the derived seed mixSeed(seed, k).
std::uint64_t attemptSeed(std::uint64_t seed, int attempt);

using WorldCheck = std::function<ValidationReport(const World&, const DriveScript&)>;

// check defaults to validateWorld with its default options.
Result<GeneratedWorld> generateWorld(std::uint64_t seed, WorldKind kind, int max_attempts = 12,
                                     const WorldCheck& check = {});

}  // namespace slamr::sim
