#pragma once
// How many leaves the nested SlamOptions has, at compile time: the option table (slam_option_table.cpp), from which
// the command line, the settings and the session text are generated, asserts its length against it, so a new
// option cannot be left out silently (the session text once missed two, and a reopened session then ran with
// their defaults).
#include <cstddef>

#include "core/types/slam_options.h"

namespace slamr {

namespace option_leaves_detail {
struct AnyValue {
  template <typename T>
  constexpr operator T() const;  // never defined: only used in unevaluated checks
};
// An aggregate's field count: the most initialisers `T{...}` accepts.
template <typename T, typename... Values>
constexpr std::size_t fieldCount() {
  if constexpr (requires { T{Values{}..., AnyValue{}}; }) {
    return fieldCount<T, Values..., AnyValue>();
  } else {
    return sizeof...(Values);
  }
}
}  // namespace option_leaves_detail

// The leaves of the nested options: each part's fields, less the parts it nests.
constexpr std::size_t slamOptionLeafCount() {
  using option_leaves_detail::fieldCount;
  static_assert(fieldCount<SlamOptions>() == 3, "SlamOptions has a new part: count its leaves here");
  return fieldCount<MapOptions>() + fieldCount<MatcherOptions>() + fieldCount<FrontEndOptions>() - 2 +
         fieldCount<LoopSearchOptions>() + fieldCount<PruningOptions>() + fieldCount<BackEndOptions>() - 2 +
         fieldCount<TagOptions>();
}

}  // namespace slamr
