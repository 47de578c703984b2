#pragma once
// Buffers one loop-closure search needs and the next can reuse. A fresh likelihood field and max-pyramid per
// search (about 10 MB on fr079) cost more in page faults than in arithmetic; reused, their capacity stays mapped.
// The contents are overwritten by every search, so reuse never changes a result.
#include <vector>

namespace slamr {

struct LoopSearchScratch {
  std::vector<float> field;                 // LikelihoodField values
  std::vector<std::vector<float>> pyramid;  // BranchAndBoundMatcher levels
};

}  // namespace slamr
