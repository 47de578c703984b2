#pragma once
// One leaf of the nested SlamOptions as a value a table can hold: a pointer to member cannot reach into a nested
// struct, a plain function can. The option table (core/types/slam_option_table.cpp) names each leaf once
// through SLAMR_SLAM_OPTION(front_end.map.resolution_m).
#include <type_traits>

#include "core/types/slam_options.h"

namespace slamr {

template <typename T>
struct SlamOptionMember {
  using Value = T;
  T& (*get)(SlamOptions&);

  T& operator()(SlamOptions& options) const { return get(options); }
  // get only forms a reference to the leaf, so reading through it never writes a const object.
  const T& operator()(const SlamOptions& options) const { return get(const_cast<SlamOptions&>(options)); }
};

}  // namespace slamr

#define SLAMR_SLAM_OPTION(path)                                                                              \
  ::slamr::SlamOptionMember<std::remove_cvref_t<decltype(::slamr::SlamOptions{}.path)>> {                    \
    [](::slamr::SlamOptions& slam_options_) -> std::remove_cvref_t<decltype(::slamr::SlamOptions{}.path)>& { \
      return slam_options_.path;                                                                             \
    }                                                                                                        \
  }
