// The map_server YAML beside a PGM. Invariant: a parsed YAML written back (formatMapYaml) parses again and
// formats to the same text, so a session saved from a loaded map reloads as the same map.
#include <cstddef>
#include <cstdint>

#include "core/io/map_yaml.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto yaml = slamr::parseMapYaml(slamr::fuzz::asText(data, size), "fuzz.yaml");
  if (!yaml) {
    SLAMR_FUZZ_CHECK(!yaml.error().message.empty());
    return 0;
  }
  SLAMR_FUZZ_CHECK(yaml->resolution_m > 0.0 && !yaml->image.empty());
  // The reader refuses resolutions below a micrometre (finding F7), so the writer's 6 decimals never print 0.
  SLAMR_FUZZ_CHECK(yaml->resolution_m >= 1e-6);
  const std::string text = slamr::formatMapYaml(*yaml);
  const auto again = slamr::parseMapYaml(text, "fuzz-again.yaml");
  SLAMR_FUZZ_CHECK(again.has_value());
  SLAMR_FUZZ_CHECK(again->image == yaml->image && again->negate == yaml->negate);  // names survive (F6)
  SLAMR_FUZZ_CHECK(again->slamr_version == slamr::kMapYamlVersion);
  SLAMR_FUZZ_CHECK(slamr::formatMapYaml(*again) == text);
  return 0;
}
