#include "smooth/colouring.hpp"

#include <algorithm>
#include <numeric>

#include "util/worker_pool.hpp"

namespace hexsmooth {

uint64_t hash_global_id(int64_t gid) {
  uint64_t z = static_cast<uint64_t>(gid) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

namespace {

// The greedy order: priorities hashed from global ids, ties broken by the id.
class GreedyOrder {
 public:
  explicit GreedyOrder(const HexMesh& mesh) : gid_(mesh.node_gid), priority_(gid_.size()) {
    for (size_t n = 0; n < gid_.size(); ++n) priority_[n] = hash_global_id(gid_[n]);
  }
  bool before(int32_t a, int32_t b) const {
    return priority_[a] != priority_[b] ? priority_[a] > priority_[b] : gid_[a] > gid_[b];
  }

 private:
  const std::vector<int64_t>& gid_;
  std::vector<uint64_t> priority_;
};

// Each free node's free neighbours (nodes sharing a hex) that come before it in the greedy order,
// each once, in the order its hexes' corners list them: all that its colour depends on. Built on
// the worker threads in one walk: each range of nodes lists its own, and the lists are joined in
// range order; a stamp per node and worker drops repeats.
class EarlierNeighbours {
 public:
  EarlierNeighbours(const HexMesh& mesh, const MeshAdjacency& adj, const GreedyOrder& order) {
    const int32_t nn = mesh.num_nodes();
    WorkerPool pool(WorkerPool::default_workers());
    std::vector<std::vector<int32_t>> stamps(size_t(pool.workers()));
    const size_t ranges = size_t(std::min<int64_t>(nn, 16 * int64_t(pool.workers()))) + 1;
    const auto range_begin = [&](size_t r) {
      return int32_t(int64_t(nn) * int64_t(r) / int64_t(ranges));
    };
    // Room reserved here for twice the node-hex incidences of each range (1.7 listed per
    // incidence on the default part): lists grown on the worker threads would leave their freed
    // memory in the threads' malloc arenas (160 cells: 26 MB more peak).
    std::vector<std::vector<int32_t>> listed(ranges);
    for (size_t r = 0; r < ranges; ++r)
      listed[r].reserve(
          2 * size_t(adj.nh_offsets[range_begin(r + 1)] - adj.nh_offsets[range_begin(r)]) + 64);
    offsets_.assign(size_t(nn) + 1, 0);
    pool.run(
        ranges,
        [&](int w, size_t first, size_t last) {
          std::vector<int32_t>& seen = stamps[size_t(w)];
          if (seen.empty()) seen.assign(size_t(nn), -1);
          for (size_t r = first; r < last; ++r)
            for (int32_t n = range_begin(r); n < range_begin(r + 1); ++n)
              offsets_[size_t(n) + 1] = list_earlier(mesh, adj, order, n, seen, listed[r]);
        },
        1);
    for (int32_t n = 0; n < nn; ++n) offsets_[n + 1] += offsets_[n];
    // Appended, not copied into a zeroed array, and each range freed as it goes: the lists are
    // in memory about once.
    nodes_.reserve(size_t(offsets_[nn]));
    for (std::vector<int32_t>& l : listed) {
      nodes_.insert(nodes_.end(), l.begin(), l.end());
      std::vector<int32_t>().swap(l);
    }
  }
  const int32_t* begin(int32_t n) const { return nodes_.data() + offsets_[n]; }
  const int32_t* end(int32_t n) const { return nodes_.data() + offsets_[n + 1]; }

 private:
  // Appends node n's earlier neighbours to `out` (seen[m] == n: m was listed for n); returns how
  // many.
  static int64_t list_earlier(const HexMesh& mesh, const MeshAdjacency& adj,
                              const GreedyOrder& order, int32_t n, std::vector<int32_t>& seen,
                              std::vector<int32_t>& out) {
    if (mesh.fixed[n]) return 0;
    const size_t before = out.size();
    for (int32_t i = adj.nh_offsets[n]; i < adj.nh_offsets[n + 1]; ++i) {
      const int32_t* corners = &mesh.hex_nodes[8 * size_t(adj.nh_hexes[i])];
      for (int a = 0; a < 8; ++a) {
        const int32_t m = corners[a];
        if (seen[m] == n || m == n || mesh.fixed[m] || !order.before(m, n)) continue;
        seen[m] = n;
        out.push_back(m);
      }
    }
    return int64_t(out.size() - before);
  }

  std::vector<int64_t> offsets_;
  std::vector<int32_t> nodes_;
};

// Node n's greedy colour: the smallest colour not taken by an earlier neighbour; or -1 when one
// has no colour yet (< 0), which *waiting_on then names (the first in the list).
int32_t greedy_colour(const EarlierNeighbours& earlier, const std::vector<int32_t>& colour,
                      int32_t n, std::vector<uint8_t>& used, int32_t* waiting_on) {
  std::fill(used.begin(), used.end(), 0);
  for (const int32_t* m = earlier.begin(n); m != earlier.end(n); ++m) {
    if (colour[*m] < 0) {
      *waiting_on = *m;
      return -1;
    }
    const size_t c = size_t(colour[*m]);
    if (c >= used.size()) used.resize(c + 1, 0);
    used[c] = 1;
  }
  return static_cast<int32_t>(std::find(used.begin(), used.end(), 0) - used.begin());
}

// The nodes of each colour, in local index order (only the owned ones, where owned is given).
std::vector<std::vector<int32_t>> nodes_by_colour(const std::vector<int32_t>& colour,
                                                  const std::vector<uint8_t>* owned) {
  std::vector<std::vector<int32_t>> sets;
  for (int32_t n = 0; n < int32_t(colour.size()); ++n) {
    if (colour[n] < 0 || (owned && !(*owned)[n])) continue;
    const size_t c = size_t(colour[n]);
    if (c >= sets.size()) sets.resize(c + 1);
    sets[c].push_back(n);
  }
  return sets;
}

}  // namespace

std::vector<std::vector<int32_t>> colour_free_nodes(const HexMesh& mesh, const MeshAdjacency& adj) {
  // Greedy colouring in decreasing priority order: colour(n) = the smallest colour not taken by a
  // neighbour (a node sharing a hex) of higher priority. Evaluated by a depth-first walk from each
  // node in storage order towards its higher-priority neighbours, so every step touches nodes that
  // are close in the mesh (and in memory); the result is the same as sorting by priority.
  const int32_t nn = mesh.num_nodes();
  const EarlierNeighbours earlier(mesh, adj, GreedyOrder(mesh));
  std::vector<int32_t> colour(nn, -1);
  std::vector<uint8_t> used;
  std::vector<int32_t> stack;
  for (int32_t start = 0; start < nn; ++start) {
    if (mesh.fixed[start] || colour[start] >= 0) continue;
    stack.push_back(start);
    while (!stack.empty()) {
      const int32_t n = stack.back();
      int32_t waiting_on = -1;  // a higher-priority neighbour that still needs its colour
      const int32_t c = greedy_colour(earlier, colour, n, used, &waiting_on);
      if (c < 0) {
        stack.push_back(waiting_on);
        continue;
      }
      colour[n] = c;
      stack.pop_back();
    }
  }
  return nodes_by_colour(colour, nullptr);
}

std::vector<std::vector<int32_t>> colour_in_rounds(const HexMesh& m, const MeshAdjacency& adj,
                                                   const std::vector<uint8_t>& owned_node,
                                                   GhostExchange& exchange) {
  const int32_t nn = m.num_nodes();
  Communicator& comm = exchange.comm();
  const EarlierNeighbours earlier(m, adj, GreedyOrder(m));
  std::vector<int32_t> colour(nn, -1);
  std::vector<int32_t> pending;
  for (int32_t n = 0; n < nn; ++n)
    if (owned_node[n] && !m.fixed[n]) pending.push_back(n);
  std::vector<uint8_t> used;
  while (comm.sum(int64_t(pending.size())) > 0) {
    std::vector<std::pair<int32_t, int32_t>> ready;  // decided on the colours at the round's start
    std::vector<int32_t> waiting;
    for (int32_t n : pending) {
      int32_t waiting_on = -1;
      const int32_t c = greedy_colour(earlier, colour, n, used, &waiting_on);
      if (c < 0)
        waiting.push_back(n);
      else
        ready.push_back({n, c});
    }
    for (const auto& [n, c] : ready) colour[n] = c;
    pending.swap(waiting);
    exchange.exchange(colour);
  }
  std::vector<std::vector<int32_t>> sets = nodes_by_colour(colour, &owned_node);
  // Every rank runs every colour's sub-pass (and its exchange), even with no node of it.
  sets.resize(size_t(comm.max(int64_t(sets.size()))));
  return sets;
}

std::vector<std::vector<int32_t>> colour_free_nodes(const HexMesh& mesh, const MeshAdjacency& adj,
                                                    const std::vector<uint8_t>& owned_node,
                                                    GhostExchange& exchange) {
  if (exchange.comm().ranks() == 1) return colour_free_nodes(mesh, adj);
  return colour_in_rounds(mesh, adj, owned_node, exchange);
}

std::vector<std::vector<int32_t>> single_free_set(const HexMesh& mesh,
                                                  const std::vector<uint8_t>* owned) {
  std::vector<int32_t> all;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n)
    if (!mesh.fixed[n] && (!owned || (*owned)[n])) all.push_back(n);
  return {all};
}

}  // namespace hexsmooth
