#pragma once
// Names for generated worlds: tag labels in Spanish with accents (UTF-8), as operators type them, and
// ID-12 tag IDs derived from the seed.
#include <cstdint>
#include <string>

namespace slamr::sim {

// The index-th label of a seed's shuffled list; never the same label twice for index < 20.
std::string generatedTagLabel(std::uint64_t seed, int index);

// 10 upper-case hex digits, distinct for distinct (seed, index) in practice.
std::string generatedTagId(std::uint64_t seed, int index);

}  // namespace slamr::sim
