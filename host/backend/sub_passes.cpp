#include "backend/sub_passes.hpp"

#include <algorithm>

extern "C" {
#include "common/boundary_ops.h"
}

namespace hexsmooth {

SubPassPlan::SubPassPlan(std::vector<std::vector<int32_t>> coloured,
                         std::vector<std::vector<int32_t>> plain)
    : sets_(std::move(coloured)), coloured_(int(sets_.size())) {
  for (auto& set : plain) sets_.push_back(std::move(set));
}

SubPassPlan SubPassPlan::by_kind(const std::vector<std::vector<int32_t>>& colours,
                                 const std::vector<uint8_t>& kind, bool keep_empty) {
  std::vector<std::vector<int32_t>> coloured, plain;
  for (int k : {HS_KIND_CURVE, HS_KIND_SURFACE, HS_KIND_VOLUME}) {
    std::vector<int32_t> all;
    for (const auto& colour : colours) {
      std::vector<int32_t> part;
      for (int32_t n : colour)  // freed boundary nodes move with the volume nodes
        if (kind[n] == k || (k == HS_KIND_VOLUME && kind[n] == HS_KIND_FREED)) part.push_back(n);
      all.insert(all.end(), part.begin(), part.end());
      if (!part.empty() || keep_empty) coloured.push_back(std::move(part));
    }
    std::sort(all.begin(), all.end());
    if (!all.empty() || keep_empty) plain.push_back(std::move(all));
  }
  return SubPassPlan(std::move(coloured), std::move(plain));
}

size_t SubPassPlan::largest() const {
  size_t most = 0;
  for (const auto& set : sets_) most = std::max(most, set.size());
  return most;
}

}  // namespace hexsmooth
