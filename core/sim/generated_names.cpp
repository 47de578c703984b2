#include "core/sim/generated_names.h"

#include <array>
#include <cstdio>
#include <string_view>

#include "core/sim/generator_random.h"

namespace slamr::sim {
namespace {

// UTF-8 on purpose: exports and the tag table must carry accents through (issue 15: "caj??n").
constexpr std::array<std::string_view, 20> kLabels = {
    "cajón",      "estantería", "Café planta",  "armario",        "papelera",   "maceta",       "impresora",
    "extintor",   "sillón",     "mesa de reunión", "lámpara",     "archivador", "pizarrón",     "máquina de café",
    "radiador",   "taquilla",   "botiquín",     "fotocopiadora",  "perchero",   "caja de herramientas"};

}  // namespace

std::string generatedTagLabel(std::uint64_t seed, int index) {
  // A seeded permutation: the first 20 indices are distinct labels, later ones repeat with a number.
  std::array<std::size_t, kLabels.size()> order{};
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  GeneratorRandom rng(mixSeed(seed, 77));
  for (std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng.bits() % (i + 1)]);
  const auto n = static_cast<int>(kLabels.size());
  std::string label(kLabels[order[static_cast<std::size_t>(index % n)]]);
  if (index >= n) label += " " + std::to_string(index / n + 1);
  return label;
}

std::string generatedTagId(std::uint64_t seed, int index) {
  char id[16];
  const auto bits = static_cast<unsigned>(mixSeed(seed, 1000 + static_cast<std::uint64_t>(index)) & 0xFFFFFFFFu);
  std::snprintf(id, sizeof id, "4C%08X", bits);
  return id;
}

}  // namespace slamr::sim
