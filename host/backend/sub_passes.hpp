// host/backend: the sub-pass plan: the node sets that the passes of a smoothing run are split
// into, and the ids that name them to the ghost exchange of a distributed run (GhostExchange).
// The only place that knows the order of the sets: the coloured sets first, then the plain ones,
// and kAllNodes for an exchange of every node.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "parallel/ghost_exchange.hpp"

namespace hexsmooth {

class SubPassPlan {
 public:
  enum class Pass {
    kPlain,     // the plain Laplacian pass: one Jacobi sub-pass per node kind, all its free nodes
    kColoured,  // smart Laplacian and optimization passes: one sub-pass per colour and node kind
  };
  // The set id of an exchange after a pass over every node (not a sub-pass's set).
  static constexpr int kAllNodes = GhostExchange::kAllNodes;

  // The ids of one pass's sub-passes, in the order they run: for (int id : plan.ids(pass)).
  struct Ids {
    struct It {
      int id;
      int operator*() const { return id; }
      It& operator++() { return ++id, *this; }
      bool operator!=(const It& o) const { return id != o.id; }
    };
    int first, last;  // [first, last)
    It begin() const { return {first}; }
    It end() const { return {last}; }
    int size() const { return last - first; }
  };

  SubPassPlan() = default;
  // Given sets: the coloured ones, then the plain ones.
  SubPassPlan(std::vector<std::vector<int32_t>> coloured, std::vector<std::vector<int32_t>> plain);

  // The sets of a smoothing run from the colours of its free nodes (colour_free_nodes, or one set
  // of all free nodes) and each node's HS_KIND_*: for each kind in turn, curve, surface, volume
  // (paper Fig. 2), the nodes of that kind in each colour (a coloured set, in colour order) and
  // all of them (a plain set, in index order). Empty sets are left out unless keep_empty (a
  // distributed run: every rank runs every sub-pass, each ending in an exchange).
  static SubPassPlan by_kind(const std::vector<std::vector<int32_t>>& colours,
                             const std::vector<uint8_t>& kind, bool keep_empty);

  Ids ids(Pass pass) const {
    return pass == Pass::kColoured ? Ids{0, coloured_} : Ids{coloured_, int(sets_.size())};
  }
  // The nodes of set `id` (an id from ids()).
  const std::vector<int32_t>& nodes(int id) const { return sets_[size_t(id)]; }
  // Every set, in id order: what GhostExchange::define_sets is given.
  const std::vector<std::vector<int32_t>>& sets() const { return sets_; }
  int count() const { return int(sets_.size()); }
  size_t largest() const;  // the most nodes in one set

 private:
  std::vector<std::vector<int32_t>> sets_;  // coloured, then plain
  int coloured_ = 0;
};

}  // namespace hexsmooth
